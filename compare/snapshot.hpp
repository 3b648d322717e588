#pragma once
// The picture a hydraulic engineer looks at first: the particles at one time beside the VOF
// field at the same time. compare picks the time and reads the particles from the run's H5Part
// output (particles.h5part, docs/outputs.md); scripts/plot_compare.py draws them beside alpha.water.
//
//   time   the latest particle snapshot inside the particle run's averaging window at which the
//          VOF run also wrote its fields (a time directory of FOAM_DIR/case within `tolerance`);
//          without a VOF run, the latest snapshot inside the window
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compare/time_average.hpp"

namespace compare {

struct SnapshotTime {
  int index = 0;  // Step#index of particles.h5part
  Real t = 0;     // s
};

/// Every snapshot particles.h5part indexes (Step#0 ... Step#NumSteps-1), with its TimeValue.
std::vector<SnapshotTime> particle_snapshot_times(const std::string& mps_dir);

/// The time directories interFoam wrote in FOAM_DIR/case (names that are numbers), by time.
std::vector<std::pair<Real, std::string>> foam_field_times(const std::string& foam_dir);

struct ParticleSnapshot {
  Real t = 0;
  std::string step;                 // "Step#12"
  std::vector<Real> x, y, speed;    // m, m, m/s
  std::vector<std::uint8_t> kind;   // 0 fluid, 1 wall, 2 ghost, 3 inflow buffer, 4 outflow buffer
};

ParticleSnapshot read_particle_snapshot(const std::string& mps_dir, int index);

struct Snapshot {
  ParticleSnapshot particles;
  std::string foam_time;  // the VOF's time directory at the same time, or empty
};

/// The snapshot to draw (see above); nullopt when the particle run wrote none in its window or
/// none the VOF run shares.
std::optional<Snapshot> pick_snapshot(const std::string& mps_dir, const Window& window, const std::string& foam_dir,
                                      Real tolerance = 0.01);

/// snapshot.h5: /particles {x, y, speed, kind; attributes t, step, foam_time}, atomically.
void write_snapshot(const std::string& path, const Snapshot& s);

}  // namespace compare
