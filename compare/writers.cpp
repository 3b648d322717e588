#include "compare/writers.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compare/errors.hpp"
#include "mps/io/atomic_file.hpp"
#include "mps/io/h5.hpp"

namespace compare {
namespace {

using oj = nlohmann::ordered_json;

oj number(Real v) { return std::isfinite(v) ? oj(v) : oj(nullptr); }

std::string cell(Real v) {
  if (!std::isfinite(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

oj metrics_json(const mps::Scene& scene, const Comparison& c, const std::optional<Snapshot>& snapshot) {
  oj j;
  j["scene"] = scene.name;
  j["scene_file"] = scene.file;
  j["runs"] = oj::object();
  for (const auto& m : c.methods) {
    const auto& r = m.info;
    j["runs"][r.label] = {{"method", r.method},
                          {"dir", r.dir},
                          {"status", r.status},
                          {"resolution", r.resolution},
                          {r.size_kind, r.size},
                          {r.method == "foam" ? "ranks" : "threads", r.workers},
                          {"wall_seconds", r.wall_seconds},
                          {"time_reached", r.time_reached},
                          {"steady_at", r.steady_at ? oj(*r.steady_at) : oj(nullptr)},
                          {"window_s", {m.window.t0, m.window.t1}},
                          {"window_from", m.window.source},
                          {"upstream_depth", number(m.upstream_depth)},
                          {"upstream_depth_std", number(m.upstream_depth_std)},
                          {"downstream_depth", number(m.downstream_depth)}};
  }
  if (c.reference) {
    oj pts = oj::array();
    for (const auto& p : c.reference->surface) pts.push_back({{"what", p.what}, {"x", p.x}, {"eta", p.eta}});
    j["reference"] = {{"source", c.reference->source}, {"file", c.reference->file}, {"condition", c.reference->condition}, {"surface", pts}};
  }
  if (snapshot)
    j["snapshot"] = {{"file", "snapshot.h5"},
                     {"t", snapshot->particles.t},
                     {"mps_step", snapshot->particles.step},
                     {"foam_time", snapshot->foam_time.empty() ? oj(nullptr) : oj(snapshot->foam_time)}};
  else
    j["snapshot"] = nullptr;
  j["metrics"] = oj::array();
  for (const auto& e : c.metrics) {
    oj windows = oj::object();
    for (const auto& m : c.methods)
      if (e.pair.find(m.info.label) != std::string::npos) windows[m.info.label] = {m.window.t0, m.window.t1};
    j["metrics"].push_back({{"quantity", e.quantity},
                            {"pair", e.pair},
                            {"rmse", number(e.m.rmse)},
                            {"max_abs_error", number(e.m.max_abs)},
                            {"relative_l2", number(e.m.rel_l2)},
                            {"points", e.m.n},
                            {"window_s", windows},
                            {"units", e.units}});
  }
  return j;
}

}  // namespace

void write_outputs(const std::string& dir, const mps::Scene& scene, const Comparison& c, const std::optional<Snapshot>& snapshot) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw CompareError(dir, "--out", "a directory that can be created (" + (ec ? ec.message() : std::string("a file is in the way")) + ")");
  if (snapshot) write_snapshot(dir + "/snapshot.h5", *snapshot);
  mps::write_file_atomically(dir + "/metrics.json", metrics_json(scene, c, snapshot).dump(2) + "\n");

  std::ostringstream s;
  s << "x,bed";
  for (const auto& m : c.methods) s << ",eta_" << m.info.label << ",eta_" << m.info.label << "_std";
  s << "\n";
  for (std::size_t i = 0; i < c.stations.size(); ++i) {
    s << cell(c.stations[i]) << "," << cell(c.station_bed[i]);
    for (const auto& m : c.methods) s << "," << cell(m.eta[i]) << "," << cell(m.eta_std[i]);
    s << "\n";
  }
  mps::write_file_atomically(dir + "/surface.csv", s.str());

  std::ostringstream t;
  t << "x,y";
  for (const auto& m : c.methods) {
    const std::string& n = m.info.label;
    t << ",u_" << n << ",u_" << n << "_std,p_" << n << ",p_" << n << "_std,p_hydrostatic_" << n;
  }
  t << "\n";
  for (std::size_t k = 0; k < c.heights.size(); ++k)
    for (std::size_t i = 0; i < c.heights[k].size(); ++i) {
      t << cell(scene.sampling->sections[k]) << "," << cell(c.heights[k][i]);
      for (const auto& m : c.methods) {
        const auto& sp = m.sections[k];
        t << "," << cell(sp.u[i]) << "," << cell(sp.u_std[i]) << "," << cell(sp.p[i]) << "," << cell(sp.p_std[i]) << ","
          << cell(sp.p_hydrostatic[i]);
      }
      t << "\n";
    }
  mps::write_file_atomically(dir + "/sections.csv", t.str());

  const std::string h5 = dir + "/profiles.h5", tmp = mps::temp_path(h5);
  {
    namespace h = mps::h5;
    auto f = h::create_file(tmp);
    h::write_attr(f.get(), "scene", scene.name);
    auto sg = h::create_group(f.get(), "surface");
    h::write(sg.get(), "x", c.stations);
    h::write(sg.get(), "bed", c.station_bed);
    for (const auto& m : c.methods) {
      h::write(sg.get(), "eta_" + m.info.label, m.eta);
      h::write(sg.get(), "eta_" + m.info.label + "_std", m.eta_std);
    }
    auto secs = h::create_group(f.get(), "sections");
    for (std::size_t k = 0; k < c.heights.size(); ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "x=%g", scene.sampling->sections[k]);
      auto g = h::create_group(secs.get(), name);
      h::write_attr(g.get(), "x", scene.sampling->sections[k]);
      h::write(g.get(), "y", c.heights[k]);
      for (const auto& m : c.methods) {
        const auto& sp = m.sections[k];
        const std::string& n = m.info.label;
        h::write(g.get(), "u_" + n, sp.u);
        h::write(g.get(), "u_" + n + "_std", sp.u_std);
        h::write(g.get(), "p_" + n, sp.p);
        h::write(g.get(), "p_" + n + "_std", sp.p_std);
        h::write(g.get(), "p_hydrostatic_" + n, sp.p_hydrostatic);
        h::write_attr(g.get(), "eta_" + n, sp.eta);
      }
    }
  }
  mps::commit_file(tmp, h5);
}

}  // namespace compare
