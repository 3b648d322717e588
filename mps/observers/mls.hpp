#pragma once
// Linear moving-least-squares interpolation of the fluid particles at a point P (used by the
// observers, not in the time step; Lancaster & Salkauskas 1981, in particle methods Dilts 1999):
//
//   f(P) = a,  (a, b) = argmin sum_j w(|r_j - P|) ( f_j - a - b . (r_j - P) )^2
//
// i.e. M [a, b] = sum_j w_j [1, d_j] f_j with M = sum_j w_j [1, d_j]^T [1, d_j], d_j = r_j - P.
// It reproduces any field linear in x and y exactly, also where the support is cut by a wall
// or the free surface (where the Shepard average sum f_j w_j / sum w_j is biased towards the
// interior). Where M is near singular (fewer than three neighbours off one line) it falls back
// to the Shepard average.
#include <Eigen/Dense>

#include "mps/operators/weight_function.hpp"
#include "mps/particles.hpp"

namespace mps {

struct MlsValue {
  Real u = 0, v = 0, p = 0;
  Real weight = 0;   // sum_j w_j (0: no particle within re of P)
  bool linear = false;  // false: the Shepard fallback
};

inline MlsValue mls_interpolate(const FluidParticles& f, const CubicSpiky& w, Vec2 P) {
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  Eigen::Matrix<double, 3, 3> B = Eigen::Matrix3d::Zero();  // columns: right-hand sides for u, v, p
  const Real re2 = w.re * w.re;
  for (int i = 0; i < f.size(); ++i) {
    const Real dx = f.x[i] - P.x, dy = f.y[i] - P.y, r2 = dx * dx + dy * dy;
    if (r2 >= re2) continue;
    const Real w_i = w.of_r2(r2);
    const Eigen::Vector3d q(1, dx, dy);
    M.noalias() += w_i * q * q.transpose();
    B.noalias() += w_i * q * Eigen::RowVector3d(f.u[i], f.v[i], f.p[i]);
  }
  MlsValue out;
  out.weight = M(0, 0);
  if (out.weight <= 0) return out;
  // scale-free test of the moment matrix: the spread of d_j relative to re, |det| of the
  // normalised second moments
  const Real s = 1 / w.re;
  Eigen::Matrix3d Mn = M / M(0, 0);
  Mn.row(1) *= s, Mn.row(2) *= s, Mn.col(1) *= s, Mn.col(2) *= s;
  if (std::abs(Mn.determinant()) > 1e-6) {
    const Eigen::Matrix3d coef = M.ldlt().solve(B);
    out.u = coef(0, 0), out.v = coef(0, 1), out.p = coef(0, 2), out.linear = true;
  } else {
    out.u = B(0, 0) / M(0, 0), out.v = B(0, 1) / M(0, 0), out.p = B(0, 2) / M(0, 0);
  }
  return out;
}

}  // namespace mps
