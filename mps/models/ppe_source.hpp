#pragma once
// The source of the semi-implicit scheme's pressure Poisson equation (pressure_poisson.hpp),
//   <lap p^{n+1}>_i = s_i,
// from the predicted state (u*, x*, n*) of step 2-3:
//
//   number density (Koshizuka & Oka 1996, eq. 23):  s_i = -(rho0 / dt^2) (n*_i - n0) / n0
//   mixed (Tanaka & Masunaga 2010, JCP 229):        s_i =  (rho0 / dt) <div u*>_i
//                                                        - gamma (rho0 / dt^2) (n*_i - n0) / n0
//
// The first keeps the number density at n0 and only that; the second asks for a velocity field
// without divergence and pulls the density back to n0 with the small weight gamma (0.01-0.05 in
// the literature), which damps the pressure noise of the first.
#include "mps/types.hpp"

namespace mps {

struct PpeSourceNumberDensity {
  Real rho0, n0;
  Real operator()(Real n_star, Real /*div_u_star*/, Real dt) const { return -(rho0 / (dt * dt)) * (n_star - n0) / n0; }
};

struct PpeSourceMixed {
  Real rho0, n0, gamma;
  Real operator()(Real n_star, Real div_u_star, Real dt) const {
    return (rho0 / dt) * div_u_star - gamma * (rho0 / (dt * dt)) * (n_star - n0) / n0;
  }
};

}  // namespace mps
