#include "mps/observers/observers.hpp"

#include <cmath>
#include <optional>

#include "mps/loop.hpp"
#include "mps/observers/fluid_fraction.hpp"
#include "mps/observers/shepard.hpp"

namespace mps {

std::vector<std::string> Observers::columns() const {
  std::vector<std::string> c{"t"};
  const auto& o = scene_.observers;
  if (o.surge_front) c.push_back("front_x");
  if (o.column_height) c.push_back("column_height");
  for (std::size_t k = 0; k < o.pressure_points.size(); ++k) c.push_back("p" + std::to_string(k));
  if (o.kinematics) {
    c.push_back("max_speed");
    c.push_back("kinetic_energy");
  }
  if (scene_.inflow) {
    if (scene_.sampling) c.push_back("upstream_depth");
    for (const char* k : {"inflow_level", "volume_in", "volume_out", "active", "stored"}) c.push_back(k);
  }
  return c;
}

std::vector<Real> Observers::sample(const Solver& solver) const {
  const FluidParticles& f = solver.fluid();
  const auto& o = scene_.observers;
  const Real DL = scene_.mps.DL;
  const int nf = f.size();
  std::vector<Real> row{solver.clock().t};
  const bool upstream = scene_.inflow && scene_.sampling;
  std::optional<FluidFraction> F;
  if (o.surge_front || o.column_height || upstream) F.emplace(f, solver.wall(), solver.scene().start_lattice(), solver.re());
  if (o.surge_front || o.column_height) {
    if (o.surge_front) row.push_back(F->surface_on_segment(o.surge_front->wet, o.surge_front->dry).x);
    if (o.column_height) row.push_back(F->surface_on_segment(o.column_height->wet, o.column_height->dry).y);
  }
  if (!o.pressure_points.empty()) {
    const CubicSpiky w{solver.re()};  // interpolation weight; any MPS weight would do
    for (const Vec2& P : o.pressure_points) {
      const ShepardSums sums = shepard_sums(f, w, P);
      row.push_back(sums.w > 0 ? sums.p / sums.w : Real(0));  // no water within re: the air's gauge pressure
    }
  }
  if (o.kinematics) {
    Real e = 0;
    for (int i = 0; i < nf; ++i) e += f.u[i] * f.u[i] + f.v[i] * f.v[i];
    row.push_back(solver.max_speed());
    row.push_back(0.5 * scene_.fluid.density * DL * DL * e);
  }
  if (scene_.inflow) {
    if (upstream) {  // the surface on the vertical line at the upstream station, bed (y = 0) to top
      const Real x = scene_.sampling->upstream_station;
      row.push_back(F->surface_on_segment({x, 0.0}, {x, scene_.domain.max.y}).y);
    }
    row.push_back(solver.inflow()->level());
    row.push_back(DL * DL * solver.inflow()->state().released);   // water delivered, m^2 per unit breadth
    row.push_back(DL * DL * solver.outflow()->state().returned);  // water that left
    row.push_back(f.size());
    row.push_back(solver.pool().stored());
  }
  return row;
}

}  // namespace mps
