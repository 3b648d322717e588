// Health checks: each failure is caught and named (NaN, leaving the domain, passing the wall
// layer, number density beyond its bound), and a healthy state passes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mps/geometry.hpp"
#include "mps/health.hpp"
#include "test_support.hpp"

namespace mps {
namespace {

class Health : public ::testing::Test {
 protected:
  Scene scene = read_scene_file(test::source_path("scenes/hydrostatic.json"));
  FluidParticles f = build_particles(scene).fluid;
  double n0 = 3.0;
  void SetUp() override { f.n.assign(f.size(), n0); }
  std::string failure() {
    auto r = check_fluid(scene, f, n0);
    return r ? r->reason : "(healthy)";
  }
};

TEST_F(Health, StartStateIsHealthy) { EXPECT_EQ(failure(), "(healthy)"); }

TEST_F(Health, NotFinite) {
  f.v[7] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(failure().find("NaN or Inf in the state of fluid particle 7"), std::string::npos) << failure();
}

TEST_F(Health, LeftTheDomain) {
  f.y[3] = 0.5;  // the domain ends at y = 0.2
  EXPECT_NE(failure().find("fluid particle 3 left the domain"), std::string::npos) << failure();
}

TEST_F(Health, PassedTheWallLayer) {
  f.y[0] = -0.6 * scene.mps.DL;  // below the floor's wall-particle layer (at -DL/2)
  EXPECT_NE(failure().find("fluid particle 0 crossed the wall-particle layer"), std::string::npos) << failure();
  f.y[0] = -0.4 * scene.mps.DL;  // squeezed against the wall layer, not through it
  EXPECT_EQ(failure(), "(healthy)");
}

TEST(HealthWeir, WallLayerWhereTheFaceIsOffTheLattice) {
  // The crest at P = 0.076 m is 15.2 DL at DL = 5 mm: its top wall particles sit at 0.0725 m
  // (the lattice point below the face), the particles represent a crest at 0.075 m.
  SceneOverrides at_5mm;
  at_5mm.resolution = 0.005;
  const Scene scene = read_scene_file(test::source_path("scenes/weir_free.json"), at_5mm);
  const Real DL = scene.mps.DL;
  const Box crest = lattice_box({{0, -1}, {0.076, 0.076}}, DL);
  EXPECT_NEAR(crest.max.y, 0.075, 1e-12);
  EXPECT_NEAR(crest.max.x, 0.075, 1e-12);
  EXPECT_NEAR(crest.min.x, 0.0, 1e-12);
  const InitialParticles init = build_particles(scene);
  Real top = -1;
  for (int k = 0; k < init.wall.size(); ++k)
    if (init.wall.x[k] > 0.01 && init.wall.x[k] < 0.06) top = std::max(top, init.wall.y[k]);
  EXPECT_NEAR(top, 0.0725, 1e-12);  // the crest's wall-particle layer
  FluidParticles f = init.fluid;
  f.n.assign(f.size(), 3.0);
  f.x[0] = 0.035;
  f.y[0] = 0.0735;  // 1 mm above the wall layer, inside the geometric crest by DL/2
  EXPECT_FALSE(check_fluid(scene, f, 3.0).has_value());
  f.y[0] = 0.0715;  // below the wall layer
  ASSERT_TRUE(check_fluid(scene, f, 3.0).has_value());
  EXPECT_NE(check_fluid(scene, f, 3.0)->reason.find("crossed the wall-particle layer"), std::string::npos);
}

TEST_F(Health, DensityBlowUp) {
  f.n[11] = 1.31 * n0;  // mps.health.max_density_ratio defaults to 1.3
  EXPECT_NE(failure().find("number density n/n0 = 1.31 of fluid particle 11"), std::string::npos) << failure();
}

}  // namespace
}  // namespace mps

#include "mps/solver.hpp"

namespace mps {
namespace {

TEST(HealthInTheStep, TimeStepCollapseStopsTheRun) {
  nlohmann::json j = test::read_json(test::source_path("scenes/hydrostatic.json"));
  j["mps"]["time_step"] = {{"min_dt", 1e-3}};  // the CFL step of this scene is about 5e-5 s
  const Scene scene = parse_scene(j, "collapse.json");
  Solver solver(scene, build_particles(scene));
  const auto failure = solver.step();
  ASSERT_TRUE(failure.has_value());
  EXPECT_NE(failure->reason.find("time step collapsed to"), std::string::npos) << failure->reason;
}

TEST(HealthInTheStep, HealthyStepsPass) {
  const Scene scene = read_scene_file(test::source_path("scenes/hydrostatic.json"));
  Solver solver(scene, build_particles(scene));
  for (int k = 0; k < 50; ++k) ASSERT_FALSE(solver.step().has_value()) << "step " << k;
}

}  // namespace
}  // namespace mps
