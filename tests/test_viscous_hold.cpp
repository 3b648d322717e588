// The per-particle hold of the viscous and SPS accelerations (models/viscous_hold.hpp): while a
// particle holds its acceleration, no pair within re of it has changed its separation, counted
// from the support's edge, by more than the travel the hold has accumulated, nor that by more
// than eq. 1's 2 hold DL; against the brute-force oracle over every pair, fluid and wall, at
// every step of a dam break with LES-SPS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mps/geometry.hpp"
#include "mps/scene.hpp"
#include "mps/solver.hpp"
#include "test_support.hpp"

namespace mps {
namespace {

/// x^n of the step that evaluated a particle: every fluid particle's position then, by id.
using Evaluation = std::vector<Vec2>;

TEST(ViscousHold, NoHeldParticlesPairMovedMoreThanItsTravelOrTwiceHoldDL) {
  SceneOverrides ov;
  ov.resolution = 0.00571;  // a/10
  ov.end_time = 1;
  Scene scene = read_scene_file(test::source_path("scenes/dam_break.json"), ov);
  scene.mps.turbulence.model = "les_sps";
  scene.mps.viscous_hold_over_DL = 0.1;
  Solver s(scene, build_particles(scene));
  const FluidParticles& f = s.fluid();
  const WallParticles& w = s.wall();
  const double re = s.re(), bound = 2 * 0.1 * scene.mps.DL;
  int ids = 0;
  for (const int id : f.id) ids = std::max(ids, id + 1);
  std::vector<Evaluation> at(ids);  // by particle id
  std::vector<Vec2> before(ids);
  long held_checks = 0, pair_checks = 0, steps = 0, evaluations = 0;
  double largest_travel = 0;
  while (s.clock().t < 0.2) {
    // x^n of the coming step, by id (a list build inside the step reorders the particles)
    for (int i = 0; i < f.size(); ++i) before[f.id[i]] = {f.x[i], f.y[i]};
    ASSERT_FALSE(s.step().has_value());
    ++steps;
    std::vector<char> due(f.size(), 0);
    for (const int i : s.explicit_forces_evaluated()) due[i] = 1;
    evaluations += static_cast<long>(s.explicit_forces_evaluated().size());
    for (int i = 0; i < f.size(); ++i) {
      const Vec2 xi = before[f.id[i]];
      if (due[i]) {  // evaluated at x^n
        at[f.id[i]] = before;
        continue;
      }
      const Evaluation& e = at[f.id[i]];
      const Vec2 xe = e[f.id[i]];
      const double travel = f.held_travel[i];
      largest_travel = std::max(largest_travel, travel);
      ASSERT_LE(travel, bound * (1 + 1e-12)) << "eq. 1, particle " << f.id[i] << " at step " << steps;
      ++held_checks;
      // every fluid pair within re at x^n, against its separation at the evaluation (re where it was
      // beyond: its weight was 0)
      for (int j = 0; j < f.size(); ++j) {
        const Vec2 xj = before[f.id[j]];
        const double r = std::hypot(xj.x - xi.x, xj.y - xi.y);
        if (j == i || r >= re) continue;
        const Vec2 xj_e = e[f.id[j]];
        const double r_e = std::min(std::hypot(xj_e.x - xe.x, xj_e.y - xe.y), re);
        ASSERT_LE(std::abs(r - r_e), travel + 1e-12 * re) << "fluid pair " << f.id[i] << ", " << f.id[j] << " at step " << steps;
        ++pair_checks;
      }
      for (int k = 0; k < w.size(); ++k) {  // walls at rest
        const double r = std::hypot(w.x[k] - xi.x, w.y[k] - xi.y), r_e = std::hypot(w.x[k] - xe.x, w.y[k] - xe.y);
        if (r >= re) continue;
        ASSERT_LE(std::abs(r - std::min(r_e, re)), travel + 1e-12 * re) << "wall pair " << f.id[i] << ", " << k << " at step " << steps;
        ++pair_checks;
      }
    }
  }
  const double per_step = double(evaluations) / (double(steps) * f.size());
  std::printf("%ld steps, %.3f of the particles evaluated a step, %ld held particle-steps and %ld pairs checked, largest travel %.3f DL\n",
              steps, per_step, held_checks, pair_checks, largest_travel / scene.mps.DL);
  EXPECT_GT(held_checks, 10 * steps) << "hardly any particle held: the test does not test the hold";
  EXPECT_LT(per_step, 0.5);
  EXPECT_GT(largest_travel, 0.5 * bound) << "no hold came near eq. 1's bound";
}

}  // namespace
}  // namespace mps
