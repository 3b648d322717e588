#include "mps/io/snapshot_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "mps/io/atomic_file.hpp"
#include "mps/io/h5.hpp"

namespace mps {
namespace {

std::string step_file(int index) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "particles/step_%06d.h5", index);
  return buf;
}

}  // namespace

SnapshotWriter::SnapshotWriter(std::string dir, const Scene& scene, std::vector<SnapshotRecord> previous)
    : dir_(std::move(dir)), scene_(scene), records_(std::move(previous)) {
  std::filesystem::create_directories(dir_ + "/particles");
  if (!records_.empty()) {  // a continued run: the index lists the checkpoint's snapshots only
    write_index_();
    write_xdmf_();
  }
}

void SnapshotWriter::write(const Solver& solver) {
  const FluidParticles& f = solver.fluid();
  const WallParticles& w = solver.wall();
  const int nf = f.size(), nw = w.size(), n = nf + nw;
  const int index = records_.empty() ? 0 : records_.back().index + 1;

  auto both = [&](const std::vector<Real>& a, const std::vector<Real>* b) {
    std::vector<Real> out(a);
    out.resize(n, 0);
    if (b) std::copy(b->begin(), b->end(), out.begin() + nf);
    return out;
  };
  std::vector<std::uint8_t> kind(n, static_cast<std::uint8_t>(Kind::fluid));
  for (int i = 0; i < nf; ++i)
    if (f.role[i]) kind[i] = static_cast<std::uint8_t>(f.role[i] == static_cast<std::uint8_t>(Role::inflow) ? Kind::inflow : Kind::outflow);
  std::copy(w.kind.begin(), w.kind.end(), kind.begin() + nf);
  std::vector<std::int32_t> id(f.id);
  id.insert(id.end(), w.id.begin(), w.id.end());

  const std::string path = dir_ + "/" + step_file(index), tmp = temp_path(path);
  {
    h5::Handle file = h5::create_file(tmp);
    h5::Handle g = h5::create_group(file.get(), step_group(index));
    h5::write_attr(g.get(), "TimeValue", solver.clock().t);
    h5::write_attr(g.get(), "Step", static_cast<std::int64_t>(solver.clock().step));
    const std::vector<Real> x = both(f.x, &w.x), y = both(f.y, &w.y);
    h5::write(g.get(), "x", x);
    h5::write(g.get(), "y", y);
    h5::write(g.get(), "z", std::vector<Real>(n, 0));
    h5::write(g.get(), "u", both(f.u, nullptr));
    h5::write(g.get(), "v", both(f.v, nullptr));
    h5::write(g.get(), "p", both(f.p, &w.p));
    h5::write(g.get(), "n", both(f.n, &w.n));
    h5::write(g.get(), "kind", kind);
    h5::write(g.get(), "id", id);
    if (scene_.output.free_surface) {
      std::vector<std::uint8_t> fs(f.free_surface);
      fs.insert(fs.end(), w.free_surface.begin(), w.free_surface.end());
      h5::write(g.get(), "free_surface", fs);
    }
    if (scene_.output.nu_t) h5::write(g.get(), "nu_t", both(f.nu_t, nullptr));  // at the last step's x^n
    h5::Handle xdmf = h5::create_group(file.get(), "xdmf");
    std::vector<Real> xyz(3 * static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) xyz[3 * i] = x[i], xyz[3 * i + 1] = y[i];  // z = 0
    h5::write_rows(xdmf.get(), "xyz", xyz, 3);
    std::vector<std::int32_t> connectivity(n);
    std::iota(connectivity.begin(), connectivity.end(), 0);
    h5::write(xdmf.get(), "connectivity", connectivity);
  }
  commit_file(tmp, path);
  records_.push_back({index, solver.clock().t, solver.clock().step, n});
  write_index_();
  write_xdmf_();
}

void SnapshotWriter::write_index_() const {
  const std::string path = dir_ + "/" + particle_index, tmp = temp_path(path);
  {
    h5::Handle file = h5::create_file(tmp);
    h5::write_attr(file.get(), "kind_legend", std::string(kind_legend));
    h5::write_attr(file.get(), "scene", scene_.name);
    h5::write_attr(file.get(), "DL", scene_.mps.DL);
    h5::write_attr(file.get(), "NumSteps", static_cast<std::int64_t>(records_.size()));
    for (const auto& r : records_) h5::external_link(file.get(), step_group(r.index), step_file(r.index), "/" + step_group(r.index));
  }
  commit_file(tmp, path);
}

void SnapshotWriter::write_xdmf_() const {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& r : records_) {
    const std::string file = step_file(r.index) + ":/", src = file + step_group(r.index) + "/";
    auto item = [&](const std::string& path, const std::string& dims, const char* type, int precision) {
      x << "      <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
        << "\" Format=\"HDF\">" << path << "</DataItem>\n";
    };
    const std::string count = std::to_string(r.count);
    // ParaView's default reader (Xdmf3) reads interleaved XYZ only, and Polyvertex cells only with their connectivity
    x << "   <Grid Name=\"" << step_group(r.index) << "\" GridType=\"Uniform\">\n"
      << "    <Time Value=\"" << r.time << "\"/>\n"
      << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << r.count << "\" NodesPerElement=\"1\">\n";
    item(file + "xdmf/connectivity", count, "Int", 4);
    x << "    </Topology>\n"
      << "    <Geometry GeometryType=\"XYZ\">\n";
    item(file + "xdmf/xyz", count + " 3", "Float", 8);
    x << "    </Geometry>\n";
    auto attribute = [&](const char* field, const char* type, int precision) {
      x << "    <Attribute Name=\"" << field << "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
      item(src + field, count, type, precision);
      x << "    </Attribute>\n";
    };
    attribute("u", "Float", 8); attribute("v", "Float", 8); attribute("p", "Float", 8); attribute("n", "Float", 8);
    attribute("kind", "UChar", 1); attribute("id", "Int", 4);
    if (scene_.output.free_surface) attribute("free_surface", "UChar", 1);
    if (scene_.output.nu_t) attribute("nu_t", "Float", 8);
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_file_atomically(dir_ + "/particles.xdmf", x.str());
}

}  // namespace mps
