#include "mps/run.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <new>
#include <optional>
#include <nlohmann/json.hpp>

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

namespace fs = std::filesystem;

std::string g6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// The files and folders `mps run` writes into its directory.
bool is_run_output(const fs::path& p) {
  static const char* names[] = {"run.json", "scene.json", "probes.csv", "surface.csv", "sections.csv",
                                particle_index, "particles.xdmf", "checkpoint.h5", "particles"};
  const std::string n = p.filename().string();
  if (n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) return true;
  for (const char* k : names)
    if (n == k) return true;
  return false;
}

/// The scene hash and name a run directory records (run.json, else scene.json), or none.
std::optional<std::pair<std::string, std::string>> recorded_scene(const std::string& dir) {
  std::ifstream in(dir + "/run.json");
  if (in) {
    try {
      const nlohmann::json j = nlohmann::json::parse(in);
      return std::pair{j.value("scene_hash", std::string("?")), j.value("scene", std::string("?"))};
    } catch (const std::exception&) {
      return std::pair{std::string("?"), std::string("?")};
    }
  }
  if (fs::exists(dir + "/scene.json")) {
    try {
      const Scene s = read_scene_file(dir + "/scene.json", {}, {false, false});
      return std::pair{scene_hash(s), s.name};
    } catch (const std::exception&) {
      return std::pair{std::string("?"), std::string("?")};
    }
  }
  return std::nullopt;
}

/// A new run's directory: created, or emptied of an earlier run of the same scene (or of any
/// run with --replace). A directory holding another scene's run, or files that are not a run's,
/// is refused before anything is written.
/// Returns whether the directory is new (created here).
bool prepare_out_dir(const std::string& dir, const Scene& scene, const std::string& hash, bool replace) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    if (!fs::create_directories(dir, ec) && ec)
      throw std::runtime_error("error: " + dir + ": --out: a directory that can be created (" + ec.message() + ")");
    return true;
  }
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("error: " + dir + ": --out: a directory, got a file");
  if (fs::is_empty(dir, ec)) return false;
  const auto held = recorded_scene(dir);
  if (!held)
    throw std::runtime_error("error: " + dir + ": --out: an empty directory or a run directory (it holds files but no run.json or scene.json; "
                             "nothing was removed)");
  if (held->first != hash && !replace)
    throw std::runtime_error("error: " + dir + "/run.json: scene_hash: a run of this scene, " + scene.name + " (" + hash + ", " + scene.file +
                             "), or an empty directory; it holds a run of " + held->second + " (" + held->first +
                             "); give --replace to empty it first, or another --out");
  for (const auto& e : fs::directory_iterator(dir))
    if (replace || is_run_output(e.path())) fs::remove_all(e.path());
  return false;
}

/// Removes a directory this run created if the run fails before its first record.
struct RemoveUnlessStarted {
  std::string dir;
  bool armed = false;
  ~RemoveUnlessStarted() {
    std::error_code ec;
    if (armed && std::uncaught_exceptions() > 0) fs::remove_all(dir, ec);
  }
};

/// A killed segment's leftovers: temporary files, and snapshots after the checkpoint's last one
/// (the continued run writes them again).
void remove_after_checkpoint(const std::string& dir, const std::vector<SnapshotRecord>& kept) {
  const int last = kept.empty() ? -1 : kept.back().index;
  for (const std::string sub : {std::string(), std::string("/particles")}) {
    if (!fs::is_directory(dir + sub)) continue;
    for (const auto& e : fs::directory_iterator(dir + sub)) {
      const std::string n = e.path().filename().string();
      int index = -1;
      const bool tmp = n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0;
      if (tmp || (std::sscanf(n.c_str(), "step_%d.h5", &index) == 1 && index > last)) fs::remove(e.path());
    }
  }
}

}  // namespace

RunExit run(const Scene& scene, const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  const int threads = omp_get_max_threads();
  const std::string dir = opt.out_dir, hash = scene_hash(scene);
  RemoveUnlessStarted created{dir};
  if (opt.restart) {
    if (!fs::exists(dir + "/checkpoint.h5"))
      throw std::runtime_error("error: " + dir + "/checkpoint.h5: (file): the checkpoint of the run to continue (--restart DIR: a run directory)");
  } else {
    created.armed = prepare_out_dir(dir, scene, hash, opt.replace);
  }

  for (const std::string& w : off_lattice_walls(scene)) std::fprintf(stderr, "warning: %s: walls: %s\n", scene.file.c_str(), w.c_str());
  Solver solver(scene, build_particles(scene));
  Observers observers(scene);
  ProbeLog probes(dir + "/probes.csv", observers.columns());
  ChannelSampler channel(scene, dir);
  RunProgress pr;
  if (opt.restart) {
    pr = read_checkpoint(dir + "/checkpoint.h5", solver, hash);
    if (scene.time.end < solver.clock().t)
      throw std::runtime_error("error: (command line): --end-time: a time at or after the checkpoint's t = " + g6(solver.clock().t) + " s (" + dir +
                               "/checkpoint.h5), got " + g6(scene.time.end));
    remove_after_checkpoint(dir, pr.snapshots);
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
  // A checkpoint is a state the run can continue from by itself: the probe, surface and section
  // files are flushed (atomically) to the rows it records before it is written.
  auto checkpoint = [&] {
    probes.write();
    channel.write();
    pr.snapshots = snapshots.records();
    pr.probe_rows = probes.size();
    pr.wall_seconds = clock.wall();
    pr.cpu_seconds = clock.cpu();
    write_checkpoint(dir + "/checkpoint.h5", solver, pr, hash);
  };
  record();
  created.armed = false;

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
    PhaseTimes& phases = solver.phase_times();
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
    phases.lap(Phase::observers);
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
    phases.lap(Phase::output);
    if (stop_requested) {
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
  checkpoint();
  status.status = "completed";
  if (scene.time.stop_when_steady && status.steady_at >= 0 && !steady_before) status.reason = "stopped at steady state";
  record();
  if (opt.progress) std::fprintf(stderr, "\n");
  return run_completed;
}

}  // namespace mps
