#include "mps/observers/fluid_fraction.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

namespace {

Box bounds_of(const std::vector<Real>& x, const std::vector<Real>& y) {
  Box b{{0, 0}, {1, 1}};
  if (x.empty()) return b;
  b.min = b.max = {x[0], y[0]};
  for (std::size_t i = 1; i < x.size(); ++i) {
    b.min.x = std::min(b.min.x, x[i]); b.min.y = std::min(b.min.y, y[i]);
    b.max.x = std::max(b.max.x, x[i]); b.max.y = std::max(b.max.y, y[i]);
  }
  return b;
}

}  // namespace

FluidFraction::FluidFraction(const FluidParticles& fluid, const WallParticles& wall, const StartLattice& lattice, Real re)
    : fluid_(fluid), wall_(wall), lattice_(lattice), w_{re} {
  // Points outside a grid fall into its border cells, whose 3x3 neighbourhood still covers every
  // particle within re of them, so queries anywhere are exact.
  fluid_grid_.reset(bounds_of(fluid.x, fluid.y), re);
  fluid_grid_.bin(fluid.x.data(), fluid.y.data(), fluid.size());
  wall_grid_.reset(bounds_of(wall.x, wall.y), re);
  wall_grid_.bin(wall.x.data(), wall.y.data(), wall.size());
}

Real FluidFraction::kernel_sum_(const CellGrid& grid, const Real* x, const Real* y, Vec2 P) const {
  Real sum = 0;
  const auto& order = grid.order();
  grid.for_each_range_around(P.x, P.y, [&](int begin, int end) {
    for (int k = begin; k < end; ++k) {
      const int j = order[k];
      const Real dx = x[j] - P.x, dy = y[j] - P.y;
      sum += w_.of_r2(dx * dx + dy * dy);
    }
  });
  return sum;
}

Real FluidFraction::lattice_sum_(Vec2 P) const {
  Real n = 0;
  lattice_.for_each_point_near(P, w_.re + lattice_.DL, [&](Vec2 q, int, int) {
    const Real dx = q.x - P.x, dy = q.y - P.y;
    n += w_.of_r2(dx * dx + dy * dy);
  });
  return n;
}

Real FluidFraction::at(Vec2 P) const {
  const Real fluid = kernel_sum_(fluid_grid_, fluid_.x.data(), fluid_.y.data(), P);
  const Real solid = wall_.size() > 0 ? kernel_sum_(wall_grid_, wall_.x.data(), wall_.y.data(), P) : Real(0);
  const Real open = lattice_sum_(P) - solid;
  return open > 1e-9 ? fluid / open : Real(0);
}

Vec2 FluidFraction::surface_on_segment(Vec2 wet, Vec2 dry) const {
  const Real length = std::hypot(dry.x - wet.x, dry.y - wet.y);
  const int n = std::max(1, static_cast<int>(std::ceil(length / (lattice_.DL / 4))));
  auto point = [&](int k) { const Real s = Real(k) / n; return Vec2{dry.x + s * (wet.x - dry.x), dry.y + s * (wet.y - dry.y)}; };
  Real f_prev = at(point(0));
  if (f_prev >= 0.5) return dry;
  for (int k = 1; k <= n; ++k) {
    const Real f = at(point(k));
    if (f >= 0.5) {
      const Real s = (0.5 - f_prev) / (f - f_prev);  // linear between the two samples
      const Vec2 a = point(k - 1), b = point(k);
      return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)};
    }
    f_prev = f;
  }
  return wet;
}

}  // namespace mps
