#include "mps/health.hpp"

#include <cmath>
#include <cstdio>

#include "mps/geometry.hpp"

namespace mps {

std::optional<HealthFailure> check_fluid(const Scene& scene, const FluidParticles& f, Real n0) {
  // One pass in parallel finds the first offending particle of each kind; the message is built once.
  enum Problem { none = 0, not_finite, outside, in_wall, dense };
  const int np = f.size();
  // A fluid particle has crossed a wall when it is past the wall-particle layer: inside the
  // rectangle the solid's lattice points fill (geometry.hpp, lattice_box; the wall particles sit
  // DL/2 inside its faces) by more than DL/2. Closer to the face it is a squeezed film, which
  // collisions push back.
  const Real DL = scene.mps.DL, h = DL / 2;
  auto past_wall_layer = [&](Real x, Real y) {
    for (const Box& w : scene.particle_walls) {
      const Box b = lattice_box(w, DL);
      if (x > b.min.x + h && x < b.max.x - h && y > b.min.y + h && y < b.max.y - h) return true;
    }
    return false;
  };
  int worst = np, problem = none;
#pragma omp parallel for schedule(static) reduction(min : worst)
  for (int i = 0; i < np; ++i) {
    const bool finite = std::isfinite(f.x[i]) && std::isfinite(f.y[i]) && std::isfinite(f.u[i]) &&
                        std::isfinite(f.v[i]) && std::isfinite(f.p[i]);
    bool bad = !finite || !scene.particle_domain.contains(f.x[i], f.y[i]) ||
               f.n[i] > scene.mps.max_density_ratio * n0;
    bad = bad || past_wall_layer(f.x[i], f.y[i]);
    if (bad) worst = std::min(worst, i);
  }
  if (worst == np) return std::nullopt;
  const int i = worst;
  char buf[256];
  const bool finite = std::isfinite(f.x[i]) && std::isfinite(f.y[i]) && std::isfinite(f.u[i]) &&
                      std::isfinite(f.v[i]) && std::isfinite(f.p[i]);
  if (!finite) problem = not_finite;
  else if (!scene.particle_domain.contains(f.x[i], f.y[i])) problem = outside;
  else if (f.n[i] > scene.mps.max_density_ratio * n0) problem = dense;
  else problem = in_wall;
  switch (problem) {
    case not_finite:
      std::snprintf(buf, sizeof buf, "NaN or Inf in the state of fluid particle %d (x %g, y %g, u %g, v %g, p %g)",
                    f.id[i], f.x[i], f.y[i], f.u[i], f.v[i], f.p[i]);
      break;
    case outside:
      std::snprintf(buf, sizeof buf, "fluid particle %d left the domain at (%g, %g)", f.id[i], f.x[i], f.y[i]);
      break;
    case dense:
      std::snprintf(buf, sizeof buf, "number density n/n0 = %g of fluid particle %d at (%g, %g) exceeds mps.health.max_density_ratio = %g",
                    f.n[i] / n0, f.id[i], f.x[i], f.y[i], scene.mps.max_density_ratio);
      break;
    default:
      std::snprintf(buf, sizeof buf, "fluid particle %d crossed the wall-particle layer at (%g, %g)", f.id[i], f.x[i], f.y[i]);
  }
  return HealthFailure{buf, f.id[i]};
}

}  // namespace mps
