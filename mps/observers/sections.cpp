#include "mps/observers/sections.hpp"

#include <cmath>
#include <limits>

#include "mps/observers/fluid_fraction.hpp"
#include "mps/observers/mls.hpp"
#include "mps/operators/weight_function.hpp"

namespace mps {

ChannelSampler::ChannelSampler(const Scene& scene, const std::string& dir)
    : scene_(scene),
      active_(scene.sampling && (scene.sampling->stations || !scene.sampling->sections.empty())),
      surface_(dir + "/surface.csv", {"t", "x", "eta"}),
      sections_(dir + "/sections.csv", {"t", "x", "y", "alpha", "u", "v", "p"}) {}

Real ChannelSampler::solid_top_(Real x) const {
  Real top = 0;  // the bed
  for (const Box& w : scene_.walls)
    if (w.min.x <= x && x <= w.max.x) top = std::max(top, w.max.y);
  return top;
}

void ChannelSampler::sample(const Solver& solver) {
  if (!active_) return;
  const auto& sa = *scene_.sampling;
  const Real DL = scene_.mps.DL, t = solver.clock().t, top = scene_.domain.max.y;
  const FluidFraction F(solver.fluid(), solver.wall(), solver.scene().start_lattice(), solver.re());
  if (sa.stations) {
    const int n = static_cast<int>(std::lround((sa.stations_to - sa.stations_from) / sa.stations_spacing)) + 1;
    for (int k = 0; k < n; ++k) {
      const Real x = sa.stations_from + k * sa.stations_spacing;
      surface_.add({t, x, F.surface_on_segment({x, solid_top_(x)}, {x, top}).y});
    }
  }
  const FluidParticles& f = solver.fluid();
  const CubicSpiky w{solver.re()};
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  for (const Real x : sa.sections) {
    for (Real y = solid_top_(x) + 0.25 * DL; y < top; y += 0.5 * DL) {
      const Real alpha = F.at({x, y});
      const MlsValue m = mls_interpolate(f, w, {x, y});
      const bool wet = alpha > 0 && m.weight > 0;
      sections_.add({t, x, y, alpha, wet ? m.u : nan, wet ? m.v : nan, wet ? m.p : nan});
    }
  }
}

void ChannelSampler::write() const {
  if (!active_) return;
  if (scene_.sampling->stations) surface_.write();
  if (!scene_.sampling->sections.empty()) sections_.write();
}

void ChannelSampler::load_until(Real t) {
  if (!active_) return;
  if (scene_.sampling->stations) surface_.load_until(t);
  if (!scene_.sampling->sections.empty()) sections_.load_until(t);
}

}  // namespace mps
