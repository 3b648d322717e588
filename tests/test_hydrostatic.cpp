// Hydrostatic tank: after settling, the pressure at three depths is rho g (h - y) within 2% and
// the water is at rest: the largest speed is below 1% of sqrt(g h). h is the level of the water
// the start lattice holds, the top face of its filled rows (test::still_water_level): 0.1005 m
// for the hexagonal rows in the 0.1 m block.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

namespace mps {
namespace {

TEST(Hydrostatic, PressureIsRhoGDepth) {
  const auto& run = test::run_once("scenes/hydrostatic.json", "hydrostatic");
  ASSERT_EQ(run.status, run_completed);
  const Scene& scene = run.scene;
  const double rho = scene.fluid.density, g = 9.81, h = test::still_water_level(run);
  const auto p = test::settled_pressures(run);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double y = scene.observers.pressure_points[k].y, expected = rho * g * (h - y);
    EXPECT_NEAR(p[k], expected, 0.02 * expected) << "at y = " << y << " m";
  }
}

TEST(Hydrostatic, WaterStaysAtRest) {
  const auto& run = test::run_once("scenes/hydrostatic.json", "hydrostatic");
  ASSERT_EQ(run.status, run_completed);
  const double g = 9.81, h = run.scene.fluid_blocks[0].max.y;
  const double max_speed = test::settled_max_speed(run);
  EXPECT_LT(max_speed, 0.01 * std::sqrt(g * h));
}

}  // namespace
}  // namespace mps
