// The free surface as the 0.5 crossing of the kernel-smoothed fluid fraction: on a block of
// still water (start lattice) of depth h = 0.06 m in a tank, the crossing on a vertical line is
// at h, in the middle and beside a wall (the cells' definition, foam_cases/collect.py, is tested on
// the same step in tests/test_collect.py), and along the bed the crossing is the block's edge.
#include <gtest/gtest.h>

#include "mps/geometry.hpp"
#include "mps/observers/fluid_fraction.hpp"
#include "mps/scene.hpp"

namespace mps {
namespace {

const char* tank_json = R"({
  "name": "block", "gravity": [0, -9.81],
  "fluid": {"density": 1000, "kinematic_viscosity": 1e-6},
  "domain": {"min": [-0.02, -0.02], "max": [0.22, 0.15]},
  "geometry": {"fluid": [{"min": [0, 0], "max": [0.1, 0.06]}],
               "walls": [{"min": [-0.02, -0.02], "max": [0.22, 0]}, {"min": [-0.02, 0], "max": [0, 0.1]},
                         {"min": [0.2, 0], "max": [0.22, 0.1]}]},
  "time": {"end": 1, "snapshot_interval": 0.1},
  "mps": {"resolution": 0.004, "equation_of_state": {"type": "tait", "sound_speed": 20}}
})";

class FluidFractionOnABlock : public ::testing::Test {
 protected:
  Scene scene = parse_scene(nlohmann::json::parse(tank_json), "block.json");
  InitialParticles p = build_particles(scene);
  FluidFraction F{p.fluid, p.wall, scene.start_lattice(), scene.re()};
  double DL = scene.mps.DL;
};

TEST_F(FluidFractionOnABlock, OneInsideZeroOutside) {
  EXPECT_NEAR(F.at({0.05, 0.03}), 1.0, 1e-12);   // a lattice point deep in the water
  EXPECT_NEAR(F.at({0.051, 0.031}), 1.0, 1e-12); // and between lattice points
  EXPECT_NEAR(F.at({0.001, 0.03}), 1.0, 1e-12);  // beside the wall: the wall does not count as air
  EXPECT_NEAR(F.at({0.001, 0.001}), 1.0, 1e-12); // in the corner
  EXPECT_EQ(F.at({0.05, 0.09}), 0.0);            // air
  EXPECT_EQ(F.at({0.16, 0.01}), 0.0);            // dry floor
}

// A step in fluid fraction (the block's top at h = 15 DL): mirroring the lattice about y = h swaps
// fluid and air sites, so F(h) = 1/2 exactly and the crossing is h wherever the DL/4 samples fall.
TEST_F(FluidFractionOnABlock, StepSurfaceWhereverTheSamplesFall) {
  for (const double x : {0.05, 0.0213, 0.001}) {
    EXPECT_NEAR(F.at({x, 0.06}), 0.5, 1e-12) << "at x = " << x;
    for (const double y0 : {0.0011, 0.0017, 0.0023, 0.0031}) {
      const Vec2 s = F.surface_on_segment({x, y0}, {x, 0.14});
      // between samples F is smooth: linear interpolation misses h by < 1e-3 DL
      EXPECT_NEAR(s.y, 0.06, DL / 100) << "at x = " << x << " from y = " << y0;
    }
  }
}

TEST_F(FluidFractionOnABlock, FrontAtTheEdgeOfTheBlock) {
  for (const double y : {0.001, 0.03}) {
    const Vec2 s = F.surface_on_segment({0.001, y}, {0.199, y});
    EXPECT_NEAR(s.x, 0.1, DL / 4) << "at y = " << y;
  }
}

}  // namespace
}  // namespace mps
