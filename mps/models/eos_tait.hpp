#pragma once
// Tait equation of state of weakly compressible MPS (Shakibaeinia & Jin 2010, eq. 12), with the
// particle number density standing for the density, rho / rho0 = n / n0:
//
//   p = rho0 c0^2 / gamma [ (n/n0)^gamma - 1 ]
//
// Tension is not sustained: negative values are clipped to zero when `clip_negative` is set.
#include <cmath>

#include "mps/models/families.hpp"
#include "mps/types.hpp"

namespace mps {

struct TaitEos {
  Real rho0, c0, gamma, n0;
  bool clip_negative = true;
  Real operator()(Real n) const {
    const Real p = rho0 * c0 * c0 / gamma * (power(n / n0) - 1);
    return clip_negative && p < 0 ? Real(0) : p;
  }
  /// x^gamma; a whole gamma (7, the usual) by binary powering, without pow's cost.
  Real power(Real x) const {
    const int k = static_cast<int>(gamma);
    if (k != gamma || k < 1 || k > 16) return std::pow(x, gamma);
    Real r = 1;
    for (int e = k; e > 0; e >>= 1, x *= x)
      if (e & 1) r *= x;
    return r;
  }
};

/// The equation of state "tait".
class TaitEquationOfState final : public EquationOfState {
 public:
  explicit TaitEquationOfState(const TaitEos& eos) : eos_(eos) {}
  Real pressure(Real n) const override { return eos_(n); }

 private:
  TaitEos eos_;
};

}  // namespace mps
