// Linear moving-least-squares interpolation of particles (mps/observers/mls.hpp): a linear field
// is recovered exactly, inside the water, beside a wall and under the free surface, where the
// Shepard average is not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mps/observers/mls.hpp"
#include "mps/observers/shepard.hpp"

namespace mps {
namespace {

// Particles on a jittered lattice filling 0 < x < 0.2, 0 < y < 0.1 (a bed below y = 0 and a
// surface at y = 0.1), carrying f = 2 + 3 x - 5 y (u), 0.7 - 2 y (v), and rho g (0.1 - y) (p).
FluidParticles layer(Real DL) {
  FluidParticles f;
  std::mt19937 rng(7);
  std::uniform_real_distribution<Real> jitter(-0.1 * DL, 0.1 * DL);
  for (int j = 0; (j + 0.5) * DL < 0.1; ++j)
    for (int i = 0; (i + 0.5) * DL < 0.2; ++i) {
      const Real x = (i + 0.5) * DL + jitter(rng), y = (j + 0.5) * DL + jitter(rng);
      f.x.push_back(x), f.y.push_back(y);
      f.u.push_back(2 + 3 * x - 5 * y), f.v.push_back(0.7 - 2 * y), f.p.push_back(998.2 * 9.81 * (0.1 - y));
    }
  return f;
}

TEST(Mls, RecoversALinearFieldEverywhereInTheWater) {
  const Real DL = 0.005;
  const FluidParticles f = layer(DL);
  const CubicSpiky w{3.5 * DL};
  for (const Vec2 P : {Vec2{0.1, 0.05}, Vec2{0.1, 0.25 * DL}, Vec2{0.1, 0.1 - 0.25 * DL}, Vec2{0.003, 0.05}}) {
    const MlsValue m = mls_interpolate(f, w, P);
    ASSERT_TRUE(m.linear) << P.x << " " << P.y;
    EXPECT_NEAR(m.u, 2 + 3 * P.x - 5 * P.y, 1e-10) << P.x << " " << P.y;
    EXPECT_NEAR(m.v, 0.7 - 2 * P.y, 1e-10);
    EXPECT_NEAR(m.p, 998.2 * 9.81 * (0.1 - P.y), 1e-7);
  }
  // the Shepard average is biased where the support is cut: beside the bed it averages higher
  // water, so its pressure is low there by a good part of rho g re
  const Vec2 bed{0.1, 0.25 * DL};
  const ShepardSums s = shepard_sums(f, w, bed);
  EXPECT_LT(s.p / s.w, 998.2 * 9.81 * (0.1 - bed.y) - 20);
}

TEST(Mls, FallsBackToShepardWithTooFewParticles) {
  FluidParticles f;
  f.x = {0.0, 0.001}, f.y = {0.0, 0.0}, f.u = {1.0, 3.0}, f.v = {0, 0}, f.p = {10, 30};  // two particles on one line
  const MlsValue m = mls_interpolate(f, CubicSpiky{0.0175}, {0.0005, 0.0});
  EXPECT_FALSE(m.linear);
  EXPECT_NEAR(m.u, 2.0, 1e-12);  // equal weights
  EXPECT_EQ(mls_interpolate(f, CubicSpiky{0.0175}, {1.0, 1.0}).weight, 0.0);
}

}  // namespace
}  // namespace mps
