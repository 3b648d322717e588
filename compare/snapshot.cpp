#include "compare/snapshot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "compare/errors.hpp"
#include "mps/io/atomic_file.hpp"
#include "mps/io/h5.hpp"
#include "mps/io/snapshot_writer.hpp"

namespace compare {

namespace fs = std::filesystem;
namespace h5 = mps::h5;

std::vector<SnapshotTime> particle_snapshot_times(const std::string& mps_dir) {
  const std::string path = mps_dir + "/" + mps::particle_index;
  if (!fs::exists(path)) throw CompareError(path, "(file)", "the run's H5Part index (mps run writes it)");
  std::vector<SnapshotTime> out;
  try {
    const h5::Handle f = h5::open_file(path);
    const auto n = h5::read_attr_int(f.get(), "NumSteps");
    for (int k = 0; k < n; ++k) {
      const h5::Handle g = h5::open_group(f.get(), mps::step_group(k));  // external link to particles/
      out.push_back({k, h5::read_attr_double(g.get(), "TimeValue")});
    }
  } catch (const CompareError&) {
    throw;
  } catch (const std::exception& e) {
    throw CompareError(path, "Step#k", std::string("snapshots with a TimeValue (") + e.what() + ")");
  }
  return out;
}

std::vector<std::pair<Real, std::string>> foam_field_times(const std::string& foam_dir) {
  std::vector<std::pair<Real, std::string>> out;
  const fs::path c = fs::path(foam_dir) / "case";
  if (!fs::is_directory(c)) throw CompareError(c.string(), "(directory)", "the interFoam case of the run (scripts/foam_run writes it)");
  for (const auto& e : fs::directory_iterator(c)) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    char* end = nullptr;
    const double t = std::strtod(name.c_str(), &end);
    if (end != name.c_str() && *end == '\0' && std::isfinite(t)) out.emplace_back(t, name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

ParticleSnapshot read_particle_snapshot(const std::string& mps_dir, int index) {
  const std::string path = mps_dir + "/" + mps::particle_index, step = mps::step_group(index);
  ParticleSnapshot s;
  s.step = step;
  try {
    const h5::Handle f = h5::open_file(path);
    const h5::Handle g = h5::open_group(f.get(), step);
    s.t = h5::read_attr_double(g.get(), "TimeValue");
    s.x = h5::read<double>(g.get(), "x");
    s.y = h5::read<double>(g.get(), "y");
    const auto u = h5::read<double>(g.get(), "u"), v = h5::read<double>(g.get(), "v");
    s.kind = h5::read<std::uint8_t>(g.get(), "kind");
    if (u.size() != s.x.size() || v.size() != s.x.size() || s.y.size() != s.x.size() || s.kind.size() != s.x.size())
      throw std::runtime_error("x, y, u, v, kind of unequal lengths");
    s.speed.resize(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) s.speed[i] = std::hypot(u[i], v[i]);
  } catch (const std::exception& e) {
    throw CompareError(path, step, std::string("a snapshot with x, y, u, v, kind (") + e.what() + ")");
  }
  return s;
}

std::optional<Snapshot> pick_snapshot(const std::string& mps_dir, const Window& window, const std::string& foam_dir,
                                      Real tolerance) {
  const auto times = particle_snapshot_times(mps_dir);
  const auto foam = foam_dir.empty() ? std::vector<std::pair<Real, std::string>>{} : foam_field_times(foam_dir);
  for (auto it = times.rbegin(); it != times.rend(); ++it) {
    if (it->t < window.t0 || it->t > window.t1) continue;
    std::string match;
    for (const auto& [t, name] : foam)
      if (std::abs(t - it->t) <= tolerance) match = name;
    if (!foam_dir.empty() && match.empty()) continue;
    return Snapshot{read_particle_snapshot(mps_dir, it->index), match};
  }
  return std::nullopt;
}

void write_snapshot(const std::string& path, const Snapshot& s) {
  const std::string tmp = mps::temp_path(path);
  {
    auto f = h5::create_file(tmp);
    auto g = h5::create_group(f.get(), "particles");
    h5::write_attr(g.get(), "t", s.particles.t);
    h5::write_attr(g.get(), "step", s.particles.step);
    h5::write_attr(g.get(), "foam_time", s.foam_time);
    h5::write_attr(g.get(), "kind_legend", std::string(mps::kind_legend));
    h5::write(g.get(), "x", s.particles.x);
    h5::write(g.get(), "y", s.particles.y);
    h5::write(g.get(), "speed", s.particles.speed);
    h5::write(g.get(), "kind", s.particles.kind);
  }
  mps::commit_file(tmp, path);
}

}  // namespace compare
