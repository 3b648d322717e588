#pragma once
// One run's results, particle or VOF, from the files of the contract (docs/design.md) that both methods
// write: run.json, surface.csv (t, x, eta), sections.csv (t, x, y, alpha, u, v, p).
#include <optional>
#include <string>
#include <vector>

#include "mps/scene.hpp"

namespace compare {

using mps::Real;

struct RunInfo {
  std::string dir, method, scene, status, reason;
  std::string label;         // its name in pairs and columns: the method, or "truth" (compare --truth)
  Real resolution = 0;       // DL or cell size, m
  long size = 0;             // particles or cells
  std::string size_kind;     // "particles" or "cells"
  int workers = 1;           // threads (mps) or ranks (foam)
  Real wall_seconds = 0, time_reached = 0;
  std::optional<Real> steady_at;
};

/// Samples in time: value[k][i] at time t[k] and position i (a station x or a height y).
struct Series {
  std::vector<Real> t;
  std::vector<std::vector<Real>> value;
};

struct SurfaceSamples {
  std::vector<Real> x;  // stations
  Series eta;           // m above the bed datum y = 0
};

struct SectionSamples {
  Real x = 0;
  std::vector<Real> y;  // heights
  Series alpha, u, p;   // fluid fraction, horizontal velocity (m/s), gauge pressure (Pa)
};

struct RunResults {
  RunInfo info;
  SurfaceSamples surface;
  std::vector<SectionSamples> sections;  // in the scene's order
};

/// Reads `dir` and checks it against the scene: a completed (or stopped) run of this scene,
/// with every station and section the scene names. Errors name the file and what is missing.
RunResults read_run(const std::string& dir, const mps::Scene& scene);

}  // namespace compare
