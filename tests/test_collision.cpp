// The collision model (Koshizuka et al. 1998) and its contact with a solid's surface: the
// restitution law along the line of centres, momentum conserved between fluid particles, and a
// lone particle with p = 0 that rests on a bed instead of sinking through the gap between two
// wall particles.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mps/geometry.hpp"
#include "mps/models/collision_koshizuka1998.hpp"
#include "mps/solver.hpp"
#include "test_support.hpp"

namespace mps {
namespace {

constexpr Real DL = 0.005, e = 0.2;

TEST(Collision, FluidPairObeysRestitutionAndConservesMomentum) {
  const CollisionKoshizuka1998 model{0.5 * DL, e};
  // i at the origin moving right, j 0.4 DL away up and to the right moving left: approaching.
  const Real xj[] = {0.4 * DL * std::cos(0.3)}, yj[] = {0.4 * DL * std::sin(0.3)};
  const Real uj[] = {-0.2}, vj[] = {0.05};
  const Vec2 ui{0.5, -0.1};
  const int js[] = {0};
  const Vec2 dui = model.velocity_change(0, 0, ui, xj, yj, uj, vj, js);
  // j sees i from the other side.
  const Real xi[] = {0}, yi[] = {0}, uis[] = {ui.x}, vis[] = {ui.y};
  const Vec2 duj = model.velocity_change(xj[0], yj[0], {uj[0], vj[0]}, xi, yi, uis, vis, js);
  EXPECT_NEAR(dui.x + duj.x, 0, 1e-15);  // equal masses: equal and opposite impulses
  EXPECT_NEAR(dui.y + duj.y, 0, 1e-15);
  const Vec2 n{std::cos(0.3), std::sin(0.3)};
  const Real before = (ui.x - uj[0]) * n.x + (ui.y - vj[0]) * n.y;
  const Real after = (ui.x + dui.x - uj[0] - duj.x) * n.x + (ui.y + dui.y - vj[0] - duj.y) * n.y;
  EXPECT_GT(before, 0);
  EXPECT_NEAR(after, -e * before, 1e-14);  // the approach speed reversed with restitution e
  // tangential relative velocity untouched
  const Vec2 t{-n.y, n.x};
  EXPECT_NEAR(dui.x * t.x + dui.y * t.y, 0, 1e-15);
}

TEST(Collision, NoImpulseWhenSeparatingOrOutOfReach) {
  const CollisionKoshizuka1998 model{0.5 * DL, e};
  const int js[] = {0};
  const Real near_x[] = {0.4 * DL}, far_x[] = {0.6 * DL}, y0[] = {0};
  const Real ur[] = {0.3}, v0[] = {0};
  // separating: j moves away faster than i follows
  Vec2 du = model.velocity_change(0, 0, {0.1, 0}, near_x, y0, ur, v0, js);
  EXPECT_EQ(du.x, 0);
  // approaching but beyond the collision distance
  du = model.velocity_change(0, 0, {1.0, 0}, far_x, y0, nullptr, nullptr, js);
  EXPECT_EQ(du.x, 0);
  // approaching a wall particle (at rest) within reach: u . e reversed with e
  du = model.velocity_change(0, 0, {1.0, 0.3}, near_x, y0, nullptr, nullptr, js);
  EXPECT_NEAR(1.0 + du.x, -e * 1.0, 1e-15);
  EXPECT_EQ(du.y, 0);
}

TEST(SolidSurface, ReversesTheNormalVelocityInsideASolidOnly) {
  // A bed below y = 0 and a weir block standing on it over 0 < x < 0.076.
  const std::vector<Box> solids = {Box{{-1, -0.02}, {1, 0}}, Box{{0, 0}, {0.076, 0.076}}};
  const SolidSurfaceContact contact{solids, e};
  // above the bed: nothing
  Vec2 du = contact.velocity_change(-0.3, 0.001, {0.2, -0.5});
  EXPECT_EQ(du.x, 0);
  EXPECT_EQ(du.y, 0);
  // inside the bed moving down: v -> -e v, u kept
  du = contact.velocity_change(-0.3, -0.001, {0.2, -0.5});
  EXPECT_NEAR(du.x, 0, 1e-15);
  EXPECT_NEAR(-0.5 + du.y, e * 0.5, 1e-15);
  // inside the bed already moving out: left alone
  du = contact.velocity_change(-0.3, -0.001, {0.2, 0.1});
  EXPECT_EQ(du.y, 0);
  // inside the weir at its foot, nearer its bottom face than its upstream face: the bottom face
  // is buried in the bed, so the exposed upstream face (normal -x) takes the contact
  du = contact.velocity_change(0.002, 0.001, {0.4, -0.3});
  EXPECT_NEAR(0.4 + du.x, -e * 0.4, 1e-15);
  EXPECT_EQ(du.y, 0);
  // inside the crest from above
  du = contact.velocity_change(0.04, 0.0755, {0.3, -0.2});
  EXPECT_NEAR(du.x, 0, 1e-15);
  EXPECT_NEAR(-0.2 + du.y, e * 0.2, 1e-15);
}

TEST(SolidSurface, LoneParticleRestsOnTheBedBetweenTwoWallParticles) {
  // One fluid particle in the hydrostatic tank, moved half a spacing sideways so that it sits
  // over the gap between two floor wall particles (DL apart: a gap as wide as the collision
  // distance 0.5 DL on each side). Alone it has p = 0 and no pressure holds it up; without the
  // surface contact it falls through the floor's wall layer in about 0.05 s.
  nlohmann::json j = test::read_json(test::source_path("scenes/hydrostatic.json"));
  j["geometry"]["fluid"] = {{{"min", {0.0455, 0.0005}}, {"max", {0.0495, 0.0045}}}};
  j.erase("settling");
  j["gravity_ramp_time"] = 0.0;
  j["mps"]["lattice"] = "square";  // the gap between two wall particles of the square lattice, with p = 0
  j["mps"].erase("pressure");
  const Scene scene = parse_scene(j, "lone_particle.json");
  InitialParticles init = build_particles(scene);
  ASSERT_EQ(init.fluid.size(), 1);
  const Real dl = scene.mps.DL;
  init.fluid.x[0] += dl / 2;
  const Real x0 = init.fluid.x[0];
  Real below = 0;  // the largest depth below the floor's face (y = 0)
  Solver solver(scene, std::move(init));
  while (solver.clock().t < 0.3) {
    const auto failure = solver.step();
    ASSERT_FALSE(failure.has_value()) << failure->reason << " at t = " << solver.clock().t;
    below = std::max(below, -solver.fluid().y[0]);
  }
  // It stays on the face (a step's fall at most, not the DL/2 down to the wall particles' row),
  // where it landed, and comes to rest.
  EXPECT_LT(below, 0.1 * dl);
  EXPECT_NEAR(solver.fluid().x[0], x0, 1e-9);
  EXPECT_LT(std::abs(solver.fluid().v[0]), 0.05);
}

}  // namespace
}  // namespace mps
