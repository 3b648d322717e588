#pragma once
// Fixed-discharge inflow whose depth the flow decides (after the inflow buffer of Shakibaeinia &
// Jin 2010, sec. 3.4, with the depth fed back as in OpenFOAM's variableHeightFlowRate inlet).
//
// Buffer particles fill the zone x_in - B <= x < x_in (B = open_boundary_width(), a kernel
// support) in columns DL apart, from the bed up to the water level h found just inside the
// section, and all move downstream at
//
//   U = q / (N DL),   N = round(h / DL) particles per column,
//
// so that each column, N DL^2 of water, crosses x_in every DL / U: the delivered discharge is q
// whatever the depth. Their pressure is hydrostatic, p = rho g (h - y). A buffer particle that
// crosses x_in becomes fluid; a new column is drawn from the storage pool when the last one
// has moved DL (during the scene's start-up ramp the velocity rises with gravity, from rest);
// a fluid particle pushed back upstream of x_in rejoins the buffer (and the count
// of released particles, the delivered water, is net). The level h is the water area in a strip 2 DL wide, two buffer widths
// downstream of x_in (DL^2 per fluid particle), over that width, relaxed over
// `relaxation_time`: it follows the flow and is never imposed.
#include <optional>
#include <string>

#include "mps/boundaries/storage_pool.hpp"
#include "mps/particles.hpp"
#include "mps/types.hpp"

namespace mps {

struct InflowState {
  Real level = 0;   // h, m
  Real rear_x = 0;  // x of the last column drawn
  long released = 0;  // buffer particles that became fluid (each carries DL^2 of water)
};

class Inflow {
 public:
  Inflow(Real x_in, Real width, Real DL, Real q, Real initial_level, Real rho_g);
  Real level() const { return s_.level; }
  Real section_x() const { return x_in_; }
  Real velocity() const;
  /// Pressure of a buffer particle at height y; `ramp` is the gravity ramp's fraction (0..1).
  Real pressure(Real y, Real ramp) const { return y < s_.level ? ramp * rho_g_ * (s_.level - y) : Real(0); }
  /// Columns for the initial buffer (t = 0): appends them from the pool.
  std::optional<std::string> fill(FluidParticles& f, StoragePool& pool);
  /// Measures the level, moves the buffer, releases what crossed, draws new columns.
  /// `ramp` (0..1) scales the velocity during the start-up ramp (the scene's gravity ramp).
  std::optional<std::string> step(FluidParticles& f, StoragePool& pool, Real dt, Real ramp);
  const InflowState& state() const { return s_; }
  void set_state(const InflowState& s) { s_ = s; }

 private:
  int column_count() const;
  std::optional<std::string> draw_column_(FluidParticles& f, StoragePool& pool, Real x);

  Real x_in_, width_, DL_, q_, rho_g_;
  Real relaxation_time_ = 0.2;  // s
  InflowState s_;
};

}  // namespace mps
