// The `mps` command.
//   mps run SCENE --out DIR [--replace] [--threads N] [--resolution DL] [--end-time T]
//   mps run --restart DIR [--threads N] [--end-time T]
//   mps bench [--particles N] [--threads T] [--steps S] [--scene FILE]
//   mps scene SCENE [--resolution DL] [--end-time T] [--cell-size H] [--method mps|foam]
#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mps/geometry.hpp"
#include "mps/run.hpp"
#include "mps/scene.hpp"
#include "mps/solver.hpp"

namespace {

const char* usage =
    "usage:\n"
    "  mps run SCENE --out DIR [--replace] [--threads N] [--resolution DL] [--end-time T]\n"
    "      --replace: empty an --out that holds a run of another scene first\n"
    "  mps run --restart DIR [--threads N] [--end-time T]\n"
    "  mps bench [--particles N] [--threads T] [--steps S] [--scene FILE]\n"
    "  mps scene SCENE [--resolution DL] [--end-time T] [--cell-size H] [--method mps|foam]\n"
    "      validates SCENE and prints it resolved (defaults, derived geometry, size estimate) as JSON;\n"
    "      --method: check only that method's limits (the other's are warnings)\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string g6(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

/// Parses `--flag value` pairs, `--switch`es and positional arguments; every flag must be
/// known and given once.
struct Args {
  std::vector<std::string> positional;
  std::map<std::string, std::string> flags;
  Args(int argc, char** argv, int first, const std::vector<std::string>& known, const std::vector<std::string>& switches = {}) {
    for (int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      if (a.rfind("--", 0) == 0) {
        const bool is_switch = std::find(switches.begin(), switches.end(), a) != switches.end();
        if (!is_switch && std::find(known.begin(), known.end(), a) == known.end())
          throw UsageError("error: (command line): " + a + ": an option of this command, see usage");
        if (flags.count(a)) throw UsageError("error: (command line): " + a + ": given once, got it twice");
        if (is_switch) {
          flags[a] = "";
          continue;
        }
        if (i + 1 >= argc) throw UsageError("error: (command line): " + a + ": a value after it");
        flags[a] = argv[++i];
      } else {
        positional.push_back(a);
      }
    }
  }
  bool has(const std::string& f) const { return flags.count(f) > 0; }
  double number(const std::string& f, double lo) const {
    char* end = nullptr;
    const std::string& s = flags.at(f);
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || !std::isfinite(v) || v <= lo)
      throw UsageError("error: (command line): " + f + ": a number > " + g6(lo) + ", got \"" + s + "\"");
    return v;
  }
  /// A whole number in [lo, hi].
  int integer(const std::string& f, int lo, int hi, const std::string& why = "") const {
    char* end = nullptr;
    const std::string& s = flags.at(f);
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || v != std::floor(v) || v < lo || v > hi)
      throw UsageError("error: (command line): " + f + ": a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + why +
                       ", got \"" + s + "\"");
    return static_cast<int>(v);
  }
};

/// --threads: at most the processors this process may run on (more only stall OpenMP's barriers).
int threads_flag(const Args& args) {
  const int procs = omp_get_num_procs();
  return args.integer("--threads", 1, procs, " (the " + std::to_string(procs) + " processors this process may use)");
}

/// The warnings of a scene read for one method (the other method's limits).
void print_warnings(const mps::Scene& scene) {
  for (const auto& w : scene.warnings) std::fprintf(stderr, "%s\n", w.c_str());
}

/// Refuses a run whose estimated memory exceeds what the machine has available.
void check_memory(const mps::Scene& scene, const mps::SizeEstimate& e) {
  const double avail = mps::available_memory();
  if (avail > 0 && e.mps_bytes > avail)
    throw std::runtime_error("error: " + scene.file + ": " + (e.pool > e.fluid + e.wall ? "mps.storage_particles" : "mps.resolution") +
                             ": a run that fits the memory available, " + g6(avail / 1e9) + " GB (/proc/meminfo MemAvailable), got an estimate of " +
                             g6(e.mps_bytes / 1e9) + " GB for " + g6(e.particles()) + " particles at mps.resolution = " + g6(scene.mps.DL) + " m");
}

