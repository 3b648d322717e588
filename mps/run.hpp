#pragma once
// `mps run`: drives the solver through a scene, writes the outputs of the contract (docs/design.md)
// (snapshots, probes.csv, run.json), checkpoints at a wall-clock interval, continues from one.
#include <string>

#include "mps/scene.hpp"

namespace mps {

struct RunOptions {
  std::string out_dir;
  int threads = 0;        // 0: OpenMP's default
  bool restart = false;   // continue from out_dir/checkpoint.h5
  bool progress = false;  // a progress line on the terminal
  bool replace = false;   // a new run may empty an out_dir that holds a run of another scene
};

/// Exit status of a run.
enum RunExit { run_completed = 0, run_error = 1, run_diverged = 2, run_stopped = 3 };

RunExit run(const Scene& scene, const RunOptions& options);

}  // namespace mps
