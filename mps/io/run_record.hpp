#pragma once
// run.json (docs/design.md, "run.json"; both methods): what ran, on what, how long, and how it ended.
#include <optional>
#include <string>

#include "mps/observers/hydraulics.hpp"
#include "mps/solver.hpp"

namespace mps {

struct RunStatus {
  std::string status = "running";  // running, completed, diverged, stopped
  std::string reason;              // why it diverged or stopped
  long failed_step = -1;
  Real failed_time = -1;
  Real steady_at = -1;             // when the upstream depth became steady (a channel), or -1
  std::optional<ChannelHydraulics> hydraulics;  // a channel: the last 5 s of its probes
};

void write_run_record(const std::string& path, const Solver& solver, int threads, double wall_seconds,
                      double cpu_seconds, const RunStatus& status);

}  // namespace mps
