#pragma once
// Putting two methods' profiles on common points: piecewise-linear interpolation between
// samples (exact for a field linear between them), the common heights of a section and the
// water column both methods agree is wet.
#include <span>
#include <vector>

#include "mps/types.hpp"

namespace compare {

using mps::Real;

/// f(x) from samples (xs ascending, fs) by linear interpolation; NaN outside [xs.front(),
/// xs.back()] or where a bracketing sample is NaN.
Real interpolate_linear(std::span<const Real> xs, std::span<const Real> fs, Real x);

/// Heights y0 + k h, k = 0, 1, ..., within [lo, hi] (a section's common grid).
std::vector<Real> heights(Real lo, Real hi, Real h);

/// The sample spacing of an ascending grid (its median step).
Real spacing(std::span<const Real> xs);

}  // namespace compare
