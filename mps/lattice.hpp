#pragma once
// The start lattice of the particles and its constants (Koshizuka & Oka 1996):
//
//   n0     = sum_{j != i} w(|r_j - r_i|)                       (reference number density)
//   lambda = sum_{j != i} |r_j - r_i|^2 w_ij / sum_{j != i} w_ij   (Laplacian correction)
//
// summed over the full lattice around one particle, for the chosen re and DL. They are always
// computed, never typed in a scene.
//
// Two lattices, each one particle per DL^2 (so a block of water holds the same mass on both):
//
//   square      r_ij = ((i + 1/2) DL, (j + 1/2) DL)
//   hexagonal   r_ij = ((i + 1/4 + (j mod 2)/2) a, (j + 1/2) h),   a = DL sqrt(2/sqrt 3), h = a sqrt(3)/2
//
// Faces at whole multiples of DL (square) or of h (hexagonal rows) lie half a spacing from the
// particles on both sides. Why the choice matters for still water: under a pressure P,
// Toyota's pair force (p_i + p_j) w_ij / r_ij is a strut that pushes its pair apart, and its
// turning with the pair is destabilising, -2P w / r^2 per unit transverse displacement. On
// the square lattice the nearest neighbours' share of it outweighs the rest for the mode in
// which neighbouring rows slide against each other (k = pi/DL along a lattice axis, shear, so
// n does not change and the equation of state gives no stiffness): it grows at
// sigma = 0.53 sqrt(P/rho0) / DL whatever c0 (pressure_pair_stability below). The hexagonal
// lattice has no unstable mode at any P, c0 or k.
#include <array>
#include <cmath>
#include <utility>

#include "mps/types.hpp"

