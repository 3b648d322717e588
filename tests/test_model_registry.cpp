// Adding a model is its file plus one registration line: a toy viscosity, a uniform drag
// a = -u / tau (the Rayleigh friction of shallow-water models), registered here and run in a
// scene. A block of water drifting in weightless space, far from the tank's floor, keeps its shape and n = n0, so no pressure
// acts and every particle's velocity follows the drag alone, u^{k+1} = (1 - dt_k / tau) u^k.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "mps/geometry.hpp"
#include "mps/models/builtin.hpp"
#include "mps/scene_keys.hpp"
#include "mps/solver.hpp"

namespace {

class RayleighDrag final : public mps::Viscosity {
 public:
  explicit RayleighDrag(double tau) : tau_(tau) {}
  mps::Vec2 acceleration(const mps::StepContext& c, int i) const override { return {-c.fluid.u[i] / tau_, -c.fluid.v[i] / tau_}; }
  double time_step_limit(double) const override { return tau_ / 10; }
  bool reads_pairs() const override { return false; }

 private:
  double tau_;
};

constexpr double tau = 0.05, u0 = 0.1;

/// hold: mps.time_step.viscous_hold_over_DL (0: the drag evaluated every step).
nlohmann::json drifting_block(const std::string& viscosity, double hold = 0) {
  return {{"name", "drifting_block"},
          {"gravity", {0.0, 0.0}},
          {"fluid", {{"density", 1000.0}, {"kinematic_viscosity", 1e-6}}},
          {"domain", {{"min", {-0.2, -0.2}}, {"max", {0.4, 0.2}}}},
          {"geometry", {{"fluid", {{{"min", {0.0, 0.0}}, {"max", {0.05, 0.05}}}}}, {"walls", {{{"min", {-0.2, -0.2}}, {"max", {0.4, -0.15}}}}}}},
          {"time", {{"end", 0.1}, {"snapshot_interval", 0.1}}},
          {"mps", {{"resolution", 0.005}, {"viscosity", viscosity}, {"equation_of_state", {{"type", "tait"}, {"sound_speed", 10.0}}},
                   {"time_step", {{"viscous_hold_over_DL", hold}}}}}};
}

mps::Models with_drag() {
  mps::Models m = mps::builtin_models();
  m.viscosity.add("rayleigh_drag", "a = -u / tau, tau = 0.05 s", [](const mps::ModelSetup&) { return std::make_unique<RayleighDrag>(tau); });
  return m;
}

/// The largest |u_i / u_expected - 1| and |v_i| / u_expected after 0.1 s.
std::pair<double, double> drift(const std::string& viscosity, const mps::Models& models, bool drag) {
  const mps::Scene scene = mps::parse_scene(drifting_block(viscosity), "drifting_block.json", {}, models);
  mps::Solver solver(scene, mps::build_particles(scene), models);
  for (auto& u : solver.fluid_state().u) u = u0;
  double expected = u0;
  while (solver.clock().t < 0.1) {
    if (drag) expected *= 1 - solver.clock().dt / tau;
    EXPECT_FALSE(solver.step().has_value());
  }
  double du = 0, dv = 0;
  for (int i = 0; i < solver.fluid().size(); ++i) {
    du = std::max(du, std::abs(solver.fluid().u[i] / expected - 1));
    dv = std::max(dv, std::abs(solver.fluid().v[i]) / expected);
  }
  return {du, dv};
}

}  // namespace

TEST(ModelRegistry, AToyViscosityIsOneClassAndOneRegistrationLine) {
  const mps::Models models = with_drag();
  const auto [du, dv] = drift("rayleigh_drag", models, true);
  // (1 - dt/tau)^k after 0.1 s = 2 tau: about exp(-2) of u0; a model not applied leaves u0 (du ~ 6)
  EXPECT_LT(du, 1e-9) << "velocity off the drag's decay by a relative " << du;
  EXPECT_LT(dv, 1e-9);
  const auto [du_none, dv_none] = drift("none", models, false);  // the control: no drag, the block drifts on
  EXPECT_LT(du_none, 1e-9);
  EXPECT_LT(dv_none, 1e-9);
}

