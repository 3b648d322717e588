#pragma once
// Multirate explicit forces: each particle's viscous and turbulent acceleration held over several
// steps.
//
// The weakly compressible step is bounded by sound, dt = cfl DL / (c0 + u_max): at Mach 0.1 the
// fastest particle moves cfl Ma DL = 0.02 DL per step. The pressure changes on that acoustic
// scale; the viscous and SPS accelerations change on the flow's, DL / u_max. Particle i's are
// evaluated at x^n of one step, x_e,i, and held, a_slow,i^m = a_slow,i(x_e), over the following
// steps m (multiple time stepping: Tuckerman, Berne & Martyna 1992, with the slow force held rather
// than applied as an impulse) while
//
//   T_i^m + 2 s_m <= 2 hold DL,   T_i^m = sum_{k <= m} max_{j in N_i} |d_i^k - d_j^k|     (eq. 1)
//   sum_m dt_m    <= viscous_number DL^2 / (nu + nu_t,max)                            (eq. 2)
//
// with d^k = x^k - x^{k-1} the step's displacement (0 for the walls, which do not move), N_i the
// neighbours of i at step k, T_i the sums since x_e,i (the particle's travel relative to its
// neighbours) and s_m the coming step's move, the larger of the last step's fastest move and
// dt_m |u|_max (the bound the neighbour lists use). Eq. 1 bounds the change of every pair's
// separation, walls included, by 2 hold DL; a pair that joins the lists after x_e,i was beyond re
// before (the lists hold every pair within re), so its separation within re is counted from the
// edge of the support, where its weight is 0. Eq. 2 makes the held interval a stable explicit
// viscous step of its own. A particle that joins the flow (the inflow's buffer columns) is due at
// once; one that leaves takes its held acceleration with it. hold = 0 evaluates them every step,
// and so does the semi-implicit step, whose fastest particle moves cfl DL = 0.2 DL.
//
// The inner max is bounded at O(1) a particle: the neighbours of i lie in the 3 x 3 cells around
// its cell of the lists' build (neighbour_search.hpp), so with B the box of the d_j of those
// cells (and of 0 where i has wall neighbours), max_j |d_i - d_j| <= the distance from d_i to the
// farthest corner of B.
#include <algorithm>
#include <limits>
#include <vector>

#include "mps/neighbour_search.hpp"
#include "mps/particles.hpp"
#include "mps/types.hpp"

namespace mps {

/// The box of step displacements of the particles of some cells.
struct DisplacementBox {
  Real x0 = std::numeric_limits<Real>::infinity(), x1 = -std::numeric_limits<Real>::infinity();
  Real y0 = std::numeric_limits<Real>::infinity(), y1 = -std::numeric_limits<Real>::infinity();
  void add(Real dx, Real dy) {
    x0 = std::min(x0, dx), x1 = std::max(x1, dx);
    y0 = std::min(y0, dy), y1 = std::max(y1, dy);
  }
  void add(const DisplacementBox& b) {
    x0 = std::min(x0, b.x0), x1 = std::max(x1, b.x1);
    y0 = std::min(y0, b.y0), y1 = std::max(y1, b.y1);
  }
};

class ViscousHold {
 public:
  /// hold DL (m): eq. 1's bound is twice it; 0 evaluates every step.
  void reset(Real hold_distance, const CellGrid& grid, int capacity);

  /// Eq. 1 and eq. 2 for every fluid particle at x^n of a step of dt whose fastest particle moves
  /// `move`: accumulates each particle's travel (FluidParticles::held_travel) and held time
  /// (held_time) and returns the particles whose accelerations the step evaluates; x_last becomes
  /// x^n. The particles are in the lists' cell order (x_listed binned in `grid`); `walls` is the
  /// fluid -> wall list.
  const std::vector<int>& due(FluidParticles& f, const CellGrid& grid, const NeighbourList& walls, Real move, Real dt);

  /// The particles the last step evaluated (indices at its explicit forces).
  const std::vector<int>& last_due() const { return due_; }

  /// The due particles were evaluated; `viscous_limit` is eq. 2's right-hand side at that state.
  void evaluated(Real viscous_limit) { elapsed_limit = viscous_limit; }

  Real elapsed_limit = 0;  // eq. 2's right-hand side at the last evaluation (s)

 private:
  Real travel_limit_ = 0;  // 2 hold DL (m)
  std::vector<int> cell_, due_;
  std::vector<Real> dx_, dy_;
  std::vector<DisplacementBox> box_;  // per cell: its particles' d
  std::vector<Real> around_x0_, around_x1_, around_y0_, around_y1_;  // per cell: the box of its 3 x 3 cells' d
  std::vector<long> stamp_;  // box_[c] is this step's where stamp_[c] == step_
  std::vector<int> flag_;  // int, not a byte: a byte's store may alias every pointer the loop reads
  long step_ = 0;
};

/// A particle that carries no held acceleration (new, or a run's first step): due at once.
inline void clear_held(FluidParticles& f, int i) {
  f.x_last[i] = f.x[i];
  f.y_last[i] = f.y[i];
  f.held_travel[i] = 0;
  f.held_time[i] = std::numeric_limits<Real>::infinity();
}

/// Eq. 2's right-hand side from the viscous term's own limit viscous_number DL^2 / nu and the
/// largest eddy viscosity: 1 / (1 / limit + nu_t,max / (viscous_number DL^2)).
inline Real held_viscous_limit(Real laminar_limit, Real nu_t_max, Real viscous_number, Real DL) {
  const Real inverse = 1 / laminar_limit + nu_t_max / (viscous_number * DL * DL);
  return inverse > 0 ? 1 / inverse : std::numeric_limits<Real>::infinity();
}

}  // namespace mps
