#include "mps/io/checkpoint.hpp"

#include <stdexcept>

#include "mps/io/atomic_file.hpp"
#include "mps/io/h5.hpp"

namespace mps {

void write_checkpoint(const std::string& path, const Solver& solver, const RunProgress& pr,
                      const std::string& scene_hash) {
  const std::string tmp = temp_path(path);
  {
    const FluidParticles& f = solver.fluid();
    const WallParticles& w = solver.wall();
    h5::Handle file = h5::create_file(tmp);
    const hid_t r = file.get();
    h5::write_attr(r, "scene_hash", scene_hash);
    h5::write_attr(r, "t", solver.clock().t);
    h5::write_attr(r, "dt", solver.clock().dt);
    h5::write_attr(r, "step", static_cast<std::int64_t>(solver.clock().step));
    h5::write_attr(r, "next_snapshot", pr.next_snapshot);
    h5::write_attr(r, "next_probe", pr.next_probe);
    h5::write_attr(r, "probe_rows", static_cast<std::int64_t>(pr.probe_rows));
    h5::write_attr(r, "wall_seconds", pr.wall_seconds);
    h5::write_attr(r, "cpu_seconds", pr.cpu_seconds);
    h5::Handle fg = h5::create_group(r, "fluid");
    for (auto [name, a] : {std::pair{"x", &f.x}, {"y", &f.y}, {"u", &f.u}, {"v", &f.v}, {"p", &f.p}, {"n", &f.n}})
      h5::write(fg.get(), name, *a);
    h5::write(fg.get(), "id", f.id);
    h5::write(fg.get(), "free_surface", f.free_surface);
    h5::write(fg.get(), "role", f.role);
    // the neighbour lists, when they still hold: the restart rebuilds them where they were built
    h5::write_attr(r, "step_displacement", solver.step_displacement());
    if (solver.lists_held()) {
      h5::write(fg.get(), "x_listed", f.x_listed);
      h5::write(fg.get(), "y_listed", f.y_listed);
    }
    // the held viscous and turbulent accelerations (models/viscous_hold.hpp): each particle's,
    // with its stress, x^{n-1}, travel and held time
    if (solver.holds_explicit_forces()) {
      for (auto [name, a] : {std::pair{"ax_held", &f.ax_explicit}, {"ay_held", &f.ay_explicit}, {"x_last", &f.x_last}, {"y_last", &f.y_last},
                             {"held_travel", &f.held_travel}, {"held_time", &f.held_time}})
        h5::write(fg.get(), name, *a);
      if (f.sps)
        for (auto [name, a] : {std::pair{"nu_t_held", &f.nu_t}, {"tau_xx_held", &f.tau_xx}, {"tau_xy_held", &f.tau_xy}, {"tau_yy_held", &f.tau_yy}})
          h5::write(fg.get(), name, *a);
      h5::write(fg.get(), "hold_limit", std::vector<Real>{solver.viscous_hold_limit()});
    }
    if (solver.open()) {  // the storage pool and the state of the open boundaries
      h5::Handle og = h5::create_group(r, "open_boundaries");
      h5::write(og.get(), "stored_ids", solver.pool().ids());
      const InflowState& in = solver.inflow()->state();
      const OutflowState& out = solver.outflow()->state();
      h5::write(og.get(), "inflow", std::vector<Real>{in.level, in.rear_x, static_cast<Real>(in.released)});
      h5::write(og.get(), "outflow", std::vector<Real>{out.lead_x, static_cast<Real>(out.returned)});
    }
    h5::Handle wg = h5::create_group(r, "wall");
    h5::write(wg.get(), "p", w.p);
    h5::write(wg.get(), "n", w.n);
    h5::write(wg.get(), "free_surface", w.free_surface);
    h5::Handle sg = h5::create_group(r, "snapshots");
    std::vector<std::int64_t> index, step, count;
    std::vector<Real> time;
    for (const auto& s : pr.snapshots) {
      index.push_back(s.index); step.push_back(s.step); count.push_back(s.count); time.push_back(s.time);
    }
    h5::write(sg.get(), "index", index);
    h5::write(sg.get(), "time", time);
    h5::write(sg.get(), "step", step);
    h5::write(sg.get(), "count", count);
  }
  commit_file(tmp, path);
}

RunProgress read_checkpoint(const std::string& path, Solver& solver, const std::string& scene_hash) {
  h5::Handle file = h5::open_file(path);
  const hid_t r = file.get();
  if (h5::read_attr_string(r, "scene_hash") != scene_hash)
    throw std::runtime_error("error: " + path + ": scene_hash: the checkpoint of this run's scene.json (" + scene_hash +
                             "); the scene was changed since the checkpoint was written");
  RunProgress pr;
  Clock c;
  c.t = h5::read_attr_double(r, "t");
  c.dt = h5::read_attr_double(r, "dt");
  c.step = h5::read_attr_int(r, "step");
  pr.next_snapshot = h5::read_attr_double(r, "next_snapshot");
  pr.next_probe = h5::read_attr_double(r, "next_probe");
  pr.probe_rows = static_cast<std::size_t>(h5::read_attr_int(r, "probe_rows"));
  pr.wall_seconds = h5::read_attr_double(r, "wall_seconds");
  pr.cpu_seconds = h5::read_attr_double(r, "cpu_seconds");

  FluidParticles& f = solver.fluid_state();
  WallParticles& w = solver.wall_state();
  h5::Handle fg = h5::open_group(r, "fluid");
  const auto x = h5::read<Real>(fg.get(), "x");
  if (solver.open() ? static_cast<int>(x.size()) > solver.total_particles() : static_cast<int>(x.size()) != f.size())
    throw std::runtime_error("error: " + path + ": fluid/x: " + std::to_string(f.size()) + " fluid particles as the scene builds, got " +
                             std::to_string(x.size()));
  f.resize(static_cast<int>(x.size()));
  f.x = x;
  f.y = h5::read<Real>(fg.get(), "y");
  f.u = h5::read<Real>(fg.get(), "u");
  f.v = h5::read<Real>(fg.get(), "v");
  f.p = h5::read<Real>(fg.get(), "p");
  f.n = h5::read<Real>(fg.get(), "n");
  f.id = h5::read<std::int32_t>(fg.get(), "id");
  f.free_surface = h5::read<std::uint8_t>(fg.get(), "free_surface");
  f.role = h5::read<std::uint8_t>(fg.get(), "role");
  // a checkpoint without them (the lists were due for a rebuild) rebuilds at x
  const bool listed = h5::exists(fg.get(), "x_listed");
  if (listed) {
    f.x_listed = h5::read<Real>(fg.get(), "x_listed");
    f.y_listed = h5::read<Real>(fg.get(), "y_listed");
  }
  solver.resume_lists(listed, h5::has_attr(r, "step_displacement") ? h5::read_attr_double(r, "step_displacement") : Real(0));
  // a checkpoint without them evaluates every particle's at its first step
  if (h5::exists(fg.get(), "hold_limit") && (!f.sps || h5::exists(fg.get(), "tau_xx_held"))) {
    for (auto [name, a] : {std::pair{"ax_held", &f.ax_explicit}, {"ay_held", &f.ay_explicit}, {"x_last", &f.x_last}, {"y_last", &f.y_last},
                           {"held_travel", &f.held_travel}, {"held_time", &f.held_time}})
      *a = h5::read<Real>(fg.get(), name);
    if (f.sps)
      for (auto [name, a] : {std::pair{"nu_t_held", &f.nu_t}, {"tau_xx_held", &f.tau_xx}, {"tau_xy_held", &f.tau_xy}, {"tau_yy_held", &f.tau_yy}})
        *a = h5::read<Real>(fg.get(), name);
    solver.resume_viscous_hold(h5::read<Real>(fg.get(), "hold_limit").at(0));
  } else {
    for (int i = 0; i < f.size(); ++i) clear_held(f, i);
  }
  if (solver.open()) {
    h5::Handle og = h5::open_group(r, "open_boundaries");
    solver.pool_state().ids() = h5::read<std::int32_t>(og.get(), "stored_ids");
    // The run conserves the checkpoint's count. The scene builds the same count unless the code
    // that builds the water at t = 0 changed since (a continued run does not start over).
    const int held = static_cast<int>(x.size() + solver.pool_state().ids().size());
    if (held > solver.total_particles())
      throw std::runtime_error("error: " + path + ": open_boundaries/stored_ids: at most " + std::to_string(solver.total_particles()) +
                               " active + stored particles, as the scene builds, got " + std::to_string(held));
    solver.restore_total_particles(held);
    solver.pool_state().ids().reserve(held);
    const auto in = h5::read<Real>(og.get(), "inflow");
    const auto out = h5::read<Real>(og.get(), "outflow");
    solver.inflow_state()->set_state({in[0], in[1], static_cast<long>(in[2])});
    solver.outflow_state()->set_state({out[0], static_cast<long>(out[1])});
  }
  h5::Handle wg = h5::open_group(r, "wall");
  w.p = h5::read<Real>(wg.get(), "p");
  w.n = h5::read<Real>(wg.get(), "n");
  w.free_surface = h5::read<std::uint8_t>(wg.get(), "free_surface");
  h5::Handle sg = h5::open_group(r, "snapshots");
  const auto index = h5::read<std::int64_t>(sg.get(), "index");
  const auto time = h5::read<Real>(sg.get(), "time");
  const auto step = h5::read<std::int64_t>(sg.get(), "step");
  const auto count = h5::read<std::int64_t>(sg.get(), "count");
  for (std::size_t k = 0; k < index.size(); ++k)
    pr.snapshots.push_back({static_cast<int>(index[k]), time[k], static_cast<long>(step[k]), static_cast<int>(count[k])});
  solver.set_clock(c);
  return pr;
}

}  // namespace mps
