// The start lattices (mps/lattice.hpp): their constants, their particles, and their stability
// at rest under Toyota's pressure gradient.
//
//   hexagonal n0 and lambda against the direct sum over the distance shells of the lattice;
//   the linearised pair dynamics carries sound at the scheme's speed (the long-wave limit from
//     the lattice sums, a check of the linearisation itself), and no shear stiffness without
//     pressure;
//   under the pressure of 0.1 m of water the square lattice has a mode that grows at a rate
//     that does not depend on c0 (rows sliding against each other: no change of n), the
//     hexagonal lattice none at any depth or sound speed;
//   the hexagonal tank: one particle per DL^2, no two particles closer than a, every ghost
//     tied to a wall particle.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "mps/geometry.hpp"
#include "mps/lattice.hpp"
#include "mps/operators/weight_function.hpp"
#include "mps/scene.hpp"
#include "test_support.hpp"

namespace mps {
namespace {

constexpr double rho0 = 1000, g = 9.81;

TEST(HexagonalLattice, ConstantsFromItsDistanceShells) {
  // points at a sqrt(m): m = 1, 3, 4, 7, 9 (6, 6, 6, 12, 6 points) within 3.5 DL = 3.257 a
  const double DL = 0.004, re = 3.5 * DL, a = DL * std::sqrt(2 / std::sqrt(3.0));
  const int shells[][2] = {{1, 6}, {3, 6}, {4, 6}, {7, 12}, {9, 6}};
  double n0 = 0, r2w = 0;
  int count = 0;
  for (auto [m, c] : shells) {
    const double r = a * std::sqrt(double(m)), wr = std::pow(1 - r / re, 3);
    n0 += c * wr;
    r2w += c * r * r * wr;
    count += c;
  }
  const LatticeConstants lc = lattice_constants(CubicSpiky{re}, StartLattice{LatticeKind::hexagonal, DL});
  EXPECT_EQ(lc.neighbours, count);
  EXPECT_NEAR(lc.n0, n0, 1e-13);
  EXPECT_NEAR(lc.lambda, r2w / n0, 1e-18);
}

/// The long-wave limit of the linearised dynamics, from the distance shells of the lattice
/// (m points at r^2 = r2 DL^2): a compression u = U exp(i k x) changes n by i k U sum_j w'(r) r
/// (rh . k^)^2 and the pressure gradient of that change is i k dp (d/n0) sum_j w (rh . k^)^2 =
/// i k dp, so omega^2 = c0^2 k^2 (-sum_j w'(r_j) r_j / 2) / n0 (2D isotropic sums): the MPS
/// sound speed c0 sqrt(-sum w' r / (2 n0)), which the lattice sums at re = 3.5 DL put above c0.
double mps_sound_speed(double c0, const std::vector<std::pair<double, int>>& shells, double re_over_DL) {
  double n0 = 0, dwr = 0;
  for (auto [r2, m] : shells) {
    const double q = std::sqrt(r2) / re_over_DL;
    n0 += m * std::pow(1 - q, 3);
    dwr += m * 3 * (1 - q) * (1 - q) * q;  // -w'(r) r
  }
  return c0 * std::sqrt(dwr / 2 / n0);
}

TEST(PairStability, LongWavesCarryTheSchemesSound) {
  const double DL = 0.004, re = 3.5 * DL, c0 = 15, a2 = 2 / std::sqrt(3.0);  // hexagonal a^2 / DL^2
  const std::vector<std::pair<double, int>> square = {{1, 4}, {2, 4}, {4, 4}, {5, 8}, {8, 4}, {9, 4}, {10, 8}};
  const std::vector<std::pair<double, int>> hexagonal = {{a2, 6}, {3 * a2, 6}, {4 * a2, 6}, {7 * a2, 12}, {9 * a2, 6}};
  for (const LatticeKind kind : {LatticeKind::square, LatticeKind::hexagonal}) {
    const double c = mps_sound_speed(c0, kind == LatticeKind::square ? square : hexagonal, 3.5);
    const double k = 0.002 * M_PI / DL;  // 1000 DL long
    for (const Vec2 khat : {Vec2{1, 0}, Vec2{std::sqrt(0.5), std::sqrt(0.5)}}) {
      const Matrix2 K = pressure_pair_matrix(StartLattice{kind, DL}, re, 0, rho0, c0, {k * khat.x, k * khat.y});
      const double along = K[0][0] * khat.x * khat.x + (K[0][1] + K[1][0]) * khat.x * khat.y + K[1][1] * khat.y * khat.y;
      const double across = K[0][0] * khat.y * khat.y - (K[0][1] + K[1][0]) * khat.x * khat.y + K[1][1] * khat.x * khat.x;
      EXPECT_NEAR(std::sqrt(along) / k, c, 1e-4 * c) << "lattice " << int(kind);
      EXPECT_NEAR(across, 0, 1e-9 * along) << "no shear stiffness without pressure";
      EXPECT_LT(growth_rate(K), 1e-6 * c * k) << "round-off of a zero eigenvalue at most";
    }
    EXPECT_GT(c, 1.05 * c0);  // 1.11 c0 on both: the lattice sum of -w' r is not yet 2 n0 at re = 3.5 DL
  }
}

TEST(PairStability, SquareLatticeRowsSlideUnderPressure) {
  const double DL = 0.004, re = 3.5 * DL, P = rho0 * g * 0.1;
  const StartLattice L{LatticeKind::square, DL};
  const PairStability s15 = pressure_pair_stability(L, re, P, rho0, 15), s60 = pressure_pair_stability(L, re, P, rho0, 60);
  // the fastest mode: k = pi/DL along an axis (neighbouring rows in antiphase), polarised across k
  const double sigma = growth_rate(pressure_pair_matrix(L, re, P, rho0, 15, {0, M_PI / DL}));
  EXPECT_GT(sigma, 0.4 * std::sqrt(P / rho0) / DL);
  EXPECT_NEAR(s15.growth_rate, sigma, 0.05 * sigma);
  EXPECT_NEAR(s60.growth_rate, s15.growth_rate, 1e-9 * s15.growth_rate) << "the mode does not compress: c0 does not enter";
  // it scales as sqrt(P): a tenth of the depth, sqrt(10) slower
  const double shallow = growth_rate(pressure_pair_matrix(L, re, P / 10, rho0, 15, {0, M_PI / DL}));
  EXPECT_NEAR(shallow, sigma / std::sqrt(10.0), 1e-9 * sigma);
}

TEST(PairStability, HexagonalLatticeHasNoGrowingMode) {
  const double DL = 0.004, re = 3.5 * DL;
  const StartLattice L{LatticeKind::hexagonal, DL};
  for (const double depth : {0.01, 0.1, 1.0, 10.0})
    for (const double c0 : {5.0, 15.0, 60.0})
      EXPECT_LT(pressure_pair_stability(L, re, rho0 * g * depth, rho0, c0).growth_rate, 1e-6 * std::sqrt(g * depth) / DL)
          << "depth " << depth << " m, c0 " << c0;
}

TEST(HexagonalLattice, TankParticles) {
  const Scene scene = read_scene_file(test::source_path("scenes/hydrostatic.json"));
  ASSERT_EQ(scene.mps.lattice, LatticeKind::hexagonal);
  const InitialParticles p = build_particles(scene);
  const double DL = scene.mps.DL, a = scene.start_lattice().dx();
  const Box water = scene.fluid_blocks[0];
  // one particle per DL^2: the block's area within one row of particles
  const double per_row = water.width() / a;
  EXPECT_NEAR(p.fluid.size(), water.width() * water.height() / (DL * DL), per_row);
  std::vector<Vec2> all;
  for (int i = 0; i < p.fluid.size(); ++i) {
    EXPECT_TRUE(water.strictly_contains(p.fluid.x[i], p.fluid.y[i]));
    all.push_back({p.fluid.x[i], p.fluid.y[i]});
  }
  for (int k = 0; k < p.wall.size(); ++k) all.push_back({p.wall.x[k], p.wall.y[k]});
  double closest = 1e9;
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) closest = std::min(closest, std::hypot(all[i].x - all[j].x, all[i].y - all[j].y));
  EXPECT_NEAR(closest, a, 1e-9 * a) << "one lattice: no two particles closer than its spacing";
  int walls = 0;
  for (int k = 0; k < p.wall.size(); ++k) {
    ASSERT_GE(p.wall.wall_of[k], 0);
    EXPECT_TRUE(p.wall.is_wall[p.wall.wall_of[k]]);
    walls += p.wall.is_wall[k];
  }
  // the floor and both side walls, up to the water's surface and above: at least their length / a
  EXPECT_GT(walls, (water.width() + 2 * water.height()) / a);
}

/// filled_faces against the particles the fill put in the shipped tank: its rows' faces lie half
/// a row spacing below the lowest row and above the highest, within dy/2 of the block's faces
/// (27 rows, 0.1005 m of water, in the 0.1 m block: the level of the still-water checks); on the
/// square lattice at a DL that divides the block they are the block's faces.
TEST(HexagonalLattice, FilledFacesBoundTheRows) {
  const Scene scene = read_scene_file(test::source_path("scenes/hydrostatic.json"));
  const InitialParticles p = build_particles(scene);
  const StartLattice L = scene.start_lattice();
  const Box water = scene.fluid_blocks[0];
  double lowest = 1e9, highest = -1e9;
  for (int i = 0; i < p.fluid.size(); ++i) {
    lowest = std::min(lowest, p.fluid.y[i]);
    highest = std::max(highest, p.fluid.y[i]);
  }
  const auto [bottom, top] = L.filled_faces(water.min.y, water.max.y);
  EXPECT_NEAR(bottom, lowest - L.dy() / 2, 1e-12);
  EXPECT_NEAR(top, highest + L.dy() / 2, 1e-12);
  EXPECT_NEAR(std::round((top - bottom) / L.dy()), (highest - lowest) / L.dy() + 1, 1e-9) << "whole rows";
  EXPECT_LE(std::abs(top - water.max.y), L.dy() / 2);
  EXPECT_LE(std::abs(bottom - water.min.y), L.dy() / 2);
  const StartLattice square{LatticeKind::square, 0.004};
  const auto [b0, t0] = square.filled_faces(0.0, 0.1);
  EXPECT_NEAR(b0, 0.0, 1e-12);
  EXPECT_NEAR(t0, 0.1, 1e-12);
}

/// second_row (the n/n0 that the semi-implicit scheme's free-surface test must stay below) against
/// the number density summed directly over the shipped tank's particles: a particle of the
/// second row from the top, mid-width, has the water below it and one row above.
TEST(HexagonalLattice, SecondRowUnderTheSurface) {
  const Scene scene = read_scene_file(test::source_path("scenes/hydrostatic.json"));
  const InitialParticles p = build_particles(scene);
  const CubicSpiky w{scene.re()};
  const LatticeConstants lc = lattice_constants(w, scene.start_lattice());
  double top = -1e9;
  for (int i = 0; i < p.fluid.size(); ++i) top = std::max(top, p.fluid.y[i]);
  const double row = top - scene.start_lattice().dy(), mid = 0.5 * (scene.fluid_blocks[0].min.x + scene.fluid_blocks[0].max.x);
  int c = -1;
  for (int i = 0; i < p.fluid.size(); ++i)
    if (std::abs(p.fluid.y[i] - row) < 1e-9 && (c < 0 || std::abs(p.fluid.x[i] - mid) < std::abs(p.fluid.x[c] - mid))) c = i;
  ASSERT_GE(c, 0);
  double n = 0;
  for (int j = 0; j < p.fluid.size(); ++j)
    if (j != c) n += w(std::hypot(p.fluid.x[j] - p.fluid.x[c], p.fluid.y[j] - p.fluid.y[c]));
  EXPECT_NEAR(lc.second_row, n / lc.n0, 1e-12);
  EXPECT_NEAR(lc.second_row, 0.919, 0.001);  // below Koshizuka & Oka's beta = 0.97: it would flag this row
  // their kernel and support, on their square lattice: the second row at 0.992, above 0.97
  const KoshizukaOka1996 w_ko{2.1 * scene.mps.DL};
  EXPECT_NEAR(lattice_constants(w_ko, scene.mps.DL).second_row, 0.992, 0.001);
}

}  // namespace
}  // namespace mps