// The held explicit force (models/viscous_hold.hpp): the drag evaluated at one step, a = -u_e / tau,
// is applied unchanged while the hold lasts, so u falls by dt u_e / tau each step. The block drifts
// as a whole, far from the walls: no pair's separation changes, so eq. 1 never ends a hold, and
// eq. 2 ends each after the drag's own limit tau / 10, while the block drifts several times hold DL.
TEST(ViscousHold, AHeldDragActsAsEvaluatedForEq2sIntervalWhileTheBlockDriftsAsAWhole) {
  const mps::Models models = with_drag();
  const double hold = 0.1, DL = 0.005, u_start = 4 * u0;
  const mps::Scene scene = mps::parse_scene(drifting_block("rayleigh_drag", hold), "drifting_block.json", {}, models);
  mps::Solver solver(scene, mps::build_particles(scene), models);
  for (auto& u : solver.fluid_state().u) u = u_start;
  const int n = solver.fluid().size();
  double expected = u_start, u_e = u_start, held_since = 0, x_e = 0, dt_max = 0, drift = 0;
  long evaluations = 0, steps = 0;
  while (solver.clock().t < 0.1) {
    const double dt = solver.clock().dt, x = solver.fluid().x[0];
    dt_max = std::max(dt_max, dt);
    const long before = solver.explicit_force_evaluations();
    ASSERT_FALSE(solver.step().has_value());
    ++steps;
    const long evaluated = solver.explicit_force_evaluations() - before;
    ASSERT_TRUE(evaluated == 0 || evaluated == n) << "the block's particles are due together";
    if (evaluated > 0) {  // evaluated at this step's start
      if (evaluations > 0) EXPECT_GT(solver.clock().t - dt - held_since, tau / 10 - 2 * dt_max) << "a hold ended before eq. 2's limit";
      u_e = expected;
      held_since = solver.clock().t - dt;
      x_e = x;
      ++evaluations;
    } else {
      EXPECT_LE(solver.clock().t - held_since, tau / 10 * (1 + 1e-12)) << "eq. 2";
      drift = std::max(drift, std::abs(solver.fluid().x[0] - x_e));
    }
    expected -= dt * u_e / tau;
  }
  for (int i = 0; i < n; ++i) ASSERT_NEAR(solver.fluid().u[i], expected, 1e-12 * u_start) << i;
  // the drag held over a tenth of tau decays u by (1 - 0.1)^20 in 2 tau, the evaluated-every-step
  // drag by exp(-2): 10% apart, so the held run is seen to hold
  EXPECT_GT(expected / (u_start * std::exp(-2.0)), 0.87);
  EXPECT_LT(expected / (u_start * std::exp(-2.0)), 0.93);
  EXPECT_LT(evaluations, steps / 4);
  EXPECT_GE(evaluations, 20);  // 0.1 s in holds of at most tau / 10 = 5 ms
  EXPECT_GT(drift, 2 * hold * DL) << "the block's common drift ended the holds";
}

TEST(ModelRegistry, TheSceneKeyAcceptsARegisteredNameAndListsTheRegistryOtherwise) {
  try {
    (void)mps::parse_scene(drifting_block("rayleigh_drag"), "drifting_block.json");
    FAIL() << "the builtin registry has no rayleigh_drag";
  } catch (const mps::SceneError& e) {
    EXPECT_STREQ(e.what(), "error: drifting_block.json: mps.viscosity: one of \"laminar\", \"none\", got \"rayleigh_drag\"");
  }
  const mps::Scene s = mps::parse_scene(drifting_block("rayleigh_drag"), "drifting_block.json", {}, with_drag());
  EXPECT_EQ(s.mps.viscosity, "rayleigh_drag");
}

TEST(SceneKeys, SceneCommandPrintsEveryKeyTheSceneTakesWithItsDefault) {
  const mps::Scene s = mps::read_scene_file(std::string(WEIRLAB_SOURCE_DIR) + "/scenes/weir_free.json");
  const nlohmann::ordered_json j = mps::resolved_json(s);
  const auto& m = j.at("mps");
  // keys the scene file leaves out, with the defaults the run uses
  EXPECT_EQ(m.at("pressure").at("scheme"), s.mps.scheme);
  EXPECT_EQ(m.at("pressure").at("surface_pressure"), "particle");
  EXPECT_DOUBLE_EQ(m.at("time_step").at("cfl").get<double>(), s.mps.cfl);
  EXPECT_DOUBLE_EQ(m.at("time_step").at("force_number").get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(m.at("health").at("max_density_ratio").get<double>(), s.mps.max_density_ratio);
  EXPECT_EQ(m.at("storage_particles").get<int>(), s.mps.storage_particles);
  EXPECT_EQ(m.at("weight_function"), "cubic_spiky");
  EXPECT_EQ(j.at("time").at("stop_when_steady").get<bool>(), s.time.stop_when_steady);
  // every value printed is a declared key
  std::function<void(const nlohmann::ordered_json&, const std::string&)> declared = [&](const nlohmann::ordered_json& v, const std::string& key) {
    if (v.is_object() && !v.empty()) {
      for (auto it = v.begin(); it != v.end(); ++it) declared(it.value(), key.empty() ? it.key() : key + "." + it.key());
    } else {
      EXPECT_NE(mps::find_scene_key(key), nullptr) << key;
    }
  };
  declared(s.keys, "");
}

TEST(SceneKeys, TheSemiImplicitSchemeFillsItsOwnDefaults) {
  nlohmann::json j = drifting_block("laminar");
  j["mps"].erase("equation_of_state");
  j["mps"]["pressure"] = {{"scheme", "semi_implicit"}};
  j["mps"]["free_surface_beta"] = 0.9;
  const mps::Scene s = mps::parse_scene(j, "si.json");
  const auto& p = s.keys.at("mps").at("pressure");
  EXPECT_EQ(p.at("surface_pressure"), "edge");
  EXPECT_EQ(p.at("gradient"), "toyota_2005");
  EXPECT_DOUBLE_EQ(p.at("tolerance").get<double>(), 1e-8);
  EXPECT_EQ(p.at("max_iterations").get<long>(), 2000);
  EXPECT_DOUBLE_EQ(s.keys.at("mps").at("time_step").at("force_number").get<double>(), 0.1);
  EXPECT_FALSE(s.keys.at("mps").contains("equation_of_state"));
}
