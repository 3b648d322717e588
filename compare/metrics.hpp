#pragma once
// Agreement of a computed profile a_i with a reference b_i over the N points where both are
// numbers (docs/design.md, "metrics.json"):
//   RMSE   = sqrt( 1/N sum (a_i - b_i)^2 )
//   max    = max |a_i - b_i|
//   rel L2 = sqrt( sum (a_i - b_i)^2 / sum b_i^2 )
#include <span>

#include "mps/types.hpp"

namespace compare {

using mps::Real;

struct ErrorMetrics {
  Real rmse = 0, max_abs = 0, rel_l2 = 0;
  int n = 0;
};

ErrorMetrics error_metrics(std::span<const Real> a, std::span<const Real> b);

}  // namespace compare
