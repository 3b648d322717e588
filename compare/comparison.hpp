#pragma once
// Both methods (either may be absent) on the scene's common sections, time-averaged over each
// run's steady window, and their agreement with each other, with the reference data and, for
// pressure, with hydrostatics:
//   surface   eta(x) at the scene's stations: the 0.5 crossing of the fluid fraction (each
//             method samples it so at run time: mps/observers/sections.hpp, foam_cases/collect.py)
//   u, p      on each section, on common heights every max(spacing of either method) from the
//             bed to the lower of the two averaged surfaces, where both averaged fluid fractions
//             are at least 0.5 (the water column both methods agree is wet)
//   hydrostatic   p_h(y) = rho g (eta(x) - y) with the method's own averaged surface
#include <optional>
#include <string>
#include <vector>

#include "compare/metrics.hpp"
#include "compare/run_results.hpp"
#include "compare/time_average.hpp"

namespace compare {

/// Points of the reference data: surface elevations the reference states.
struct ReferencePoint {
  std::string what;  // "upstream depth", ...
  Real x = 0, eta = 0;
};
struct Reference {
  std::string source, file, condition;
  std::vector<ReferencePoint> surface;
};

/// The reference file's `conditions[scene.sampling.reference_condition]`: its upstream depth at
/// the scene's upstream station, its tailwater (downstream) depth at the last station.
Reference read_reference(const std::string& path, const mps::Scene& scene);

struct SectionProfile {
  Real x = 0, bed = 0;
  Real eta = 0;                       // averaged surface at the section
  std::vector<Real> u, u_std, p, p_std, p_hydrostatic;  // on the comparison's heights
};

struct MethodProfiles {
  RunInfo info;
  Window window;
  std::vector<Real> eta, eta_std;  // at the comparison's stations
  std::vector<SectionProfile> sections;
  Real upstream_depth = 0, upstream_depth_std = 0, downstream_depth = 0;
};

struct MetricEntry {
  std::string quantity;  // "surface", "u at x = 0.04 m", ...
  std::string pair;      // "mps vs foam", "mps vs reference", "foam vs hydrostatic", ...
  std::string units;
  ErrorMetrics m;
};

struct Comparison {
  std::vector<Real> stations;                   // x, m
  std::vector<Real> station_bed;                // bed under each station, m
  std::vector<std::vector<Real>> heights;       // per section: common heights y, m
  std::vector<MethodProfiles> methods;          // mps first, then foam (those given)
  std::optional<Reference> reference;
  std::vector<MetricEntry> metrics;
};

Comparison compare_runs(const mps::Scene& scene, const std::vector<RunResults>& runs, const std::optional<Reference>& reference);

/// The bed under x: the weir crest on 0 <= x <= L, the channel bed elsewhere.
Real bed_at(const mps::Scene& scene, Real x);

}  // namespace compare
