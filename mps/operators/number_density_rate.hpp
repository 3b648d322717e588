#pragma once
// Rate of change of the particle number density and the velocity divergence it measures
// (Khayyer & Gotoh 2009, Coastal Eng. 56, the "higher-order source", there for w = re/r - 1):
//
//   Dn_i/Dt = sum_{j != i} dw/dr(r_ij) (r_j - r_i) . (u_j - u_i) / r_ij
//   <div u>_i = -(1/n0) Dn_i/Dt                         (continuity, (1/n) Dn/Dt = -div u)
//
// Dn/Dt is the exact time derivative of n_i = sum_j w(r_ij) for the velocities given, so a
// Poisson source built on it speaks of the same quantity as the number-density error beside it.
// Returns the sum over one neighbour set; pass null for a field that is zero on these sources
// (walls at rest).
#include <cmath>
#include <span>

#include "mps/types.hpp"

namespace mps {

template <class W>
Real number_density_rate_sum(const W& w, Real xi, Real yi, Vec2 u_i, const Real* xj, const Real* yj,
                             const Real* uj, const Real* vj, std::span<const int> js) {
  Real rate = 0;
  for (const int j : js) {
    const Real dx = xj[j] - xi, dy = yj[j] - yi;
    const Real r = std::sqrt(dx * dx + dy * dy);
    const Real u_j = uj ? uj[j] : Real(0), v_j = vj ? vj[j] : Real(0);
    rate += w.derivative(r) * ((u_j - u_i.x) * dx + (v_j - u_i.y) * dy) / r;
  }
  return rate;
}

/// The pair weight g_ij of <div u>_i = sum_j (u_j - u_i) . g_ij: -(1/n0) dw/dr (r_j - r_i)/r_ij.
struct NumberDensityRateWeight {
  Real n0;
  template <class W>
  Vec2 operator()(const W& w, Real dx, Real dy) const {
    const Real r = std::sqrt(dx * dx + dy * dy);
    const Real s = -w.derivative(r) / (n0 * r);
    return {s * dx, s * dy};
  }
};

}  // namespace mps
