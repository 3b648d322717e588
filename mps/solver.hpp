#pragma once
// The MPS time step (Shakibaeinia & Jin 2010; Xiao & Jin 2016), reading like the algorithm:
//
//   1. neighbour lists at x^n: Verlet lists of radius re + skin, kept while no two particles have
//      moved the skin relative to one another since they were built, else rebuilt from a
//      cell-linked list with the particles reordered by cell
//   2. explicit forces: viscosity + turbulence + g -> u*, x* (the first two evaluated at x^n, or
//      held from an earlier step, particle by particle: models/viscous_hold.hpp)
//   3. number density n* -> free surface (n* <= beta n0) -> p by the pressure scheme (schemes/:
//      an equation of state, or a pressure Poisson equation)
//   4. the scheme's pressure gradient                -> u^{n+1}, x^{n+1}
//   4b. particle collisions and start-up settling
//   4c. particle shifting (models/shifting_skillen2013.hpp; none by default)
//   5. open boundaries: inflow buffer moved and released, outflow to the storage pool
//   6. time-step control and health checks
//
// Each model is the scene's choice from its family (models/builtin.hpp); n0 and lambda come from
// the full lattice for the scene's re and DL (lattice.hpp).
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "mps/boundaries/inflow.hpp"
#include "mps/boundaries/outflow.hpp"
#include "mps/boundaries/storage_pool.hpp"
#include "mps/geometry.hpp"
#include "mps/health.hpp"
#include "mps/lattice.hpp"
#include "mps/neighbour_search.hpp"
#include "mps/models/builtin.hpp"
#include "mps/models/viscous_hold.hpp"
#include "mps/operators/pairs.hpp"
#include "mps/operators/weight_function.hpp"
#include "mps/particles.hpp"
#include "mps/phase_times.hpp"
#include "mps/scene.hpp"
#include "mps/step_context.hpp"

namespace mps {

/// What the run has done since it (or its restart) began: for run.json and the campaigns.
struct StepStatistics {
  Real dt_min = 0, dt_max = 0;     // the time steps taken
};

/// What a checkpoint holds beyond the particle arrays.
struct Clock {
  Real t = 0;
  Real dt = 0;
  long step = 0;
};

class Solver {
 public:
  /// The models are the scene's choices from builtin_models(), or from `models`.
  Solver(const Scene& scene, InitialParticles particles);
  Solver(const Scene& scene, InitialParticles particles, const Models& models);

  /// Advances one time step; returns a failure when a health check fails (the state is then the
  /// failed one and must not be written as a good snapshot).
  std::optional<HealthFailure> step();

