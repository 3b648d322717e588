#pragma once
// Rate of change of the particle number density and the velocity divergence it measures
// (Khayyer & Gotoh 2009, Coastal Eng. 56, the "higher-order source", there for w = re/r - 1):
//
//   Dn_i/Dt = sum_{j != i} dw/dr(r_ij) (r_j - r_i) . (u_j - u_i) / r_ij
//   <div u>_i = -(1/n0) Dn_i/Dt                         (continuity, (1/n) Dn/Dt = -div u)
//
// Dn/Dt is the exact time derivative of n_i = sum_j w(r_ij) for the velocities given, so a
// Poisson source built on it speaks of the same quantity as the number-density error beside it.
// As a pair weight for weighted_divergence_sum (divergence.hpp):
//
//   <div u>_i = sum_j (u_j - u_i) . g_ij,   g_ij = -(1/n0) dw/dr (r_j - r_i) / r_ij
#include <cmath>

#include "mps/types.hpp"

namespace mps {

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
