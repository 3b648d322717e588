// Verlet neighbour lists (solver.hpp, step 1): the lists a step keeps hold every pair within re at
// the positions the step ends at, against the brute-force oracle; they are kept for several steps
// and rebuilt when the particles have moved or the particle set has changed; and a checkpoint
// written while they are kept continues bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "mps/geometry.hpp"
#include "mps/io/checkpoint.hpp"
#include "mps/scene.hpp"
#include "mps/solver.hpp"
#include "test_support.hpp"

namespace mps {
namespace {

Scene scene_of(const std::string& file, double resolution) {
  SceneOverrides ov;
  ov.resolution = resolution;
  ov.end_time = 1;
  return read_scene_file(test::source_path(file), ov);
}

bool listed(const NeighbourList& list, int i, int j) {
  const auto row = list.of(i);
  return std::find(row.begin(), row.end(), j) != row.end();
}

/// The pairs within re the lists of the last step miss, at the positions it ended at: fluid-fluid
/// and fluid-wall, by testing every pair.
int missing_pairs(const Solver& s) {
  const FluidParticles& f = s.fluid();
  const WallParticles& w = s.wall();
  const double re2 = s.re() * s.re();
  int missing = 0;
  for (int i = 0; i < f.size(); ++i) {
    for (int j = 0; j < f.size(); ++j) {
      const double dx = f.x[j] - f.x[i], dy = f.y[j] - f.y[i];
      if (j != i && dx * dx + dy * dy < re2 && !listed(s.fluid_neighbours(), i, j)) ++missing;
    }
    for (int k = 0; k < w.size(); ++k) {
      const double dx = w.x[k] - f.x[i], dy = w.y[k] - f.y[i];
      if (dx * dx + dy * dy < re2 && !listed(s.fluid_wall_neighbours(), i, k)) ++missing;
    }
  }
  return missing;
}

/// Steps the scene to t = `until`, checking after every step that no pair within re is missing; returns the
/// list builds per step, and in `layout_changes` the particles added and removed.
double builds_per_step(const Scene& scene, double until, long* layout_changes = nullptr) {
  Solver s(scene, build_particles(scene));
  const long builds0 = s.list_builds(), layout0 = s.fluid().layout_changes;
  int steps = 0;
  for (; s.clock().t < until; ++steps) {
    const auto e = s.step();
    EXPECT_FALSE(e.has_value()) << "step " << steps << ": " << e->reason;
    // a step that appended particles leaves its lists to the next step, which rebuilds them
    if (s.lists_held()) {
      EXPECT_EQ(missing_pairs(s), 0) << "step " << steps;
    }
    if (::testing::Test::HasFailure()) break;
  }
  const double rate = double(s.list_builds() - builds0) / steps;
  std::printf("%s: %d steps to t = %.3f s, %.3f list builds per step\n", scene.name.c_str(), steps, s.clock().t, rate);
  if (layout_changes) *layout_changes = s.fluid().layout_changes - layout0;
  return rate;
}

// The dam break's collapse at a/10 to t = 0.25 s (the surge at about 2 m/s).
TEST(VerletLists, HoldEveryPairWithinReInTheDamBreak) {
  const double rate = builds_per_step(scene_of("scenes/dam_break.json", 0.00571), 0.25);
  EXPECT_LT(rate, 0.5) << "the lists are rebuilt nearly every step";
  EXPECT_GT(rate, 0.0);
}

// An open channel: the inflow adds particles, which rebuilds the lists, and the outfall removes
// them, which the lists survive (erase_from_lists).
TEST(VerletLists, HoldEveryPairWithinReInAnOpenChannel) {
  long changes = 0;
  const double rate = builds_per_step(scene_of("tests/scenes/plain_channel.json", 0.02), 0.6, &changes);
  EXPECT_GT(changes, 10) << "the inflow released and the outfall took no particles: the test does not test them";
  EXPECT_GT(rate, 0.0);
  EXPECT_LE(rate, 1.0);
}

/// Writes a checkpoint of `a`, reads it into a new solver of the scene and steps both `steps`
/// times: they must agree bit for bit.
void expect_checkpoint_continues_bit_for_bit(const Scene& scene, Solver& a, const std::string& name, int steps) {
  const std::string path = test::scratch_dir(name) + "/checkpoint.h5";
  write_checkpoint(path, a, RunProgress{}, "h");
  Solver b(scene, build_particles(scene));
  read_checkpoint(path, b, "h");
  for (int step = 0; step < steps; ++step) {
    ASSERT_FALSE(a.step().has_value());
    ASSERT_FALSE(b.step().has_value());
  }
  ASSERT_EQ(a.fluid().size(), b.fluid().size());
  for (int i = 0; i < a.fluid().size(); ++i) {
    ASSERT_EQ(a.fluid().x[i], b.fluid().x[i]) << i;
    ASSERT_EQ(a.fluid().u[i], b.fluid().u[i]) << i;
    ASSERT_EQ(a.fluid().p[i], b.fluid().p[i]) << i;
  }
}

/// Steps `s` until a step has removed particles at the outfall and kept its lists; false if none
/// did in `max_steps`.
bool step_to_a_kept_removal(Solver& s, int max_steps) {
  for (int k = 0; k < max_steps; ++k) {
    const int n = s.fluid().size();
    const long builds = s.list_builds(), layout = s.fluid().layout_changes;
    EXPECT_FALSE(s.step().has_value());
    if (s.fluid().size() < n && s.list_builds() == builds && s.fluid().layout_changes == layout + 1 && s.lists_held())
      return true;
  }
  return false;
}

// The outfall takes particles out of kept lists; a checkpoint written just after continues bit
// for bit (the restart rebuilds the lists at x_listed, which gives the same lists).
TEST(VerletLists, ACheckpointAfterTheOutfallTookParticlesFromKeptListsContinuesBitForBit) {
  const Scene scene = scene_of("tests/scenes/plain_channel.json", 0.02);
  Solver a(scene, build_particles(scene));
  ASSERT_TRUE(step_to_a_kept_removal(a, 20000)) << "no removal kept the lists";
  expect_checkpoint_continues_bit_for_bit(scene, a, "verlet_outfall_checkpoint", 300);
}

// A checkpoint written while the lists are kept rebuilds them where they were built: the continued
// run steps on as the uninterrupted one, bit for bit.
TEST(VerletLists, ACheckpointWithKeptListsContinuesBitForBit) {
  const Scene scene = scene_of("scenes/dam_break.json", 0.00571);
  Solver a(scene, build_particles(scene));
  int k = 0;
  for (; k < 1000 && !(a.lists_held() && a.list_builds() > 1 && a.fluid().x != a.fluid().x_listed); ++k)
    ASSERT_FALSE(a.step().has_value());
  ASSERT_LT(k, 1000) << "no step kept its lists";
  expect_checkpoint_continues_bit_for_bit(scene, a, "verlet_checkpoint", 100);
}

}  // namespace
}  // namespace mps
