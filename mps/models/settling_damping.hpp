#pragma once
// Settling of an initial state (a scene's choice, for still-water or pre-filled starts): a linear
// drag a = -u / tau applied until t_end, integrated exactly over a step,
//
//   u <- u exp(-dt / tau)            for t < t_end
//
// which takes out the start-up transient (the gravity ramp's compression, which nothing else
// damps in water of nu = 1e-6). After t_end the flow evolves undamped: what is measured then is
// the scheme's own equilibrium (on a square start lattice there is none at rest: lattice.hpp).
#include <cmath>

#include "mps/types.hpp"

namespace mps {

struct SettlingDamping {
  Real until;  // s
  Real tau;    // s
  Real factor(Real t, Real dt) const { return t < until ? std::exp(-dt / tau) : Real(1); }
};

}  // namespace mps
