#pragma once
// MPS divergence of a vector field (Koshizuka & Oka 1996; Shakibaeinia & Jin 2010, eq. 9):
//
//   <div u>_i = d/n0 sum_{j != i} (u_j - u_i) . (r_j - r_i) / |r_j - r_i|^2 w_ij
//
// written as sum_j (u_j - u_i) . g_ij with the pair weight g_ij = d/n0 (r_j - r_i) w_ij / r_ij^2
// (MpsDivergenceWeight). The same sum with another weight gives the divergence measured by the
// number density's rate (number_density_rate.hpp). Pass null for a field that is zero on these
// sources (walls at rest).
#include <span>

#include "mps/types.hpp"

namespace mps {

/// The pair weight g_ij of <div u>_i = sum_j (u_j - u_i) . g_ij: d/n0 (r_j - r_i) w_ij / r_ij^2.
struct MpsDivergenceWeight {
  Real d_over_n0;
  template <class W>
  Vec2 operator()(const W& w, Real dx, Real dy) const {
    const Real r2 = dx * dx + dy * dy;
    const Real s = d_over_n0 * w.of_r2(r2) / r2;
    return {s * dx, s * dy};
  }
};

/// sum_j (u_j - u_i) . g_ij over one neighbour set, for the pair weight g.
template <class W, class G>
Real weighted_divergence_sum(const W& w, const G& g, Real xi, Real yi, Vec2 u_i, const Real* xj, const Real* yj,
                             const Real* uj, const Real* vj, std::span<const int> js) {
  Real div = 0;
  for (const int j : js) {
    const Vec2 gij = g(w, xj[j] - xi, yj[j] - yi);
    const Real u_j = uj ? uj[j] : Real(0), v_j = vj ? vj[j] : Real(0);
    div += (u_j - u_i.x) * gij.x + (v_j - u_i.y) * gij.y;
  }
  return div;
}

/// The MPS divergence's sum over one neighbour set; the caller scales the total by d/n0.
template <class W>
Real divergence_sum(const W& w, Real xi, Real yi, Vec2 u_i, const Real* xj, const Real* yj,
                    const Real* uj, const Real* vj, std::span<const int> js) {
  return weighted_divergence_sum(w, MpsDivergenceWeight{1}, xi, yi, u_i, xj, yj, uj, vj, js);
}

}  // namespace mps
