// compare/: metrics, interpolation, time averages, readers and the errors of mismatched inputs,
// on fixtures these tests write in the format both methods write (docs/design.md, "Contracts between the parts").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include "compare/comparison.hpp"
#include "compare/csv_table.hpp"
#include "compare/errors.hpp"
#include "compare/metrics.hpp"
#include "compare/profile.hpp"
#include "compare/run_results.hpp"
#include "compare/snapshot.hpp"
#include "compare/time_average.hpp"
#include "compare/writers.hpp"
#include "mps/io/h5.hpp"
#include "mps/io/snapshot_writer.hpp"
#include "mps/solver.hpp"
#include "test_support.hpp"

namespace compare {
namespace {

using mps::test::source_path;
using mps::test::scratch_dir;

const mps::Scene& weir_scene() {
  static const mps::Scene s = mps::read_scene_file(source_path("scenes/weir_free.json"));
  return s;
}

// A fixture run of the weir scene: eta(x, t), and on each section alpha, u, p as functions of
// (x, y, t), sampled every 0.5 s to t_end on heights every dy, as both methods write them.
struct Fixture {
  std::string method = "mps", status = "completed";
  std::string scene = "weir_free";
  double t_end = 20, steady_at = 10, dy = 0.0025;
  bool steady = true;
  std::vector<double> sections = weir_scene().sampling->sections;
  std::function<double(double, double)> eta = [](double, double) { return 0.17; };
  std::function<double(double, double, double)> u = [](double, double, double) { return 0.3; };
  std::function<double(double, double, double)> p;  // default: hydrostatic under eta
  std::string write(const std::string& name) const {
    const std::string dir = scratch_dir("compare/" + name);
    const double rho = weir_scene().fluid.density, g = 9.81;
    {
      std::ofstream f(dir + "/run.json");
      f << "{\"scene\": \"" << scene << "\", \"method\": \"" << method << "\", \"resolution\": 0.005, "
        << (method == "foam" ? "\"cells\": 1000, \"ranks\": 1" : "\"particles\": 1000, \"threads\": 2")
        << ", \"wall_seconds\": 60, \"time_reached\": " << t_end << ", \"steady_at\": "
        << (steady ? std::to_string(steady_at) : "null") << ", \"status\": \"" << status << "\"" << ", \"reason\": \"test\"}\n";
    }
    std::ofstream s(dir + "/surface.csv"), c(dir + "/sections.csv");
    s.precision(15);
    c.precision(15);
    s << "t,x,eta\n";
    c << "t,x,y,alpha,u,v,p\n";
    for (int k = 0; k * 0.5 <= t_end + 1e-9; ++k) {
      const double t = 0.5 * k;
      for (int i = 0; i <= 180; ++i) {
        const double x = -0.95 + 0.01 * i;
        s << t << "," << x << "," << eta(x, t) << "\n";
      }
      for (const double x : sections) {
        const double bed = bed_at(weir_scene(), x), e = eta(x, t);
        for (double y = bed + dy / 2; y < 0.3; y += dy) {
          const double alpha = y < e ? 1.0 : 0.0;
          const double pv = p ? p(x, y, t) : (y < e ? rho * g * (e - y) : 0.0);
          c << t << "," << x << "," << y << "," << alpha << "," << (y < e ? u(x, y, t) : 0.0) << ",0," << pv << "\n";
        }
      }
    }
    return dir;
  }
};

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const CompareError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(CompareMetrics, KnownErrors) {
  const std::vector<double> b{1, 2, 3, 4}, a{1.1, 1.9, 3.0, 4.2};  // errors 0.1, -0.1, 0, 0.2
  const ErrorMetrics m = error_metrics(a, b);
  EXPECT_EQ(m.n, 4);
  EXPECT_NEAR(m.rmse, std::sqrt((0.01 + 0.01 + 0 + 0.04) / 4), 1e-12);
  EXPECT_NEAR(m.max_abs, 0.2, 1e-12);
  EXPECT_NEAR(m.rel_l2, std::sqrt(0.06 / 30), 1e-12);
  // points where either side is not a number are left out
  const std::vector<double> a2{1.1, std::nan(""), 3.0, 4.2};
  EXPECT_EQ(error_metrics(a2, b).n, 3);
  EXPECT_NEAR(error_metrics(a2, b).rmse, std::sqrt(0.05 / 3), 1e-12);
}

TEST(CompareInterpolation, RecoversALinearFieldOnSampledLines) {
  // a VOF sampled line: uneven heights, f = 2 + 3 y
  const std::vector<double> y{0.0, 0.004, 0.0075, 0.013, 0.02, 0.031};
  std::vector<double> f;
  for (double v : y) f.push_back(2 + 3 * v);
  for (double q = 0.0; q <= 0.031; q += 0.0007) EXPECT_NEAR(interpolate_linear(y, f, q), 2 + 3 * q, 1e-13) << q;
  EXPECT_TRUE(std::isnan(interpolate_linear(y, f, 0.04)));
  EXPECT_TRUE(std::isnan(interpolate_linear(y, f, -0.001)));
}

TEST(CompareTimeAverage, MeanAndTemporalStdOverTheWindow) {
  Series s;
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.05 * k;
    s.t.push_back(t);
    s.value.push_back({0.17 + 0.004 * std::sin(2 * M_PI * t / 0.5), t < 10 ? 1.0 : std::nan("")});
  }
  const Averaged a = time_average(s, Window{5, 15, "scene"});  // 20 whole periods (201 samples)
  EXPECT_NEAR(a.mean[0], 0.17, 1e-5);
  EXPECT_NEAR(a.std[0], 0.004 / std::sqrt(2.0), 2e-5);
  EXPECT_EQ(a.count[0], 201);
  EXPECT_EQ(a.count[1], 100);  // NaN samples (a dry station) are left out
  EXPECT_DOUBLE_EQ(a.mean[1], 1.0);
}

TEST(CompareReaders, ReadsWhatBothMethodsWrite) {
  Fixture fx;
  fx.eta = [](double x, double) { return 0.17 - 0.01 * (x + 0.95); };
  const RunResults r = read_run(fx.write("read"), weir_scene());
  EXPECT_EQ(r.info.method, "mps");
  EXPECT_EQ(r.info.size, 1000);
  EXPECT_DOUBLE_EQ(*r.info.steady_at, 10.0);
  ASSERT_EQ(r.surface.x.size(), 181u);
  ASSERT_EQ(r.surface.eta.t.size(), 41u);
  EXPECT_NEAR(r.surface.eta.value[3][100], 0.17 - 0.01 * (-0.95 + 1.0 + 0.95), 1e-9);
  ASSERT_EQ(r.sections.size(), 5u);
  EXPECT_NEAR(r.sections[2].x, 0.04, 1e-12);
  EXPECT_NEAR(r.sections[2].y.front(), 0.076 + 0.00125, 1e-9);  // on the crest
}

TEST(CompareReaders, MismatchedInputsAreClearErrors) {
  const mps::Scene& scene = weir_scene();
  Fixture diverged;
  diverged.status = "diverged";
  EXPECT_EQ(error_of([&] { read_run(diverged.write("diverged"), scene); }),
            "error: " + std::string(WEIRLAB_TEST_TMP) + "/compare/diverged/run.json: status: a completed run, got \"diverged\" (test)");
  Fixture other;
  other.scene = "dam_break";
  EXPECT_NE(error_of([&] { read_run(other.write("other"), scene); }).find("run.json: scene: a run of scene \"weir_free\""), std::string::npos);
  Fixture fewer;
  fewer.sections = {-0.1, 0.0, 0.076, 0.24};  // no x = 0.04
  EXPECT_NE(error_of([&] { read_run(fewer.write("fewer"), scene); })
                .find("sections.csv: x: the scene's section x = 0.04 m (the run has: -0.1, 0, 0.076, 0.24)"),
            std::string::npos);
  {  // a missing field
    const std::string dir = Fixture{}.write("nofield");
    std::ofstream(dir + "/surface.csv") << "t,x\n0,0\n";
    EXPECT_NE(error_of([&] { read_run(dir, scene); }).find("surface.csv: eta: a column of the file (it has: t, x)"), std::string::npos);
  }
  {  // a missing run
    EXPECT_NE(error_of([&] { read_run(std::string(WEIRLAB_TEST_TMP) + "/compare/none", scene); }).find("run.json: (file): the run record"),
              std::string::npos);
  }
  {  // no steady window
    Fixture never;
    never.steady = false;
    const RunResults r = read_run(never.write("never"), scene);
    EXPECT_NE(error_of([&] { averaging_window(scene, r.info, r.surface.eta); })
                  .find("run.json: steady_at: a steady state to average over; the run never became steady"),
              std::string::npos);
  }
}

TEST(CompareRuns, KnownOffsetsBetweenTwoRunsAndHydrostatics) {
  const mps::Scene& scene = weir_scene();
  Fixture a, b;
  b.method = "foam";
  b.dy = 0.002;  // the VOF lines at another spacing
  a.eta = [](double x, double) { return 0.12 - 0.05 * std::tanh(10 * x); };
  b.eta = [](double x, double) { return 0.122 - 0.05 * std::tanh(10 * x); };  // 2 mm higher everywhere
  a.u = [](double, double y, double) { return 0.2 + 2 * y; };
  b.u = [](double, double y, double) { return 0.25 + 2 * y; };  // 0.05 m/s faster
  const std::vector<RunResults> runs{read_run(a.write("a"), scene), read_run(b.write("b"), scene)};
  const Comparison c = compare_runs(scene, runs, std::nullopt);
  auto metric = [&](const std::string& q, const std::string& pair) {
    for (const auto& m : c.metrics)
      if (m.quantity == q && m.pair == pair) return m.m;
    ADD_FAILURE() << q << " " << pair;
    return ErrorMetrics{};
  };
  // windows from 5 s before the steady time to the end
  EXPECT_DOUBLE_EQ(c.methods[0].window.t0, 5.0);
  EXPECT_DOUBLE_EQ(c.methods[0].window.t1, 20.0);
  EXPECT_NEAR(metric("surface", "mps vs foam").rmse, 0.002, 1e-9);
  EXPECT_NEAR(metric("surface", "mps vs foam").max_abs, 0.002, 1e-9);
  EXPECT_EQ(metric("surface", "mps vs foam").n, 181);
  EXPECT_NEAR(metric("u at x = 0.04 m", "mps vs foam").rmse, 0.05, 1e-9);  // linear in y: interpolated exactly
  // heights on the common grid every max(2.5 mm, 2 mm), below the lower surface
  const auto& y = c.heights[2];
  ASSERT_GT(y.size(), 5u);
  EXPECT_NEAR(y[1] - y[0], 0.0025, 1e-12);
  EXPECT_LT(y.back(), c.methods[0].sections[2].eta);
  EXPECT_GE(y.front(), 0.076);
  // hydrostatic pressure under each method's own surface is recovered (linear in y; the
  // wet column stops short of the surface's cell, where alpha jumps)
  EXPECT_LT(metric("p at x = -0.1 m", "mps vs hydrostatic").max_abs, 1e-6);
  EXPECT_LT(metric("p at x = -0.1 m", "foam vs hydrostatic").max_abs, 1e-6);
  // the pressure difference between the methods is rho g (2 mm)
  EXPECT_NEAR(metric("p at x = -0.1 m", "mps vs foam").rmse, 998.2 * 9.81 * 0.002, 1e-6);
}

TEST(CompareRuns, AgainstTheReferenceDepths) {
  const mps::Scene& scene = weir_scene();
  Fixture a;
  a.eta = [](double x, double) { return x < 0 ? 0.173 : 0.05; };  // 2 mm above 0.171 upstream, 2.1 mm above 0.0479 downstream
  const std::vector<RunResults> runs{read_run(a.write("ref"), scene)};
  const Reference ref = read_reference(source_path("scenes/reference/weir_xiao_jin_2016.json"), scene);
  ASSERT_EQ(ref.surface.size(), 2u);
  EXPECT_DOUBLE_EQ(ref.surface[0].x, -0.5);
  EXPECT_DOUBLE_EQ(ref.surface[0].eta, 0.171);
  const Comparison c = compare_runs(scene, runs, ref);
  for (const auto& m : c.metrics)
    if (m.pair == "mps vs reference") {
      EXPECT_EQ(m.m.n, 2);
      EXPECT_NEAR(m.m.max_abs, 0.0021, 1e-9);
      EXPECT_NEAR(m.m.rmse, std::sqrt((0.002 * 0.002 + 0.0021 * 0.0021) / 2), 1e-9);
    }
  EXPECT_NEAR(c.methods[0].upstream_depth, 0.173, 1e-12);
  EXPECT_NEAR(c.methods[0].downstream_depth, 0.05, 1e-12);
  // and the outputs are written
  const std::string out = scratch_dir("compare/ref_out");
  write_outputs(out, scene, c);
  const auto j = mps::test::read_json(out + "/metrics.json");
  EXPECT_EQ(j["reference"]["condition"], "free");
  EXPECT_EQ(j["runs"]["mps"]["window_s"][0], 5.0);
  EXPECT_TRUE(std::filesystem::exists(out + "/profiles.h5"));
  EXPECT_EQ(CsvTable::read(out + "/surface.csv").rows(), 181u);
}

// Two runs of one method, the second named the truth (compare --truth: a campaign's finest run):
// the pair is "foam vs truth" and its metrics are the known offset.
TEST(CompareRuns, AgainstATruthRunOfTheSameMethod) {
  const mps::Scene& scene = weir_scene();
  Fixture coarse, fine;
  coarse.method = fine.method = "foam";
  coarse.eta = [](double, double) { return 0.173; };
  fine.eta = [](double, double) { return 0.170; };
  std::vector<RunResults> runs{read_run(coarse.write("coarse"), scene), read_run(fine.write("fine"), scene)};
  runs[1].info.label = "truth";
  const Comparison c = compare_runs(scene, runs, std::nullopt);
  int found = 0;
  for (const auto& m : c.metrics)
    if (m.quantity == "surface" && m.pair == "foam vs truth") {
      ++found;
      EXPECT_NEAR(m.m.rmse, 0.003, 1e-9);
    }
  EXPECT_EQ(found, 1);
  const std::string out = scratch_dir("compare/truth_out");
  write_outputs(out, scene, c);
  const auto j = mps::test::read_json(out + "/metrics.json");
  EXPECT_EQ(j["runs"]["truth"]["method"], "foam");
  EXPECT_TRUE(j["runs"].contains("foam"));
  EXPECT_EQ(CsvTable::read(out + "/surface.csv").column("eta_truth").size(), 181u);
}

// The particles' H5Part output, written by mps's own SnapshotWriter at three times 0.01 s apart
// (still water stepped by the solver), and a VOF case with time directories 0, 0.5 and 1: compare reads the
// snapshots back exactly and picks the latest time inside the window that both wrote.
TEST(CompareSnapshot, ReadsTheParticleOutputAndPicksACommonTime) {
  const mps::Scene scene = mps::read_scene_file(source_path("scenes/hydrostatic.json"));
  mps::Solver solver(scene, mps::build_particles(scene));
  const std::string mps_dir = scratch_dir("compare/snap_mps"), foam_dir = scratch_dir("compare/snap_foam");
  mps::SnapshotWriter writer(mps_dir, scene);
  std::vector<double> written_t;
  std::vector<double> x_written, speed_written;
  for (int k = 0; k < 3; ++k) {
    const double until = 0.01 * k;  // snapshots 0.01 s apart: five times the VOF matching tolerance
    while (solver.clock().t < until) ASSERT_FALSE(solver.step().has_value());
    writer.write(solver);
    written_t.push_back(solver.clock().t);
  }
  const auto& f = solver.fluid();
  for (int i = 0; i < f.size(); ++i) {
    x_written.push_back(f.x[i]);
    speed_written.push_back(std::hypot(f.u[i], f.v[i]));
  }
  const auto times = particle_snapshot_times(mps_dir);
  ASSERT_EQ(times.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(times[k].t, written_t[k]);
  const ParticleSnapshot last = read_particle_snapshot(mps_dir, 2);
  ASSERT_GE(last.x.size(), f.size());
  for (int i = 0; i < f.size(); ++i) {  // fluid first, as the writer orders them
    EXPECT_DOUBLE_EQ(last.x[i], x_written[i]);
    EXPECT_DOUBLE_EQ(last.speed[i], speed_written[i]);
    EXPECT_EQ(last.kind[i], 0);
  }
  EXPECT_GT(*std::max_element(last.speed.begin(), last.speed.end()), 0.0);  // gravity has moved them
  EXPECT_EQ(std::count(last.kind.begin(), last.kind.end(), 1) + std::count(last.kind.begin(), last.kind.end(), 2),
            static_cast<long>(solver.wall().size()));

  // the VOF wrote at times[0] and times[1] (within 1 ms, inside the tolerance of 2 ms) and later
  // than the particles
  std::filesystem::create_directories(foam_dir + "/case/constant");
  for (const double t : {times[0].t, times[1].t + 0.001, 5.0}) std::filesystem::create_directories(foam_dir + "/case/" + fmt(t));
  const Window all{0, 10, "scene"}, early{0, times[1].t, "scene"};
  const double tolerance = 0.002;
  auto both = pick_snapshot(mps_dir, all, foam_dir, tolerance);
  ASSERT_TRUE(both.has_value());
  EXPECT_EQ(both->particles.step, "Step#1");  // Step#2 has no VOF field beside it
  EXPECT_EQ(both->foam_time, fmt(times[1].t + 0.001));
  auto alone = pick_snapshot(mps_dir, early, "", tolerance);
  ASSERT_TRUE(alone.has_value());
  EXPECT_EQ(alone->particles.step, "Step#1");  // the latest inside the window
  EXPECT_FALSE(pick_snapshot(mps_dir, Window{5, 6, "scene"}, foam_dir, tolerance).has_value());

  // snapshot.h5 holds what was read
  const std::string out = scratch_dir("compare/snap_out") + "/snapshot.h5";
  write_snapshot(out, *both);
  const auto h = mps::h5::open_file(out);
  const auto g = mps::h5::open_group(h.get(), "particles");
  EXPECT_EQ(mps::h5::read<double>(g.get(), "speed"), both->particles.speed);
  EXPECT_EQ(mps::h5::read_attr_string(g.get(), "foam_time"), both->foam_time);

  // a run without snapshots is a clear error
  EXPECT_NE(error_of([&] { particle_snapshot_times(scratch_dir("compare/snap_none")); })
                .find("particles.h5part: (file): the run's H5Part index"),
            std::string::npos);
}

}  // namespace
}  // namespace compare