  const Scene& scene() const { return scene_; }
  const FluidParticles& fluid() const { return fluid_; }
  const WallParticles& wall() const { return wall_; }
  FluidParticles& fluid_state() { return fluid_; }  // for restart
  WallParticles& wall_state() { return wall_; }
  const Clock& clock() const { return clock_; }
  void set_clock(const Clock& c) { clock_ = c; }
  const LatticeConstants& lattice() const { return lattice_; }
  Real re() const { return re_; }
  Real max_speed() const;
  const StepStatistics& statistics() const { return stats_; }
  /// The pressure scheme's own record for run.json (the Poisson solves).
  void record_scheme(nlohmann::ordered_json& run) const { scheme_->record(run); }
  /// Wall time per phase of the steps so far; the run loop charges its observers and output here.
  PhaseTimes& phase_times() { return phase_times_; }
  const PhaseTimes& phase_times() const { return phase_times_; }
  /// Recomputes n, p of fluid and walls at the current positions (after a restart load or at t = 0).
  void refresh_diagnostics();
  /// The neighbour lists a checkpoint continues with: rebuilt at fluid().x_listed (when the
  /// lists held at the checkpoint) or at x, and the step displacement their next test reads.
  bool lists_held() const { return lists_current_ && listed_layout_ == fluid_.layout_changes; }
  Real step_displacement() const { return max_step_displacement_; }
  void resume_lists(bool at_listed, Real step_displacement) {
    lists_current_ = false;
    resume_at_listed_ = at_listed;
    max_step_displacement_ = step_displacement;
  }
  long list_builds() const { return list_builds_; }  // by the steps since the solver was made
  /// The hold of the viscous and turbulent accelerations (models/viscous_hold.hpp): their eq. 2
  /// limit; the particles carry the held accelerations, stress and travel, and a checkpoint both.
  Real viscous_hold_limit() const { return hold_.elapsed_limit; }
  void resume_viscous_hold(Real elapsed_limit) { hold_.elapsed_limit = elapsed_limit; }
  bool holds_explicit_forces() const { return scene_.mps.viscous_hold_over_DL > 0; }
  /// The particles whose accelerations the last step evaluated (the others held theirs).
  const std::vector<int>& explicit_forces_evaluated() const { return hold_.last_due(); }
  /// Particle evaluations of the viscous and turbulent accelerations by the steps so far.
  long explicit_force_evaluations() const { return force_evaluations_; }
  const NeighbourList& fluid_neighbours() const { return ff_; }       // fluid -> fluid
  const NeighbourList& fluid_wall_neighbours() const { return fw_; }  // fluid -> wall
  /// Entries of the fluid particles' lists (fluid and wall neighbours within re plus the skin)
  /// per fluid particle: the pairs each sweep of a step reads.
  double list_entries_per_particle() const {
    long entries = 0;
    for (int i = 0; i < fluid_.size(); ++i) entries += ff_.count[i] + (fw_.count.empty() ? 0 : fw_.count[i]);
    return fluid_.size() > 0 ? double(entries) / fluid_.size() : 0.0;
  }

  // open boundaries (a channel scene): the storage pool, the inflow and the outflow
  bool open() const { return inflow_.has_value(); }
  const StoragePool& pool() const { return pool_; }
  StoragePool& pool_state() { return pool_; }
  int total_particles() const { return total_particles_; }  // active fluid + buffers + stored
  /// A restart's total: the checkpoint's active + stored, which the run conserves from then on
  /// (no more than this solver was built for: its buffers are reserved for that many).
  void restore_total_particles(int n) { total_particles_ = n; }
  const Inflow* inflow() const { return inflow_ ? &*inflow_ : nullptr; }
  const Outflow* outflow() const { return outflow_ ? &*outflow_ : nullptr; }
  Inflow* inflow_state() { return inflow_ ? &*inflow_ : nullptr; }
  Outflow* outflow_state() { return outflow_ ? &*outflow_ : nullptr; }

 private:
  void find_neighbours_(bool at_listed);
  void erase_from_lists_(const std::vector<int>& erased, int before);
  bool lists_hold_();
  Real listed_displacement_() const;  // max(|c|, max |x - x_listed - c|) over the fluid
  /// The displacement d = x - x_listed about the common shift c: |d_i - c|^2, c the centre of the
  /// box whose maxima {d_x, -d_x, d_y, -d_y} are m[0..3], and max |d - c| from the largest
  /// |d_i - c|^2 (the walls' d = 0 among them).
  Real listed_offset2_(int i) const {
    const Real dx = fluid_.x[i] - fluid_.x_listed[i] - listed_centre_.x, dy = fluid_.y[i] - fluid_.y_listed[i] - listed_centre_.y;
    return dx * dx + dy * dy;
  }
  static Vec2 box_centre_(const Real* m) { return {0.5 * (m[0] - m[1]), 0.5 * (m[2] - m[3])}; }
  Real listed_distance_(Real offset2_max) const {
    const Vec2 c = listed_centre_;
    return std::sqrt(std::max(offset2_max, c.x * c.x + c.y * c.y));
  }
  StepContext context_();
  template <class W> void weigh_pairs_(const W& w, int i);
  void explicit_forces_(StepContext& c, Real dt);
  void evaluate_explicit_forces_(StepContext& c, const std::vector<int>& due);  // a_visc + a_turb at x^n into ax_explicit, ay_explicit
  void number_density_(StepContext& c);
  void pressure_gradient_(StepContext& c, Real dt);
  void settle_(Real dt);
  void shift_(StepContext& c);
  Real step_move_(Real dt) const;
  void open_boundaries_(Real dt);
  void step_();
  std::optional<HealthFailure> health_() const;
  Real next_dt_() const;
  Real stable_dt_() const;  // the adaptive limit of step 6
  Real ramp_at_(Real t) const;  // the start-up ramp's fraction, 0..1 (scene.gravity_ramp_time)
  Vec2 gravity_at_(Real t) const;
  void bin_walls_(int capacity);

