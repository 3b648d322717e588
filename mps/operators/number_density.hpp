#pragma once
// Particle number density (Koshizuka & Oka 1996, eq. 4):
//
//   n_i = sum_{j != i} w(|r_j - r_i|)
//
// One neighbour set per call, so fluid-fluid and fluid-wall parts stay visible terms.
#include <span>

#include "mps/operators/pairs.hpp"
#include "mps/types.hpp"

namespace mps {

/// sum_j w_ij over one pair set (operators/pairs.hpp)
template <class P>
Real number_density(const P& pairs) {
  Real n = 0;
  pairs.each([&](int, Real, Real, auto w_ij) { n += w_ij.value(); });
  return n;
}

template <class W>
Real number_density_sum(const W& w, Real xi, Real yi, const Real* xj, const Real* yj,
                        std::span<const int> js) {
  return number_density(Pairs<W>{w, xi, yi, xj, yj, js});
}

}  // namespace mps