int cmd_run(int argc, char** argv) {
  const Args args(argc, argv, 2, {"--out", "--threads", "--resolution", "--end-time", "--restart"}, {"--replace"});
  mps::SceneOverrides ov;
  if (args.has("--end-time")) ov.end_time = args.number("--end-time", 0);
  mps::RunOptions opt;
  if (args.has("--threads")) opt.threads = threads_flag(args);
  opt.replace = args.has("--replace");
  std::string scene_path;
  if (args.has("--restart")) {
    if (!args.positional.empty() || args.has("--out") || args.has("--resolution") || args.has("--replace"))
      throw UsageError("error: (command line): --restart: only --threads and --end-time go with it (the run's scene.json fixes the rest)");
    opt.out_dir = args.flags.at("--restart");
    opt.restart = true;
    scene_path = opt.out_dir + "/scene.json";
  } else {
    if (args.positional.size() != 1) throw UsageError("error: (command line): SCENE: one scene file");
    if (!args.has("--out")) throw UsageError("error: (command line): --out: the output directory");
    if (args.has("--resolution")) ov.resolution = args.number("--resolution", 0);
    scene_path = args.positional[0];
    opt.out_dir = args.flags.at("--out");
  }
  const mps::Scene scene = mps::read_scene_file(scene_path, ov, {true, false});
  print_warnings(scene);
  check_memory(scene, mps::estimate_size(scene));
  opt.progress = ::isatty(STDERR_FILENO) && std::getenv("CI") == nullptr;
  try {
    return mps::run(scene, opt);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("error: " + scene_path + ": (memory): more memory than the machine gave this run (std::bad_alloc; `mps scene` prints "
                             "the estimate: a coarser mps.resolution or a smaller pool needs less); what it wrote is in " + opt.out_dir);
  }
}

int cmd_bench(int argc, char** argv) {
  const Args args(argc, argv, 2, {"--particles", "--threads", "--steps", "--scene"});
  const int particles = args.has("--particles") ? args.integer("--particles", 100, 100000000) : 40000;
  const int threads = args.has("--threads") ? threads_flag(args) : omp_get_max_threads();
  const std::string path = args.has("--scene") ? args.flags.at("--scene") : std::string(WEIRLAB_SOURCE_DIR) + "/scenes/dam_break.json";
  omp_set_num_threads(threads);

  // The spacing that puts `particles` fluid particles in the column, a whole number across it.
  const mps::Scene base = mps::read_scene_file(path);
  double area = 0;
  for (const auto& b : base.fluid_blocks) area += b.width() * b.height();
  const double width = base.fluid_blocks.front().width();
  const double DL = width / std::round(width / std::sqrt(area / particles));
  mps::SceneOverrides ov;
  ov.resolution = DL;
  const mps::Scene scene = mps::read_scene_file(path, ov);
  mps::Solver solver(scene, mps::build_particles(scene));

  {  // warm-up: caches, pages, the processor's clock; at least 10 steps and 1 s
    const auto start = std::chrono::steady_clock::now();
    for (int k = 0; k < 10 || std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 1.0; ++k)
      if (auto f = solver.step()) throw std::runtime_error("error: " + path + ": bench: the run diverged: " + f->reason);
  }
  // Timed in blocks of at least 1 s (or --steps steps); the machine is shared, so the median
  // block is the figure and the fastest block is reported beside it.
  using clock = std::chrono::steady_clock;
  const long fixed = args.has("--steps") ? args.integer("--steps", 1, 1000000000) : -1;
  const int blocks = 7;
  std::vector<double> per_step;
  long steps = 0;
  double seconds = 0;
  for (int b = 0; b < blocks; ++b) {
    const auto start = clock::now();
    long s = 0;
    double t = 0;
    do {
      if (auto f = solver.step()) throw std::runtime_error("error: " + path + ": bench: the run diverged: " + f->reason);
      ++s;
      t = std::chrono::duration<double>(clock::now() - start).count();
    } while (fixed > 0 ? s < fixed : (t < 1.0 || s < 3));
    per_step.push_back(t / s);
    steps += s;
    seconds += t;
  }
  std::sort(per_step.begin(), per_step.end());
  const double median = per_step[blocks / 2], best = per_step.front();
  const int nf = solver.fluid().size();
  nlohmann::ordered_json j;
  j["particles"] = nf;
  j["wall_and_ghost_particles"] = solver.wall().size();
  j["threads"] = threads;
  j["steps"] = steps;
  j["seconds"] = seconds;
  j["blocks"] = blocks;
  j["particle_steps_per_s"] = std::round(nf / median);
  j["particle_steps_per_s_per_thread"] = std::round(nf / median / threads);
  j["ns_per_particle_step"] = 1e9 * median / nf;
  j["ns_per_particle_step_best"] = 1e9 * best / nf;
  j["DL"] = DL;
  j["re_over_DL"] = scene.mps.re_over_DL;
  std::cout << j.dump() << std::endl;
  return 0;
}

