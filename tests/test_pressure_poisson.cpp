// The pressure Poisson equation of semi-implicit MPS (mps/operators/pressure_poisson.hpp) on a
// full lattice: with p = x^2 + y^2 given on the outer band (Dirichlet) and the source its MPS
// Laplacian, 4 (exact on a full lattice: the lambda correction), the unique solution inside is
// x^2 + y^2, found to the solver's tolerance; a second solve starts from it and needs no
// iteration; nodes that are all Dirichlet leave nothing to solve. The incomplete Cholesky
// preconditioner finds the same solution in fewer iterations than the diagonal one.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <vector>

#include "mps/lattice.hpp"
#include "mps/operators/pressure_poisson.hpp"
#include "mps/operators/weight_function.hpp"
#include "test_support.hpp"

namespace mps {
namespace {

/// p = x^2 + y^2 on a full lattice of `side` nodes: the interior (whole support in the lattice)
/// unknown, the outer band Dirichlet.
struct QuadraticBand {
  double DL = 0.004, re = 3.5 * DL;
  CubicSpiky w{re};
  LatticeConstants lc;
  test::Lattice L;
  int n;
  std::vector<std::uint8_t> dirichlet;
  explicit QuadraticBand(int side)
      : lc(lattice_constants(w, DL)), L(test::make_lattice(DL, re, side, 0.37, -0.21)), n(static_cast<int>(L.x.size())), dirichlet(n, 1) {
    for (const int i : L.interior) dirichlet[i] = 0;
  }
  double phi(int i) const { return L.x[i] * L.x[i] + L.y[i] * L.y[i]; }
};

TEST(PressurePoisson, RecoversAQuadraticFieldInsideADirichletBand) {
  const QuadraticBand band(14);
  const auto& [w, lc, L, n, dirichlet] = std::tie(band.w, band.lc, band.L, band.n, band.dirichlet);
  auto phi = [&](int i) { return band.phi(i); };
  std::vector<double> p(n), source(n, 4.0);
  for (int i = 0; i < n; ++i) p[i] = dirichlet[i] ? phi(i) : 0.0;
  PressurePoisson ppe;
  const double tol = 1e-10;
  auto neighbours = [&](int i, auto&& f) { for (const int j : L.neighbours[i]) f(j); };
  const auto r = ppe.solve(w, 2.0 * dim / (lc.lambda * lc.n0), n, L.x.data(), L.y.data(), dirichlet.data(), source.data(), p.data(),
                           neighbours, tol, 1000);
  EXPECT_EQ(r.unknowns, static_cast<int>(L.interior.size()));
  EXPECT_GT(r.unknowns, 100);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.residual, tol);
  EXPECT_GT(r.iterations, 1);
  double worst = 0;
  for (const int i : L.interior) worst = std::max(worst, std::abs(p[i] - phi(i)) / phi(i));
  EXPECT_LT(worst, 1e-8) << "relative error inside";

  // from the solution, the next solve has nothing left to do
  const auto again = ppe.solve(w, 2.0 * dim / (lc.lambda * lc.n0), n, L.x.data(), L.y.data(), dirichlet.data(), source.data(),
                               p.data(), neighbours, tol, 1000);
  EXPECT_LE(again.iterations, 1);
  EXPECT_TRUE(again.converged);

  // all Dirichlet: nothing to solve, p untouched
  std::vector<std::uint8_t> all(n, 1);
  std::vector<double> q(p);
  const auto none = ppe.solve(w, 1.0, n, L.x.data(), L.y.data(), all.data(), source.data(), q.data(), neighbours, tol, 1000);
  EXPECT_EQ(none.unknowns, 0);
  EXPECT_EQ(q, p);
}

TEST(PressurePoisson, IncompleteCholeskyFindsTheSameFieldInFewerIterations) {
  const QuadraticBand band(24);
  const auto& [w, lc, L, n, dirichlet] = std::tie(band.w, band.lc, band.L, band.n, band.dirichlet);
  auto phi = [&](int i) { return band.phi(i); };
  auto neighbours = [&](int i, auto&& f) { for (const int j : L.neighbours[i]) f(j); };
  const double tol = 1e-10;
  int iterations[2] = {0, 0};
  for (const bool incomplete : {false, true}) {
    std::vector<double> p(n), source(n, 4.0);
    for (int i = 0; i < n; ++i) p[i] = dirichlet[i] ? phi(i) : 0.0;
    PressurePoisson ppe;
    ppe.use_incomplete_factorisation(incomplete);
    const auto r = ppe.solve(w, 2.0 * dim / (lc.lambda * lc.n0), n, L.x.data(), L.y.data(), dirichlet.data(), source.data(),
                             p.data(), neighbours, tol, 1000);
    EXPECT_TRUE(r.converged);
    EXPECT_LE(r.residual, tol);
    double worst = 0;
    for (const int i : L.interior) worst = std::max(worst, std::abs(p[i] - phi(i)) / phi(i));
    EXPECT_LT(worst, 1e-8) << (incomplete ? "incomplete Cholesky" : "Jacobi") << ": relative error inside";
    iterations[incomplete] = r.iterations;
  }
  EXPECT_LT(iterations[1], iterations[0]) << "Jacobi " << iterations[0] << " iterations, incomplete Cholesky " << iterations[1];
}

}  // namespace
}  // namespace mps