  const Scene& scene_;
  WeightFunction weight_;
  Real re_, skin_;
  LatticeConstants lattice_;
  FluidParticles fluid_;
  WallParticles wall_;
  CellGrid fluid_grid_, wall_grid_;
  NeighbourList ff_, fw_, wf_;  // fluid->fluid, fluid->wall, wall->fluid
  NeighbourList ww_;            // wall->wall (fixed): the semi-implicit scheme's wall rows
  // w_ij, w_ij/r^2 of ff_ and fw_ at one stage's positions: x^n in the explicit forces (with SPS,
  // whose three sums share them), then x* from the number density to the pressure gradient
  PairWeights ff_weights_, fw_weights_;
  // the models the scene chose (models/builtin.hpp)
  std::unique_ptr<PressureScheme> scheme_;
  std::unique_ptr<Viscosity> viscosity_;
  std::unique_ptr<Turbulence> turbulence_;
  std::unique_ptr<Collision> collision_;
  std::unique_ptr<Shifting> shifting_;
  StepStatistics stats_;
  PhaseTimes phase_times_;
  Clock clock_;
  Real max_step_displacement_ = 0, max_accel_ = 0;
  // the hold of the viscous and turbulent accelerations
  ViscousHold hold_;
  long force_evaluations_ = 0;
  Real near_distance_ = 0;  // the number density's rows flag the pairs within it at x*
  // the neighbour lists: built at x_listed, for the particle set of layout_changes = listed_layout_
  bool lists_current_ = false, resume_at_listed_ = false;
  long listed_layout_ = -1, list_builds_ = 0;
  std::vector<int> kept_, new_index_;  // erase_from_lists_: old index of each kept particle, new of each old
  NeighbourList list_scratch_;
  Real speed_n_ = 0;  // |u|_max at x^n, from lists_hold_'s pass
  Vec2 listed_centre_{0, 0};          // c: the centre of the box of x - x_listed at x^n (with 0, the walls')
  Real max_listed_displacement_ = 0;  // the largest listed_displacement_() at x* and x^{n+1} of this step
  // reorder scratch (reused every step), one per element type
  std::vector<Real> scratch_r_;
  std::vector<std::int32_t> scratch_i_;
  std::vector<std::uint8_t> scratch_u8_;
  std::vector<Real>& scratch_(const std::vector<Real>&) { return scratch_r_; }
  std::vector<std::int32_t>& scratch_(const std::vector<std::int32_t>&) { return scratch_i_; }
  std::vector<std::uint8_t>& scratch_(const std::vector<std::uint8_t>&) { return scratch_u8_; }
  /// The arrays put in the grid's cell order (neighbour_search.hpp, apply_order).
  template <class... A>
  void reorder_(const std::vector<int>& order, A&... a) {
    (apply_order(a, order, scratch_(a)), ...);
  }
  StoragePool pool_;
  std::optional<Inflow> inflow_;
  std::optional<Outflow> outflow_;
  int total_particles_ = 0;
  std::optional<std::string> boundary_failure_;
};

}  // namespace mps
