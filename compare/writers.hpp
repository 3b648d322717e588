#pragma once
// compare's outputs (docs/design.md, "metrics.json"), each written atomically:
//   metrics.json   runs, windows, hydraulics, and per quantity and pair RMSE, max |error|,
//                  relative L2, points, window, units
//   surface.csv    x, bed, eta_<method>, eta_<method>_std (the averaged profiles)
//   sections.csv   x, y, u_<method>, u_<method>_std, p_<method>, p_<method>_std, p_hydrostatic_<method>
//   profiles.h5    the same arrays: /surface/..., /sections/x=<x>/...
//   snapshot.h5    the particles at the snapshot time (compare/snapshot.hpp), when there is one;
//                  metrics.json names its time and the VOF time directory beside it
#include <optional>
#include <string>

#include "compare/comparison.hpp"
#include "compare/snapshot.hpp"

namespace compare {

void write_outputs(const std::string& dir, const mps::Scene& scene, const Comparison& c,
                   const std::optional<Snapshot>& snapshot = std::nullopt);

}  // namespace compare
