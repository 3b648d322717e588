#pragma once
// Particle snapshots in the H5Part layout (docs/design.md): each snapshot is its own file
// particles/step_NNNNNN.h5 holding group `Step#N` (attribute TimeValue; datasets x, y, z, u, v,
// p, n, kind, id, plus the fields the scene asks for) and, outside it, group `xdmf` (the N x 3
// coordinates `xyz` and the `connectivity` 0..N-1 that ParaView's XDMF readers need; inside
// `Step#N` the H5Part reader would take them for particles). particles.h5part holds the root
// attributes and an external link `Step#N` to each, and particles.xdmf lets ParaView open the
// series. All three are written atomically, so a killed run keeps every snapshot it had finished.
#include <string>
#include <vector>

#include "mps/solver.hpp"

namespace mps {

/// The run's H5Part file (ParaView's H5Part reader claims the extension `.h5part`).
inline constexpr const char* particle_index = "particles.h5part";

/// The H5Part group of snapshot `index`, and the legend of its `kind` dataset (readers use both).
inline std::string step_group(int index) { return "Step#" + std::to_string(index); }
inline constexpr const char* kind_legend = "0 fluid, 1 wall, 2 ghost, 3 inflow buffer, 4 outflow buffer";

struct SnapshotRecord {
  int index = 0;
  Real time = 0;
  long step = 0;
  int count = 0;  // particles in the snapshot
};

class SnapshotWriter {
 public:
  SnapshotWriter(std::string dir, const Scene& scene, std::vector<SnapshotRecord> previous = {});
  void write(const Solver& solver);
  const std::vector<SnapshotRecord>& records() const { return records_; }

 private:
  void write_index_() const;
  void write_xdmf_() const;
  std::string dir_;
  const Scene& scene_;
  std::vector<SnapshotRecord> records_;
};

}  // namespace mps
