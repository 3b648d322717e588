#pragma once
// MPS gradient of a vector field, the tensor form of gradient.hpp (Koshizuka & Oka 1996, eq. 6
// applied to each component; Shakibaeinia & Jin 2010, eq. 14 for the SPS strain rate):
//
//   <grad u>_i = d/n0 sum_{j != i} (u_j - u_i) (x) (r_j - r_i) / |r_j - r_i|^2 w_ij
//
// Returns the sum over one neighbour set; the caller scales the total by d/n0.
#include <span>

#include "mps/operators/pairs.hpp"
#include "mps/types.hpp"

namespace mps {

/// du_a/dx_b: ux = du/dx, uy = du/dy, vx = dv/dx, vy = dv/dy.
struct Tensor2 {
  Real ux = 0, uy = 0, vx = 0, vy = 0;
  Tensor2& operator+=(const Tensor2& o) { ux += o.ux; uy += o.uy; vx += o.vx; vy += o.vy; return *this; }
};
inline Tensor2 operator*(Real s, Tensor2 t) { return {s * t.ux, s * t.uy, s * t.vx, s * t.vy}; }

/// Pass null (uj, vj) for sources at rest (no-slip wall and ghost particles).
template <class P>
Tensor2 velocity_gradient(const P& pairs, Vec2 u_i, const Real* uj, const Real* vj) {
  Tensor2 g;
  pairs.each([&](int j, Real dx, Real dy, auto w) {
    const Real f = w.over_r2();
    const Real du = (uj ? uj[j] : Real(0)) - u_i.x, dv = (vj ? vj[j] : Real(0)) - u_i.y;
    g.ux += f * du * dx;
    g.uy += f * du * dy;
    g.vx += f * dv * dx;
    g.vy += f * dv * dy;
  });
  return g;
}

template <class W>
Tensor2 velocity_gradient_sum(const W& w, Real xi, Real yi, Vec2 u_i, const Real* xj, const Real* yj,
                              const Real* uj, const Real* vj, std::span<const int> js) {
  return velocity_gradient(Pairs<W>{w, xi, yi, xj, yj, js}, u_i, uj, vj);
}

}  // namespace mps