namespace mps {

enum class LatticeKind { square, hexagonal };

struct StartLattice {
  LatticeKind kind = LatticeKind::square;
  Real DL = 0;
  /// spacing of the points along a row, and of the rows
  Real dx() const { return kind == LatticeKind::square ? DL : DL * std::sqrt(2 / std::sqrt(Real(3))); }
  Real dy() const { return kind == LatticeKind::square ? DL : dx() * std::sqrt(Real(3)) / 2; }
  /// the row's shift along x, in units of dx()
  Real shift(int j) const { return kind == LatticeKind::square ? Real(0.5) : Real(0.25) + Real(0.5) * (j & 1); }
  Vec2 point(int i, int j) const { return {(i + shift(j)) * dx(), (j + Real(0.5)) * dy()}; }
  /// rows j with lo <= y_j <= hi, and in row j the points i with lo <= x_i <= hi
  std::pair<int, int> rows(Real lo, Real hi) const {
    return {int(std::ceil(lo / dy() - 0.5 - 1e-9)), int(std::floor(hi / dy() - 0.5 + 1e-9))};
  }
  /// The faces of the rows filled between lo and hi, half a row spacing below the first and
  /// above the last: (j0 dy, (j1 + 1) dy). The water the fill holds is (j1 - j0 + 1) dy deep,
  /// hi - lo when both are whole multiples of dy (the square lattice at a DL that divides the
  /// block), otherwise up to dy/2 off at each face (the hexagonal rows: 27 of 3.72 mm, 0.1005 m,
  /// in a 0.1 m block at DL = 4 mm).
  std::pair<Real, Real> filled_faces(Real lo, Real hi) const {
    const auto [j0, j1] = rows(lo, hi);
    return {j0 * dy(), (j1 + 1) * dy()};
  }
  std::pair<int, int> columns(int j, Real lo, Real hi) const {
    return {int(std::ceil(lo / dx() - shift(j) - 1e-9)), int(std::floor(hi / dx() - shift(j) + 1e-9))};
  }
  /// f(r_ij, i, j) for the lattice points in the square of half-side `radius` around P (the
  /// caller weighs them by distance)
  template <class F>
  void for_each_point_near(Vec2 P, Real radius, F&& f) const {
    const auto [j0, j1] = rows(P.y - radius, P.y + radius);
    for (int j = j0; j <= j1; ++j) {
      const auto [i0, i1] = columns(j, P.x - radius, P.x + radius);
      for (int i = i0; i <= i1; ++i) f(point(i, j), i, j);
    }
  }
};

struct LatticeConstants {
  Real n0 = 0;
  Real lambda = 0;
  int neighbours = 0;  // lattice points with 0 < r < re
  /// n / n0 of a particle in the second row under a flat free surface along a row (the lattice
  /// with every row above the next one removed): what the free-surface test n <= beta n0 must
  /// stay below to flag the first row alone. 0.992 (square) for Koshizuka & Oka's w = re/r - 1 at
  /// re = 2.1 DL, for which their beta = 0.97 was chosen; 0.937 (square) and 0.919 (hexagonal)
  /// for the cubic spiky w at re = 3.5 DL.
  Real second_row = 0;
};

template <class W>
LatticeConstants lattice_constants(const W& w, const StartLattice& lattice);
/// the square lattice of spacing DL
template <class W>
LatticeConstants lattice_constants(const W& w, Real DL) { return lattice_constants(w, StartLattice{LatticeKind::square, DL}); }

/// Number of square-lattice points with 0 < r < radius around a lattice point.
int lattice_neighbour_count(Real radius, Real DL);

/// Linear stability of a lattice at rest under a uniform pressure P, with the cubic spiky w,
/// Toyota's pressure gradient and the Tait equation of state linearised, p = P + rho0 c0^2
/// (n - n0)/n0. A displacement u_j = U exp(i k . r_j) accelerates as -K(k) U (d = 2),
///
///   K(k) = d/(rho0 n0) [ -(rho0 c0^2/n0) C B^T + 2P sum_j (cos k.r_j - 1)(g_j I + g'_j r_j rh_j rh_j^T) ],
///   B = sum_j w'(r_j) rh_j sin k.r_j,   C = sum_j g_j r_j sin k.r_j,   g = w(r)/r^2,  rh = r/|r|:
///
/// the first term is the equation of state's stiffness (sound: K -> c0^2 k k^T as k -> 0), the
/// second the pressure carried by the pair forces. K is not symmetric (the pair weight w/r is
/// not the derivative of the w that n sums), so a mode can also grow while oscillating.
using Matrix2 = std::array<std::array<Real, 2>, 2>;
template <class W>
Matrix2 pressure_pair_matrix(const W& w, const StartLattice& lattice, Real P, Real rho0, Real c0, Vec2 k);
/// the same with the cubic spiky w of support re
Matrix2 pressure_pair_matrix(const StartLattice& lattice, Real re, Real P, Real rho0, Real c0, Vec2 k);
/// max |Im omega| over omega^2 in the eigenvalues of K: 0 when every mode oscillates
Real growth_rate(const Matrix2& K);

/// The fastest lattice mode that the pair forces alone drive (c0 = 0: the semi-implicit scheme
/// with Toyota's gradient, whose Poisson equation sees at most the divergence of the 2P term), max |omega| over
/// the eigenvalues of K and a grid of nk x nk wave vectors in |k_x|, |k_y| <= 1.25 pi/DL, for
/// P/rho0 = 1 m^2/s^2; it scales as sqrt(P/rho0). kappa = omega DL / sqrt(P/rho0) is 2.19 on the
/// hexagonal and 2.33 on the square lattice with the cubic spiky w at re = 3.5 DL.
template <class W>
Real pressure_pair_frequency(const W& w, const StartLattice& lattice, int nk = 48);

/// The fastest-growing mode over a grid of nk x nk wave vectors in |k_x|, |k_y| <= 1.25 pi/DL.
struct PairStability {
  Real growth_rate = 0;  // 1/s, 0 when stable
  Vec2 k;                // rad/m
};
PairStability pressure_pair_stability(const StartLattice& lattice, Real re, Real P, Real rho0, Real c0, int nk = 48);

}  // namespace mps
