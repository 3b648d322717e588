// MPS operators on a full lattice, where they are exact for the fields they are built for:
//   gradient (Koshizuka & Oka) and Toyota's symmetric pressure gradient of a linear field,
//   the Laplacian of x^2 (= 2) and of x^2 + y^2 (= 4), the divergence of a linear vector field.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mps/lattice.hpp"
#include "mps/operators/divergence.hpp"
#include "mps/operators/gradient.hpp"
#include "mps/operators/laplacian.hpp"
#include "mps/operators/number_density.hpp"
#include "mps/operators/number_density_rate.hpp"
#include "mps/operators/pressure_pair_divergence.hpp"
#include "mps/operators/pressure_gradient_toyota2005.hpp"
#include "mps/operators/weight_function.hpp"
#include "test_support.hpp"

namespace mps {
namespace {

using test::Lattice;

template <class W>
class OperatorsOnLattice : public ::testing::Test {
 protected:
  static constexpr double DL = 0.004;
  W w{3.5 * DL};
  LatticeConstants lc = lattice_constants(w, DL);
  Lattice L = test::make_lattice(DL, 3.5 * DL, 9, 0.37, -0.21);  // an arbitrary origin: operators use relative positions
};

using Weights = ::testing::Types<CubicSpiky, KoshizukaOka1996>;
TYPED_TEST_SUITE(OperatorsOnLattice, Weights);

TYPED_TEST(OperatorsOnLattice, NumberDensityIsN0) {
  ASSERT_GT(this->L.interior.size(), 4u);
  for (const int i : this->L.interior) {
    const double n = number_density_sum(this->w, this->L.x[i], this->L.y[i], this->L.x.data(), this->L.y.data(), this->L.neighbours[i]);
    EXPECT_NEAR(n / this->lc.n0, 1.0, 1e-12);
  }
}

TYPED_TEST(OperatorsOnLattice, GradientOfLinearFieldIsExact) {
  const auto& L = this->L;
  std::vector<double> phi(L.x.size());
  for (std::size_t k = 0; k < phi.size(); ++k) phi[k] = 3.0 + 2.0 * L.x[k] - 5.0 * L.y[k];
  for (const int i : L.interior) {
    const Vec2 g = (dim / this->lc.n0) * gradient_sum(this->w, L.x[i], L.y[i], phi[i], L.x.data(), L.y.data(), phi.data(), L.neighbours[i]);
    EXPECT_NEAR(g.x, 2.0, 2.0 * 1e-10);
    EXPECT_NEAR(g.y, -5.0, 5.0 * 1e-10);
  }
}

TYPED_TEST(OperatorsOnLattice, ToyotaPressureGradientOfLinearFieldIsExact) {
  // sum (p_i + p_j) r_ij / r^2 w = 2 p_i sum r_ij/r^2 w + sum (p_j - p_i) r_ij/r^2 w: the first sum
  // vanishes on the symmetric lattice, the second is the gradient.
  const auto& L = this->L;
  std::vector<double> p(L.x.size());
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = 1000.0 + 9810.0 * (0.5 - L.y[k]) + 150.0 * L.x[k];
  for (const int i : L.interior) {
    const Vec2 g = (dim / this->lc.n0) *
                   pressure_gradient_toyota2005_sum(this->w, L.x[i], L.y[i], p[i], L.x.data(), L.y.data(), p.data(), L.neighbours[i]);
    EXPECT_NEAR(g.x, 150.0, 9810.0 * 1e-10);
    EXPECT_NEAR(g.y, -9810.0, 9810.0 * 1e-10);
  }
}

TYPED_TEST(OperatorsOnLattice, LaplacianOfQuadraticsIsExact) {
  const auto& L = this->L;
  std::vector<double> x2(L.x.size()), r2(L.x.size());
  for (std::size_t k = 0; k < x2.size(); ++k) {
    x2[k] = L.x[k] * L.x[k];
    r2[k] = L.x[k] * L.x[k] + L.y[k] * L.y[k];
  }
  const double scale = 2.0 * dim / (this->lc.lambda * this->lc.n0);
  for (const int i : L.interior) {
    const double lap_x2 = scale * laplacian_sum(this->w, L.x[i], L.y[i], x2[i], L.x.data(), L.y.data(), x2.data(), L.neighbours[i]);
    const double lap_r2 = scale * laplacian_sum(this->w, L.x[i], L.y[i], r2[i], L.x.data(), L.y.data(), r2.data(), L.neighbours[i]);
    EXPECT_NEAR(lap_x2, 2.0, 2.0 * 1e-10);
    EXPECT_NEAR(lap_r2, 4.0, 4.0 * 1e-10);
  }
}

TYPED_TEST(OperatorsOnLattice, VectorLaplacianMatchesScalar) {
  const auto& L = this->L;
  std::vector<double> u(L.x.size()), v(L.x.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    u[k] = L.y[k] * L.y[k];          // lap = 2
    v[k] = 3 * L.x[k] * L.x[k] - L.y[k];  // lap = 6
  }
  const double scale = 2.0 * dim / (this->lc.lambda * this->lc.n0);
  for (const int i : L.interior) {
    const Vec2 lap = scale * laplacian_sum(this->w, L.x[i], L.y[i], Vec2{u[i], v[i]}, L.x.data(), L.y.data(), u.data(), v.data(), L.neighbours[i]);
    EXPECT_NEAR(lap.x, 2.0, 2.0 * 1e-10);
    EXPECT_NEAR(lap.y, 6.0, 6.0 * 1e-10);
  }
}

TYPED_TEST(OperatorsOnLattice, DivergenceOfLinearFieldIsExact) {
  const auto& L = this->L;
  std::vector<double> u(L.x.size()), v(L.x.size());
  for (std::size_t k = 0; k < u.size(); ++k) {
    u[k] = 0.4 + 2.0 * L.x[k] + 3.0 * L.y[k];
    v[k] = -1.0 - L.x[k] + 4.0 * L.y[k];
  }
  for (const int i : L.interior) {
    const double div = (dim / this->lc.n0) *
                       divergence_sum(this->w, L.x[i], L.y[i], Vec2{u[i], v[i]}, L.x.data(), L.y.data(), u.data(), v.data(), L.neighbours[i]);
    EXPECT_NEAR(div, 6.0, 6.0 * 1e-10);
  }
}

// Dn/Dt (number_density_rate.hpp: its pair weight in weighted_divergence_sum) is the time derivative of n_i = sum_j w(r_ij) when the
// particles move with u: against the central difference of n over +-h along a field that is not
// linear, on a lattice shaken by 10% of DL (so that no sum is zero by symmetry).
TYPED_TEST(OperatorsOnLattice, NumberDensityRateIsTheTimeDerivativeOfN) {
  const auto& L = this->L;
  const std::size_t N = L.x.size();
  std::vector<double> x(N), y(N), u(N), v(N);
  for (std::size_t k = 0; k < N; ++k) {
    x[k] = L.x[k] + 0.1 * this->DL * std::sin(7.0 * k);
    y[k] = L.y[k] + 0.1 * this->DL * std::cos(5.0 * k);
    u[k] = 0.3 + 2.0 * x[k] * x[k] - y[k];
    v[k] = -0.2 + std::sin(40.0 * x[k]) + 3.0 * y[k];
  }
  const double h = 1e-6;
  auto n_at = [&](double s, int i) {
    std::vector<double> xs(N), ys(N);
    for (std::size_t k = 0; k < N; ++k) { xs[k] = x[k] + s * u[k]; ys[k] = y[k] + s * v[k]; }
    return number_density_sum(this->w, xs[i], ys[i], xs.data(), ys.data(), L.neighbours[i]);
  };
  for (const int i : L.interior) {
    // Dn/Dt = -n0 <div u> with the rate's pair weight
    const double rate = -this->lc.n0 * weighted_divergence_sum(this->w, NumberDensityRateWeight{this->lc.n0}, x[i], y[i], Vec2{u[i], v[i]},
                                                               x.data(), y.data(), u.data(), v.data(), L.neighbours[i]);
    const double fd = (n_at(h, i) - n_at(-h, i)) / (2 * h);
    EXPECT_NEAR(rate, fd, 1e-6 * std::abs(fd) + 1e-9);
  }
}

// The split that the Poisson matrix relies on (pressure_pair_divergence.hpp): Toyota's sum is the
// difference form's plus 2 p_i S_i, on a shaken lattice with an uneven pressure.
TYPED_TEST(OperatorsOnLattice, ToyotaGradientIsDifferenceFormPlusPairTerm) {
  const auto& L = this->L;
  const std::size_t N = L.x.size();
  std::vector<double> x(N), y(N), p(N);
  for (std::size_t k = 0; k < N; ++k) {
    x[k] = L.x[k] + 0.1 * this->DL * std::sin(3.0 * k);
    y[k] = L.y[k] + 0.1 * this->DL * std::cos(11.0 * k);
    p[k] = 500.0 + 2000.0 * y[k] + 30.0 * std::sin(13.0 * k);
  }
  for (const int i : L.interior) {
    const Vec2 toyota = pressure_gradient_toyota2005_sum(this->w, x[i], y[i], p[i], x.data(), y.data(), p.data(), L.neighbours[i]);
    const Vec2 diff = gradient_sum(this->w, x[i], y[i], p[i], x.data(), y.data(), p.data(), L.neighbours[i]);
    const Vec2 S = pair_asymmetry_sum(this->w, x[i], y[i], x.data(), y.data(), L.neighbours[i]);
    EXPECT_NEAR(toyota.x, diff.x + 2 * p[i] * S.x, 1e-9 * (std::abs(toyota.x) + 1));
    EXPECT_NEAR(toyota.y, diff.y + 2 * p[i] * S.y, 1e-9 * (std::abs(toyota.y) + 1));
  }
}

TYPED_TEST(OperatorsOnLattice, GradientSeesATruncatedSupport) {
  // Control: the same gradient at a corner particle (half its support missing) is not exact,
  // so the exactness above is a property of the full lattice, not of the test.
  const auto& L = this->L;
  std::vector<double> phi(L.x.size());
  for (std::size_t k = 0; k < phi.size(); ++k) phi[k] = 2.0 * L.x[k];
  const int corner = 0;
  const Vec2 g = (dim / this->lc.n0) * gradient_sum(this->w, L.x[corner], L.y[corner], phi[corner], L.x.data(), L.y.data(), phi.data(), L.neighbours[corner]);
  EXPECT_GT(std::abs(g.x - 2.0), 0.1);
}

}  // namespace
}  // namespace mps
