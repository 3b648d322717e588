// compare --scene SCENE [--mps DIR] [--foam DIR] [--truth DIR] [--reference FILE] --out DIR
//
// Puts a particle run and a VOF run of one scene (either may be left out) on the scene's common
// stations and sections, averaged over each run's steady window, and writes their agreement
// with each other, with the reference data and with hydrostatic pressure (compare/writers.hpp).
// --truth adds a run of either method (a campaign's finest, say) that the others are measured
// against: pairs "mps vs truth", "foam vs truth".
#include <cstdio>
#include <exception>
#include <map>
#include <string>

#include "compare/comparison.hpp"
#include "compare/errors.hpp"
#include "compare/snapshot.hpp"
#include "compare/writers.hpp"
#include "mps/scene.hpp"

namespace {

const char* usage =
    "usage: compare --scene SCENE [--mps DIR] [--foam DIR] [--truth DIR] [--reference FILE] --out DIR\n"
    "  DIR: a run directory of `mps run` (--mps) or `scripts/foam_run` (--foam); at least one\n"
    "  --truth DIR: a run of either method the others are measured against (pairs \"... vs truth\")\n";

}  // namespace

int main(int argc, char** argv) {
  using compare::CompareError;
  try {
    std::map<std::string, std::string> a;
    for (int i = 1; i < argc; ++i) {
      const std::string k = argv[i];
      if (k == "-h" || k == "--help") {
        std::fputs(usage, stdout);
        return 0;
      }
      if (k != "--scene" && k != "--mps" && k != "--foam" && k != "--truth" && k != "--reference" && k != "--out")
        throw CompareError("(command line)", k, "one of --scene, --mps, --foam, --truth, --reference, --out");
      if (i + 1 >= argc) throw CompareError("(command line)", k, "a value after it");
      a[k] = argv[++i];
    }
    if (!a.count("--scene")) throw CompareError("(command line)", "--scene", "the scene file both runs ran");
    if (!a.count("--out")) throw CompareError("(command line)", "--out", "the directory to write the comparison to");
    if (!a.count("--mps") && !a.count("--foam")) throw CompareError("(command line)", "--mps, --foam", "at least one run directory");
    const mps::Scene scene = mps::read_scene_file(a["--scene"], {}, {false, false});  // geometry and sampling only
    if (!scene.sampling) throw CompareError(scene.file, "sampling", "a sampling block (the stations and sections to compare)");
    std::vector<compare::RunResults> runs;
    for (const char* flag : {"--mps", "--foam"})
      if (a.count(flag)) {
        runs.push_back(compare::read_run(a[flag], scene));
        const std::string want = flag + 2;
        if (runs.back().info.method != want)
          throw CompareError(a[flag] + "/run.json", "method", "\"" + want + "\" (given with " + flag + "), got \"" + runs.back().info.method + "\"");
      }
    if (a.count("--truth")) {
      for (const char* flag : {"--mps", "--foam"})
        if (a.count(flag) && a[flag] == a["--truth"]) throw CompareError("(command line)", "--truth", std::string("a run other than the one given with ") + flag);
      runs.push_back(compare::read_run(a["--truth"], scene));
      runs.back().info.label = "truth";
    }
    std::optional<compare::Reference> ref;
    if (a.count("--reference")) ref = compare::read_reference(a["--reference"], scene);
    const compare::Comparison c = compare::compare_runs(scene, runs, ref);
    std::optional<compare::Snapshot> snapshot;
    if (a.count("--mps")) snapshot = compare::pick_snapshot(a["--mps"], c.methods.front().window, a.count("--foam") ? a["--foam"] : "");
    compare::write_outputs(a["--out"], scene, c, snapshot);
    for (const auto& m : c.metrics)
      std::printf("%-22s %-22s rmse %-10.4g max %-10.4g rel L2 %-8.3g n %d (%s)\n", m.quantity.c_str(), m.pair.c_str(), m.m.rmse,
                  m.m.max_abs, m.m.rel_l2, m.m.n, m.units.c_str());
    return 0;
  } catch (const mps::SceneError& e) {
    std::fprintf(stderr, "%s\n", e.what());
  } catch (const CompareError& e) {
    std::fprintf(stderr, "%s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: compare: %s\n", e.what());
  }
  return 1;
}
