#pragma once
// Kernel-smoothed fluid fraction and the free surface as its 0.5 crossing (the definition a VOF
// alpha.water = 0.5 surface uses):
//
//   F(P) = sum_{fluid j} w(|r_j - P|) / ( n_lattice(P) - sum_{wall j} w(|r_j - P|) )
//
// n_lattice(P) is the sum of w over the full start lattice (lattice.hpp) around P: the
// value a point inside still water sees. Wall and ghost particles sit on that lattice, so near a
// wall the denominator is the part of the support that fluid can occupy, and F is about 1 in
// water beside a wall, 0 in air and 1/2 at the surface.
#include <vector>

#include "mps/lattice.hpp"
#include "mps/neighbour_search.hpp"
#include "mps/operators/weight_function.hpp"
#include "mps/particles.hpp"

namespace mps {

class FluidFraction {
 public:
  FluidFraction(const FluidParticles& fluid, const WallParticles& wall, const StartLattice& lattice, Real re);
  Real at(Vec2 P) const;
  /// The 0.5 crossing of F on the segment from `wet` (inside the water) to `dry`, found from the
  /// dry end inwards (the outermost crossing), sampled every DL/4; `dry` itself if F >= 0.5 there
  /// and `wet` if F never reaches 0.5.
  Vec2 surface_on_segment(Vec2 wet, Vec2 dry) const;

 private:
  Real lattice_sum_(Vec2 P) const;
  Real kernel_sum_(const CellGrid& grid, const Real* x, const Real* y, Vec2 P) const;
  const FluidParticles& fluid_;
  const WallParticles& wall_;
  StartLattice lattice_;
  CubicSpiky w_;
  CellGrid fluid_grid_, wall_grid_;  // cells of side re over each set (indices via order())
};

}  // namespace mps
