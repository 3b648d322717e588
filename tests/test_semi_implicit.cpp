// The semi-implicit pressure scheme (mps.pressure.scheme = "semi_implicit": a pressure Poisson
// equation, Koshizuka & Oka 1996, with the mixed source of Tanaka & Masunaga 2010 and Toyota's
// pressure gradient) on the checks of the weakly compressible one, each run from the shipped
// scene with only its pressure block and its free-surface beta changed (test::semi_implicit:
// 0.9, below the 0.919 of the second row, which the Poisson equation must not pin; scene.cpp):
//   hydrostatic tank: every Poisson solve ends below the scene's tolerance; the pressure
//     difference between the three depths is rho g dy within 2% (the hydrostatic law, free of
//     where the surface is); the pressure at each depth within 2% of rho g (h - y), h the
//     level of the water the start lattice holds (test::still_water_level);
//     the largest speed after settling below 1% of sqrt(g h), at the shipped spacing and at half of it;
//   dam break: the surge front within 10% RMS of Martin & Moyce Table 2 for T <= 3, the column
//     height within 3% RMS of their Table 6 over the collapse (tau <= 2); the pressure just after the release is the
//     incompressible impulsive-start solution (a Fourier series, below) within 5% at three points
//     of the back wall; the floor pressure over the collapse is smooth in time (its departure
//     from a 2 ms running mean below 5% of rho g 2a RMS).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "test_support.hpp"

namespace mps {
namespace {

const test::SceneRun& hydrostatic() {
  return test::run_variant_once("scenes/hydrostatic.json", "hydrostatic_semi_implicit", test::semi_implicit);
}

nlohmann::json run_record(const test::SceneRun& run) {
  std::ifstream in(run.dir + "/run.json");
  return nlohmann::json::parse(in);
}

TEST(SemiImplicitHydrostatic, EveryPoissonSolveMeetsTheTolerance) {
  const auto& run = hydrostatic();
  ASSERT_EQ(run.status, run_completed);
  const auto j = run_record(run);
  EXPECT_EQ(j.at("pressure_scheme"), "semi_implicit");
  const auto& ppe = j.at("pressure_poisson");
  EXPECT_EQ(ppe.at("solves").get<long>(), j.at("steps").get<long>());
  EXPECT_GT(ppe.at("mean_iterations").get<double>(), 1);
  EXPECT_LE(ppe.at("max_residual").get<double>(), run.scene.mps.ppe.tolerance * 1.0000001);
  EXPECT_DOUBLE_EQ(ppe.at("tolerance").get<double>(), run.scene.mps.ppe.tolerance);
}

TEST(SemiImplicitHydrostatic, PressureRisesAsRhoGDepth) {
  const auto& run = hydrostatic();
  ASSERT_EQ(run.status, run_completed);
  const auto p = test::settled_pressures(run);
  const auto& pts = run.scene.observers.pressure_points;
  const double rho_g = run.scene.fluid.density * 9.81;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double expected = rho_g * (pts[k - 1].y - pts[k].y);
    EXPECT_NEAR(p[k] - p[k - 1], expected, 0.02 * expected) << "between y = " << pts[k - 1].y << " and " << pts[k].y << " m";
  }
}

TEST(SemiImplicitHydrostatic, PressureIsRhoGDepth) {
  const auto& run = hydrostatic();
  ASSERT_EQ(run.status, run_completed);
  const auto p = test::settled_pressures(run);
  const double rho_g = run.scene.fluid.density * 9.81, h = test::still_water_level(run);
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double y = run.scene.observers.pressure_points[k].y, expected = rho_g * (h - y);
    EXPECT_NEAR(p[k], expected, 0.02 * expected) << "at y = " << y << " m";
  }
}

TEST(SemiImplicitHydrostatic, WaterStaysAtRest) {
  const auto& run = hydrostatic();
  ASSERT_EQ(run.status, run_completed);
  const double g = 9.81, h = run.scene.fluid_blocks[0].max.y;
  EXPECT_LT(test::settled_max_speed(run), 0.01 * std::sqrt(g * h));
}

// The same tank at half the spacing: Toyota's pair forces are stiffer there (omega ~ sqrt(p/rho0)/DL)
// and the part of them the Poisson equation does not see is explicit; with the pair term explicit
// and without its limit in the time step (solver.cpp, step 6) this run diverges at 0.3 s near the
// floor (docs/method.md, "The semi-implicit scheme").
TEST(SemiImplicitHydrostatic, HalfSpacingStaysAtRest) {
  const auto& run = test::run_variant_once("scenes/hydrostatic.json", "hydrostatic_semi_implicit_half", [](nlohmann::json& j) {
    test::semi_implicit(j);
    j["mps"]["resolution"] = j["mps"]["resolution"].get<double>() / 2;
  });
  ASSERT_EQ(run.status, run_completed);
  const double g = 9.81, h = run.scene.fluid_blocks[0].max.y;
  EXPECT_LT(test::settled_max_speed(run), 0.01 * std::sqrt(g * h));
}

const test::SceneRun& dam_break() {
  return test::run_variant_once("scenes/dam_break.json", "dam_break_semi_implicit", test::semi_implicit);
}

