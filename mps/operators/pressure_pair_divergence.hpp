#pragma once
// The divergence that the pair term of Toyota's gradient makes, for the Poisson matrix.
//
// Toyota's symmetric gradient (pressure_gradient_toyota2005.hpp) splits into the difference form
// and a pair term,
//
//   d/n0 sum_j (p_i + p_j) r_ij w_ij / r_ij^2 = d/n0 sum_j (p_j - p_i) r_ij w_ij / r_ij^2 + (2d/n0) p_i S_i,
//   S_i = sum_j r_ij w_ij / r_ij^2       (r_ij = r_j - r_i; zero in a full, regular support)
//
// The Poisson equation <lap p> = rho/dt <div u*> removes the divergence of the first part only
// (<div grad p> ~ <lap p>). The second pushes particles away from the side where their support
// is crowded, in proportion to p_i; left out of the equation, its divergence comes back in the
// next step's source and the pressure of a moving column swings from step to step (the dam break
// at DL = a/20: 530 Pa RMS about a 2 ms running mean at the floor, 47% of rho g 2a; at a/40
// the run tore apart). Its divergence is linear in p and has the Laplacian's stencil, so it
// goes into the matrix:
//
//   <lap p>_i + <div (2d/n0) p S>_i = rho/dt <div u*>_i,   <div v>_i = sum_j (v_j - v_i) . g_ij,
//
// row i gains (2d/n0) S_j . g_ij on p_j for every neighbour j the pressure moves, and
// -(2d/n0) S_i . G_i on p_i, G_i = sum_j g_ij over the whole support (walls and ghosts do not
// move: their v_j = 0). g_ij is the divergence the source uses (number_density_rate.hpp or
// divergence.hpp). The matrix is no longer symmetric.
#include <span>

#include "mps/operators/divergence.hpp"
#include "mps/types.hpp"

namespace mps {

/// G_i = sum_j g_ij over one neighbour set, for the divergence weight g.
template <class W, class G>
Vec2 divergence_weight_sum(const W& w, const G& g, Real xi, Real yi, const Real* xj, const Real* yj, std::span<const int> js) {
  Vec2 s;
  for (const int j : js) {
    const Vec2 gij = g(w, xj[j] - xi, yj[j] - yi);
    s.x += gij.x;
    s.y += gij.y;
  }
  return s;
}

/// S_i = sum_j r_ij w_ij / r_ij^2 over one neighbour set: the MPS divergence's pair weight summed.
template <class W>
Vec2 pair_asymmetry_sum(const W& w, Real xi, Real yi, const Real* xj, const Real* yj, std::span<const int> js) {
  return divergence_weight_sum(w, MpsDivergenceWeight{1}, xi, yi, xj, yj, js);
}

}  // namespace mps