/// The one scene validator for both methods: foam_cases/ renders from what this prints.
int cmd_scene(int argc, char** argv) {
  const Args args(argc, argv, 2, {"--resolution", "--end-time", "--cell-size", "--method"});
  if (args.positional.size() != 1) throw UsageError("error: (command line): SCENE: one scene file");
  mps::SceneOverrides ov;
  if (args.has("--resolution")) ov.resolution = args.number("--resolution", 0);
  if (args.has("--end-time")) ov.end_time = args.number("--end-time", 0);
  if (args.has("--cell-size")) ov.cell_size = args.number("--cell-size", 0);
  mps::SceneChecks checks;
  if (args.has("--method")) {
    const std::string m = args.flags.at("--method");
    if (m != "mps" && m != "foam") throw UsageError("error: (command line): --method: \"mps\" or \"foam\", got \"" + m + "\"");
    checks = {m == "mps", m == "foam"};
  }
  const mps::Scene scene = mps::read_scene_file(args.positional[0], ov, checks);
  print_warnings(scene);
  const mps::SizeEstimate e = mps::estimate_size(scene);
  if (checks.mps) check_memory(scene, e);
  const double avail = mps::available_memory();
  if (checks.foam && avail > 0 && e.foam_bytes > avail)
    throw std::runtime_error("error: " + scene.file + ": foam.cell_size: a mesh that fits the memory available, " + g6(avail / 1e9) +
                             " GB (/proc/meminfo MemAvailable), got an estimate of " + g6(e.foam_bytes / 1e9) + " GB for " + g6(e.foam_cells) + " cells");
  nlohmann::ordered_json j = mps::resolved_json(scene);
  nlohmann::ordered_json est{{"particles", std::llround(e.particles())},
                             {"particles_by_kind", {{"fluid", std::llround(e.fluid)}, {"wall_and_ghost", std::llround(e.wall)}, {"storage_pool", std::llround(e.pool)}}},
                             {"max_particles", scene.mps.max_particles},
                             {"mps_memory_bytes", std::llround(e.mps_bytes)}};
  if (scene.foam) {
    est["foam_cells"] = std::llround(e.foam_cells);
    est["foam_memory_bytes"] = std::llround(e.foam_bytes);
  }
  est["memory_available_bytes"] = std::llround(avail);
  est["note"] = "before allocation: particles from the geometry and spacing (wall layers along every solid face), neighbour lists and grids; "
                "VOF cells from the domain, cell size and refinement, about 2 kB a cell";
  j["estimate"] = est;
  std::cout << j.dump(2) << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw UsageError("error: (command line): COMMAND: one of run, bench, scene");
    const std::string cmd = argv[1];
    if (cmd == "run") return cmd_run(argc, argv);
    if (cmd == "bench") return cmd_bench(argc, argv);
    if (cmd == "scene") return cmd_scene(argc, argv);
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
      std::cout << usage;
      return 0;
    }
    throw UsageError("error: (command line): " + cmd + ": one of run, bench, scene");
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n" << usage;
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: " << (argc > 2 ? argv[2] : "mps") << ": (memory): more memory than the machine gave this process (std::bad_alloc); "
              << "`mps scene` prints the estimate (a coarser mps.resolution, a lower mps.max_particles)\n";
    return 1;
  } catch (const std::length_error& e) {
    std::cerr << "error: " << (argc > 2 ? argv[2] : "mps") << ": (memory): an array larger than can be allocated (" << e.what() << ")\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