TEST(SemiImplicitDamBreak, SurgeFrontFollowsMartinMoyce) {
  const auto& run = dam_break();
  ASSERT_EQ(run.status, run_completed);
  test::expect_front_follows_martin_moyce(run);
}

// The first 0.2 s of the dam break with three pressure probes by the back wall, sampled every step.
const test::SceneRun& dam_break_pressure() {
  return test::run_variant_once("scenes/dam_break.json", "dam_break_semi_implicit_pressure", [](nlohmann::json& j) {
    test::semi_implicit(j);
    j["observers"]["pressure"] = {{"points", {{0.004, 0.004}, {0.004, 0.03}, {0.004, 0.06}}}};
    j["time"]["end"] = 0.2;
    j["time"]["probe_interval"] = 1e-4;
  });
}

// The pressure at t = 0+ in a column of width a and height H = 2a released at x = a, resting on
// the floor y = 0 against the wall x = 0: Laplace's equation with p = 0 on the top and on the
// released face, dp/dx = 0 at the wall and dp/dy = -rho g on the floor (the water starts from
// rest, so its first acceleration is grad of a harmonic pressure). With k_m = (2m + 1) pi / (2H),
//   p = rho g (H - y) - rho g (2/H) sum_m cos(k_m y) cosh(k_m x) / (k_m^2 cosh(k_m a)).
double impulsive_start_pressure(double x, double y, double a, double H, double rho_g) {
  double p = rho_g * (H - y);
  for (int m = 0; m < 4000; ++m) {
    const double k = (2 * m + 1) * M_PI / (2 * H);
    // cosh(k x) / cosh(k a) without overflow
    const double ratio = std::exp(k * (x - a)) * (1 + std::exp(-2 * k * x)) / (1 + std::exp(-2 * k * a));
    p -= rho_g * (2 / H) * std::cos(k * y) * ratio / (k * k);
  }
  return p;
}

TEST(SemiImplicitDamBreak, InitialPressureIsTheImpulsiveStartSolution) {
  const auto& run = dam_break_pressure();
  ASSERT_EQ(run.status, run_completed);
  const auto& block = run.scene.fluid_blocks[0];
  const double a = block.max.x - block.min.x, H = block.max.y - block.min.y, rho_g = run.scene.fluid.density * 9.81;
  const test::Table t = test::read_csv(run.dir + "/probes.csv");
  const auto time = t.column("t");
  // 3-6 ms: past the start's first steps (the first solve meets the lattice at rest, the next few
  // swing about the solution by 10% and settle) and before the column has moved (the front by 0.2
  // mm; the pressure at the floor is 2% above the t = 0+ value at 6.5 ms).
  for (std::size_t k = 0; k < run.scene.observers.pressure_points.size(); ++k) {
    const Vec2 q = run.scene.observers.pressure_points[k];
    const auto p = t.column("p" + std::to_string(k));
    double sum = 0;
    int count = 0;
    for (std::size_t r = 0; r < time.size(); ++r)
      if (time[r] >= 0.003 && time[r] <= 0.006) { sum += p[r]; ++count; }
    ASSERT_GE(count, 2);
    const double expected = impulsive_start_pressure(q.x, q.y, a, H, rho_g);
    EXPECT_NEAR(sum / count, expected, 0.05 * expected)
        << "at (" << q.x << ", " << q.y << ") m; hydrostatic would be " << rho_g * (H - q.y) << " Pa";
  }
}

// In an incompressible flow without impact the pressure at a point is a smooth function of time:
// over the collapse (0.03-0.2 s, before the front reaches the far wall; the time scale sqrt(a/g)
// is 76 ms) the floor pressure departs from its 2 ms running mean by less than 5% of rho g 2a RMS.
// (With the pair term of Toyota's gradient left explicit the whole column's pressure swings from
// step to step: 47% of rho g 2a, 529 Pa; operators/pressure_pair_divergence.hpp.)
TEST(SemiImplicitDamBreak, FloorPressureIsSmoothInTime) {
  const auto& run = dam_break_pressure();
  ASSERT_EQ(run.status, run_completed);
  const auto& block = run.scene.fluid_blocks[0];
  const double H = block.max.y - block.min.y, rho_g = run.scene.fluid.density * 9.81;
  const test::Table t = test::read_csv(run.dir + "/probes.csv");
  const auto time = t.column("t"), p = t.column("p0");
  double sum2 = 0;
  int count = 0;
  for (std::size_t r = 0; r < time.size(); ++r) {
    if (time[r] < 0.03 || time[r] > 0.2) continue;
    double mean = 0;
    int m = 0;
    for (std::size_t q = 0; q < time.size(); ++q)
      if (std::abs(time[q] - time[r]) <= 0.001) { mean += p[q]; ++m; }
    mean /= m;
    sum2 += (p[r] - mean) * (p[r] - mean);
    ++count;
  }
  ASSERT_GE(count, 100);
  EXPECT_LT(std::sqrt(sum2 / count), 0.05 * rho_g * H);
}

TEST(SemiImplicitDamBreak, EarlyCollapseFollowsMartinMoyce) {
  const auto& run = dam_break();
  ASSERT_EQ(run.status, run_completed);
  test::expect_early_collapse_follows_martin_moyce(run);
}

}  // namespace
}  // namespace mps
