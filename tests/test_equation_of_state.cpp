// The Tait equation of state (mps/models/eos_tait.hpp) against what it must satisfy: no pressure
// at the reference density, the sound speed c0^2 = dp/drho at rest, the Tait curve itself
// (p = rho0 c0^2/gamma [(rho/rho0)^gamma - 1]) for a whole and a fractional gamma, and no
// tension when clipped.
#include <gtest/gtest.h>

#include <cmath>

#include "mps/models/eos_tait.hpp"

namespace mps {
namespace {

TEST(TaitEquationOfState, NoPressureAtRestAndTheSoundSpeedAsItsSlope) {
  const TaitEos eos{998.2, 20.0, 7, 6.0};
  EXPECT_DOUBLE_EQ(eos(6.0), 0.0);
  // dp/drho = dp/dn n0/rho0 = c0^2 at n = n0 (central difference, O(h^2) = 1e-12 relative)
  const TaitEos unclipped{998.2, 20.0, 7, 6.0, false};
  const double h = 1e-6 * 6.0;
  const double slope = (unclipped(6.0 + h) - unclipped(6.0 - h)) / (2 * h) * 6.0 / 998.2;
  EXPECT_NEAR(slope, 400.0, 400.0 * 1e-8) << "c0^2 = 400 m^2/s^2";
}

TEST(TaitEquationOfState, FollowsTheTaitCurveForAWholeAndAFractionalGamma) {
  for (const double gamma : {7.0, 7.5, 1.0}) {
    const TaitEos eos{1000.0, 15.0, gamma, 4.0, false};
    for (double ratio = 0.9; ratio <= 1.1 + 1e-12; ratio += 0.01) {
      const double exact = 1000.0 * 225.0 / gamma * (std::pow(ratio, gamma) - 1);
      EXPECT_NEAR(eos(4.0 * ratio), exact, 1e-12 * 1000.0 * 225.0) << "gamma " << gamma << ", rho/rho0 " << ratio;
    }
  }
}

TEST(TaitEquationOfState, SustainsNoTensionWhenClipped) {
  EXPECT_DOUBLE_EQ((TaitEos{1000.0, 15.0, 7, 4.0, true})(3.9), 0.0);
  EXPECT_LT((TaitEos{1000.0, 15.0, 7, 4.0, false})(3.9), 0.0);
}

}  // namespace
}  // namespace mps
