#include "mps/run.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "mps/geometry.hpp"
#include "mps/io/atomic_file.hpp"
#include "mps/io/checkpoint.hpp"
#include "mps/io/probe_log.hpp"
#include "mps/io/run_record.hpp"
#include "mps/io/snapshot_writer.hpp"
#include "mps/observers/hydraulics.hpp"
#include "mps/observers/observers.hpp"
#include "mps/observers/sections.hpp"
#include "mps/solver.hpp"

namespace mps {
namespace {

std::atomic<bool> stop_requested{false};
extern "C" void on_signal(int) { stop_requested = true; }

/// The first multiple of `interval` after t.
Real next_multiple(Real t, Real interval) { return interval * (std::floor(t / interval + 1e-9) + 1); }

class Stopwatch {
 public:
  Stopwatch(double wall0, double cpu0) : wall0_(wall0), cpu0_(cpu0) {}
  double wall() const { return wall0_ + std::chrono::duration<double>(Clock::now() - start_).count(); }
  double cpu() const { return cpu0_ + double(std::clock() - cpu_start_) / CLOCKS_PER_SEC; }
  double since_start() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_ = Clock::now();
  std::clock_t cpu_start_ = std::clock();
  double wall0_, cpu0_;
};

std::string hms(double s) {
  char buf[32];
  const long v = std::lround(std::max(0.0, s));
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", v / 3600, v / 60 % 60, v % 60);
  return buf;
}

}  // namespace

RunExit run(const Scene& scene, const RunOptions& opt) {
  namespace fs = std::filesystem;
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  const int threads = omp_get_max_threads();
  fs::create_directories(opt.out_dir);
  const std::string dir = opt.out_dir, hash = scene_hash(scene);

  for (const std::string& w : off_lattice_walls(scene)) std::fprintf(stderr, "warning: %s: walls: %s\n", scene.file.c_str(), w.c_str());
  Solver solver(scene, build_particles(scene));
  Observers observers(scene);
  ProbeLog probes(dir + "/probes.csv", observers.columns());
  ChannelSampler channel(scene, dir);
  RunProgress pr;
  if (opt.restart) {
    pr = read_checkpoint(dir + "/checkpoint.h5", solver, hash);
    probes.load(pr.probe_rows);
    channel.load_until(solver.clock().t);
  }
  write_file_atomically(dir + "/scene.json", scene.effective.dump(2) + "\n");  // what ran (restart reads it)
  SnapshotWriter snapshots(dir, scene, pr.snapshots);
  if (!opt.restart) {
    snapshots.write(solver);
    probes.add(observers.sample(solver));
    probes.write();
    channel.sample(solver);
    channel.write();
    pr.next_snapshot = scene.time.snapshot_interval;
    pr.next_probe = scene.time.probe_interval;
  }

  Stopwatch clock(pr.wall_seconds, pr.cpu_seconds);
  RunStatus status;
  auto record = [&] { write_run_record(dir + "/run.json", solver, threads, clock.wall(), clock.cpu(), status); };
  auto checkpoint = [&] {
    pr.snapshots = snapshots.records();
    pr.probe_rows = probes.size();
    pr.wall_seconds = clock.wall();
    pr.cpu_seconds = clock.cpu();
    write_checkpoint(dir + "/checkpoint.h5", solver, pr, hash);
  };
  record();

  stop_requested = false;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  double last_checkpoint = clock.since_start(), last_progress = -1;
  const long first_step = solver.clock().step;
  const Real t_start = solver.clock().t, t_end = scene.time.end;

  // Steady state and the hydraulics of a channel (observers/hydraulics.hpp).
  const int upstream_column = probe_column(probes.columns(), "upstream_depth");
  if (opt.restart) status.steady_at = first_steady_time(probes.rows(), upstream_column);

  // A run continued after it stopped at steady state goes on to the end time: asked for more.
  const bool steady_before = status.steady_at >= 0;
  auto done = [&] { return solver.clock().t >= t_end || (scene.time.stop_when_steady && status.steady_at >= 0 && !steady_before); };
  while (!done()) {
    if (auto failure = solver.step()) {
      status.status = "diverged";
      status.reason = failure->reason;
      status.failed_step = solver.clock().step;
      status.failed_time = solver.clock().t;
      probes.write();
      channel.write();
      record();
      std::fprintf(stderr, "%serror: %s: diverged at step %ld, t = %.6g s: %s (last good snapshot: particles.h5part Step#%d, t = %.6g s)\n",
                   opt.progress ? "\n" : "", scene.file.c_str(), status.failed_step, status.failed_time, failure->reason.c_str(),
                   snapshots.records().back().index, snapshots.records().back().time);
      return run_diverged;
    }
    const Real t = solver.clock().t;
    if (t >= pr.next_probe) {
      probes.add(observers.sample(solver));
      channel.sample(solver);
      pr.next_probe = next_multiple(t, scene.time.probe_interval);
      status.hydraulics = channel_hydraulics(probes.columns(), probes.rows());
      if (status.steady_at < 0 && is_steady(probes.rows(), upstream_column)) {
        status.steady_at = t;
        record();
      }
    }
    if (t >= pr.next_snapshot) {
      snapshots.write(solver);
      probes.write();
      channel.write();
      record();
      pr.next_snapshot = next_multiple(t, scene.time.snapshot_interval);
    }
    const double now = clock.since_start();
    if (now - last_checkpoint >= scene.mps.checkpoint_interval) {
      checkpoint();
      last_checkpoint = now;
    }
    if (stop_requested) {
      probes.write();
      channel.write();
      checkpoint();
      status.status = "stopped";
      status.reason = "interrupted by a signal; continue with: mps run --restart " + dir;
      record();
      std::fprintf(stderr, "%smps: stopped at t = %.6g s; checkpoint written to %s/checkpoint.h5\n", opt.progress ? "\n" : "", t, dir.c_str());
      return run_stopped;
    }
    if (opt.progress && now - last_progress >= 0.5) {
      last_progress = now;
      const double rate = (solver.clock().step - first_step) / std::max(now, 1e-9);
      const double eta = (t > t_start) ? now * (t_end - t) / (t - t_start) : 0;
      std::fprintf(stderr, "\r  t = %.4f / %.4f s   step %ld   %.0f steps/s   ETA %s   ", t, t_end, solver.clock().step, rate, hms(eta).c_str());
      std::fflush(stderr);
    }
  }
  if (snapshots.records().back().step != solver.clock().step) snapshots.write(solver);
  probes.write();
  channel.write();
  checkpoint();
  status.status = "completed";
  if (scene.time.stop_when_steady && status.steady_at >= 0 && !steady_before) status.reason = "stopped at steady state";
  record();
  if (opt.progress) std::fprintf(stderr, "\n");
  return run_completed;
}

}  // namespace mps
