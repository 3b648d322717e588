#pragma once
// MPS Laplacian (Koshizuka & Oka 1996, eq. 7):
//
//   <lap phi>_i = 2d / (lambda n0) sum_{j != i} (phi_j - phi_i) w_ij
//
// with lambda = sum r_ij^2 w_ij / sum w_ij of the full lattice (lattice.hpp). Returns the sum
// over one neighbour set; the caller scales the total by 2d/(lambda n0). The vector form sums
// both components in one pass (viscous term nu lap u).
#include <span>

#include "mps/operators/pairs.hpp"
#include "mps/types.hpp"

namespace mps {

template <class W>
Real laplacian_sum(const W& w, Real xi, Real yi, Real phi_i, const Real* xj, const Real* yj,
                   const Real* phi, std::span<const int> js) {
  Real lap = 0;
  for (const int j : js) {
    const Real dx = xj[j] - xi, dy = yj[j] - yi;
    lap += (phi[j] - phi_i) * w.of_r2(dx * dx + dy * dy);
  }
  return lap;
}

/// Same sum for a vector field whose source values are (uj, vj); pass null for a field that is
/// zero on these sources (a no-slip wall at rest).
template <class P>
Vec2 laplacian(const P& pairs, Vec2 u_i, const Real* uj, const Real* vj) {
  Vec2 lap;
  pairs.each([&](int j, Real, Real, auto w) {
    const Real w_ij = w.value();
    const Real u_j = uj ? uj[j] : Real(0), v_j = vj ? vj[j] : Real(0);
    lap.x += (u_j - u_i.x) * w_ij;
    lap.y += (v_j - u_i.y) * w_ij;
  });
  return lap;
}

template <class W>
Vec2 laplacian_sum(const W& w, Real xi, Real yi, Vec2 u_i, const Real* xj, const Real* yj,
                   const Real* uj, const Real* vj, std::span<const int> js) {
  return laplacian(Pairs<W>{w, xi, yi, xj, yj, js}, u_i, uj, vj);
}

}  // namespace mps
