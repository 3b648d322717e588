#include "mps/lattice.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "mps/operators/weight_function.hpp"

namespace mps {

template <class W>
LatticeConstants lattice_constants(const W& w, const StartLattice& lattice) {
  Real sum_w = 0, sum_r2w = 0;
  int count = 0;
  auto add = [&](Real r2) {
    const Real w_ij = w.of_r2(r2);
    if (w_ij <= 0) return;
    sum_w += w_ij;
    sum_r2w += r2 * w_ij;
    ++count;
  };
  if (lattice.kind == LatticeKind::square) {  // summed in this order since the first runs: the same n0 to the last bit
    const Real DL = lattice.DL;
    const int K = static_cast<int>(std::ceil(w.re / DL)) + 1;
    for (int i = -K; i <= K; ++i)
      for (int j = -K; j <= K; ++j)
        if (i != 0 || j != 0) add((Real(i) * i + Real(j) * j) * DL * DL);
  } else {
    const Vec2 c = lattice.point(0, 0);
    lattice.for_each_point_near(c, w.re + lattice.DL, [&](Vec2 q, int i, int j) {
      if (i != 0 || j != 0) add((q.x - c.x) * (q.x - c.x) + (q.y - c.y) * (q.y - c.y));
    });
  }
  return {sum_w, sum_r2w / sum_w, count};
}

template LatticeConstants lattice_constants(const CubicSpiky&, const StartLattice&);
template LatticeConstants lattice_constants(const KoshizukaOka1996&, const StartLattice&);

int lattice_neighbour_count(Real radius, Real DL) {
  const int K = static_cast<int>(std::ceil(radius / DL)) + 1;
  int count = 0;
  for (int i = -K; i <= K; ++i)
    for (int j = -K; j <= K; ++j)
      if ((i != 0 || j != 0) && (Real(i) * i + Real(j) * j) * DL * DL < radius * radius) ++count;
  return count;
}

Matrix2 pressure_pair_matrix(const StartLattice& lattice, Real re, Real P, Real rho0, Real c0, Vec2 k) {
  Real n0 = 0, B[2] = {0, 0}, C[2] = {0, 0}, T[2][2] = {{0, 0}, {0, 0}};
  const Vec2 c = lattice.point(0, 0);
  lattice.for_each_point_near(c, re + lattice.DL, [&](Vec2 q, int i, int j) {
    if (i == 0 && j == 0) return;
    const Real x = q.x - c.x, y = q.y - c.y, r = std::hypot(x, y);
    if (r >= re) return;
    const Real s = 1 - r / re, w = s * s * s, dw = -3 * s * s / re;  // the cubic spiky w and w'(r)
    const Real g = w / (r * r), dg = dw / (r * r) - 2 * w / (r * r * r);
    const Real kr = k.x * x + k.y * y, sn = std::sin(kr), cm1 = std::cos(kr) - 1;
    const Real ex = x / r, ey = y / r, l = cm1 * dg * r;
    n0 += w;
    B[0] += dw * ex * sn; B[1] += dw * ey * sn;
    C[0] += g * x * sn;   C[1] += g * y * sn;
    T[0][0] += cm1 * g + l * ex * ex; T[0][1] += l * ex * ey;
    T[1][0] += l * ey * ex;           T[1][1] += cm1 * g + l * ey * ey;
  });
  const Real d = 2, dpdn = rho0 * c0 * c0 / n0, scale = d / (rho0 * n0);
  Matrix2 K;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) K[a][b] = scale * (-dpdn * C[a] * B[b] + 2 * P * T[a][b]);
  return K;
}

Real growth_rate(const Matrix2& K) {
  // u'' = -K u: modes exp(i omega t) with omega^2 an eigenvalue of K; they grow at |Im omega|
  const Real tr = K[0][0] + K[1][1], det = K[0][0] * K[1][1] - K[0][1] * K[1][0];
  const std::complex<Real> disc = std::sqrt(std::complex<Real>(tr * tr / 4 - det));
  Real sigma = 0;
  for (const std::complex<Real> lam : {tr / 2 + disc, tr / 2 - disc}) sigma = std::max(sigma, std::abs(std::sqrt(lam).imag()));
  return sigma;
}

PairStability pressure_pair_stability(const StartLattice& lattice, Real re, Real P, Real rho0, Real c0, int nk) {
  const Real kmax = Real(1.25) * M_PI / lattice.DL;
  PairStability worst;
  for (int a = 0; a < nk; ++a)
    for (int b = 0; b <= nk / 2; ++b) {  // K(-k) = K(k): half the plane
      const Vec2 k{-kmax + 2 * kmax * a / (nk - 1), kmax * b / (nk / 2)};
      const Real sigma = growth_rate(pressure_pair_matrix(lattice, re, P, rho0, c0, k));
      if (sigma > worst.growth_rate) worst = {sigma, k};
    }
  return worst;
}

}  // namespace mps
