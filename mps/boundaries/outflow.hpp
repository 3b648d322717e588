#pragma once
// The outflow section x_out. Fluid that crosses it is returned to the storage pool.
//
// Free outfall: nothing else. The flow leaves supercritical; fluid near the section has a cut
// kernel support, is found on the free surface (p = 0) and leaves like a jet over a brink.
//
// Tailwater h_t: buffer particles fill x_out < x <= x_out + B (B = open_boundary_width()) in
// columns DL apart up to h_t at the start (N = round(h_t / DL) particles each). Fluid that crosses
// x_out joins the buffer; buffer particles carry the hydrostatic pressure rho g (h_t - y) of the
// tailwater, move downstream and return to the pool at x_out + B. Their velocity is the arriving
// profile with its mean set to U = q / h_t, as OpenFOAM's outletPhaseMeanVelocity sets the
// zero-gradient velocity of the water at an outlet: with ubar(y) the mean u of the fluid in the B
// upstream of the section in rows DL high, and ubar its mean over that water (its phase mean),
//
//   ubar >= U:  u(y) = ubar(y) U / ubar
//   ubar <  U:  u(y) = (ubar / U) ubar(y) + (1 - ubar / U) (U + ubar)   (mean U; U at rest)
//
// and never below 0 (a buffer particle does not re-enter). At the target depth the buffer passes
// q; a level above h_t passes more, a level below less, so the depth settles at h_t, and a
// sheared profile (a submerged weir's surface jet) leaves without piling up against a buffer of
// uniform speed (which held the surface 6-10 mm above the water 2 cm upstream). The buffer is fed
// by the fluid that arrives, never by columns put down beside it (which would overlap the fluid
// at the section).
#include <optional>
#include <string>
#include <vector>

#include "mps/boundaries/storage_pool.hpp"
#include "mps/particles.hpp"
#include "mps/types.hpp"

namespace mps {

struct OutflowState {
  Real lead_x = 0;  // x of the most upstream buffer column drawn at the start (tailwater)
  long returned = 0;  // fluid particles that left through the section
};

class Outflow {
 public:
  Outflow(Real x_out, Real width, Real DL, Real q, bool tailwater, Real level, Real rho_g, int capacity, Real height);
  bool tailwater() const { return tailwater_; }
  Real pressure(Real y, Real ramp) const { return y < level_ ? ramp * rho_g_ * (level_ - y) : Real(0); }
  std::optional<std::string> fill(FluidParticles& f, StoragePool& pool);
  /// `ramp` (0..1) scales the buffer's velocity during the scene's start-up, as at the inflow.
  std::optional<std::string> step(FluidParticles& f, StoragePool& pool, Real dt, Real ramp = 1);
  /// The indices (ascending, before their removal) of the particles the last step() removed.
  const std::vector<int>& removed() const { return leaving_; }
  const OutflowState& state() const { return s_; }
  void set_state(const OutflowState& s) { s_ = s; }

 private:
  int column_count() const;
  Real velocity() const;
  void arriving_profile_(const FluidParticles& f);
  int row_of_(Real y) const;  // row_u_: ubar(y), rows DL high from the bed
  std::optional<std::string> draw_column_(FluidParticles& f, StoragePool& pool, Real x);
  bool room_for_column_() const;

  Real x_out_, width_, DL_, q_;
  bool tailwater_;
  Real level_, rho_g_;
  OutflowState s_;
  std::vector<int> leaving_;  // scratch: indices to remove this step (reserved)
  std::vector<Real> row_u_;   // scratch: sum, then mean, of u per row of the arriving water (sized once)
  std::vector<int> row_n_;
  Real mean_u_ = 0;           // ubar, the phase mean of the arriving water
};

}  // namespace mps
