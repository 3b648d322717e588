#include "mps/solver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "mps/boundaries/free_surface.hpp"
#include "mps/geometry.hpp"
#include "mps/loop.hpp"
#include "mps/models/settling_damping.hpp"
#include "mps/operators/number_density.hpp"

namespace mps {
namespace {

Box grid_bounds(const Scene& s) {
  Box b = s.particle_domain;
  const Real margin = (s.ghost_layers() + 2) * s.mps.DL;
  b.min.x -= margin; b.min.y -= margin; b.max.x += margin; b.max.y += margin;
  return b;
}

}  // namespace

Solver::Solver(const Scene& scene, InitialParticles particles) : Solver(scene, std::move(particles), builtin_models()) {}

Solver::Solver(const Scene& scene, InitialParticles particles, const Models& models)
    : scene_(scene), weight_(*make_weight_function(scene.mps.weight_function, scene.re())), re_(scene.re()),
      skin_(scene.mps.skin_over_DL * scene.mps.DL), fluid_(std::move(particles.fluid)), wall_(std::move(particles.wall)) {
  std::visit([&](const auto& w) { lattice_ = lattice_constants(w, scene.start_lattice()); }, weight_);
  const Real radius = re_ + skin_;
  // room for the lattice neighbours plus 32: n/n0 = 1.3 (the health bound) packs about 1.3 times as many
  const int capacity = lattice_neighbour_count(radius, scene.mps.DL) + 32;
  fluid_grid_.reset(grid_bounds(scene), radius);
  wall_grid_.reset(grid_bounds(scene), radius);
  bin_walls_(capacity);
  // Open boundaries: a fixed total of particles, the pool holding those not in the flow.
  total_particles_ = fluid_.size() + (scene.inflow ? scene.mps.storage_particles : 0);
  const ModelSetup setup{scene, weight_, lattice_, total_particles_, wall_.size(), models};
  scheme_ = models.pressure_scheme.make(scene.mps.scheme, setup);
  viscosity_ = models.viscosity.make(scene.mps.viscosity, setup);
  turbulence_ = models.turbulence.make(scene.mps.turbulence.model, setup);
  collision_ = models.collision.make(scene.mps.collision.model, setup);
  shifting_ = models.shifting.make(scene.mps.shifting.model, setup);
  if (turbulence_->keeps_stress()) {  // before the reserve below: the stress arrays grow with the rest
    fluid_.sps = true;
    for (auto* a : {&fluid_.nu_t, &fluid_.tau_xx, &fluid_.tau_xy, &fluid_.tau_yy}) a->assign(fluid_.size(), 0);
  }
  if (scene.inflow) {
    std::int32_t next_id = 0;
    for (const auto id : fluid_.id) next_id = std::max(next_id, id + 1);
    for (const auto id : wall_.id) next_id = std::max(next_id, id + 1);
    pool_ = StoragePool(next_id, scene.mps.storage_particles, total_particles_);
    fluid_.reserve(total_particles_);
    scratch_r_.reserve(total_particles_);
    scratch_i_.reserve(total_particles_);
    scratch_u8_.reserve(total_particles_);
    kept_.reserve(total_particles_);
    new_index_.reserve(total_particles_);
    const Real B = scene.open_boundary_width(), rho_g = scene.fluid.density * std::hypot(scene.gravity.x, scene.gravity.y);
    // The open sections on the lattice mid-lines beside the first and last fluid columns
    // (geometry.hpp, lattice_box), so the buffer columns continue the fluid lattice DL apart.
    const Box reach = open_sections(scene);
    inflow_.emplace(reach.min.x, B, scene.mps.DL, scene.q(), scene.inflow->initial_depth, rho_g);
    outflow_.emplace(reach.max.x, B, scene.mps.DL, scene.q(), scene.outflow->tailwater, scene.outflow->depth, rho_g, total_particles_,
                     scene.channel ? scene.channel->height : scene.domain.max.y);
    auto e = inflow_->fill(fluid_, pool_);
    if (!e) e = outflow_->fill(fluid_, pool_);
    if (e) throw SceneError(scene.file, "mps.storage_particles", "enough particles to fill the open boundaries' buffers (" + *e + ")");
  }
  ff_.reset(total_particles_, capacity);
  fw_.reset(total_particles_, capacity);
  ff_weights_.reset(ff_);
  fw_weights_.reset(fw_);
  wf_.reset(wall_.size(), capacity);
  refresh_diagnostics();
  max_accel_ = std::hypot(scene.gravity.x, scene.gravity.y);
  hold_.reset(scene.mps.viscous_hold_over_DL * scene.mps.DL, fluid_grid_, total_particles_);
  for (int i = 0; i < fluid_.size(); ++i) clear_held(fluid_, i);
  // pairs within alpha DL + 0.05 DL at x* are the collision model's candidates (PairWeights::near)
  if (scene.mps.collision.model != "none") near_distance_ = (scene.mps.collision.distance_over_DL + 0.05) * scene.mps.DL;
  clock_.dt = next_dt_();
}

// Walls do not move: bin them once, keep them in cell order, and sum the wall-wall part of their
// number density, fixed for the run.
void Solver::bin_walls_(int capacity) {
  const int nw = wall_.size();
  if (nw == 0) return;
  wall_grid_.bin(wall_.x.data(), wall_.y.data(), nw);
  const std::vector<int> order = wall_grid_.order();
  std::vector<int> new_index(nw);
  for (int k = 0; k < nw; ++k) new_index[order[k]] = k;
  reorder_(order, wall_.x, wall_.y, wall_.id, wall_.kind, wall_.is_wall, wall_.wall_of);
  for (auto& k : wall_.wall_of) k = new_index[k];
  ww_.reset(nw, capacity);
  find_neighbours(wall_grid_, wall_.x.data(), wall_.y.data(), wall_.x.data(), wall_.y.data(), nw, nullptr, re_, true, ww_);
  std::visit([&](const auto& w) {
    for_each_particle(nw, [&](int i) {
      wall_.n_static[i] = number_density_sum(w, wall_.x[i], wall_.y[i], wall_.x.data(), wall_.y.data(), ww_.of(i));
    });
  }, weight_);
}

StepContext Solver::context_() {
  return {scene_, lattice_, weight_, fluid_, wall_, ff_, fw_, wf_, ww_, ff_weights_, fw_weights_,
          inflow_ ? &*inflow_ : nullptr, outflow_ ? &*outflow_ : nullptr, clock_.t, ramp_at_(clock_.t), gravity_at_(clock_.t)};
}

Real Solver::ramp_at_(Real t) const {
  const Real T = scene_.gravity_ramp_time;
  if (T <= 0 || t >= T) return 1;
  return 0.5 * (1 - std::cos(M_PI * t / T));  // smooth start, no acoustic shock
}

Vec2 Solver::gravity_at_(Real t) const { return ramp_at_(t) * scene_.gravity; }

Real Solver::max_speed() const {
  return std::sqrt(max_over_particles(fluid_.size(), [&](int i) { return fluid_.u[i] * fluid_.u[i] + fluid_.v[i] * fluid_.v[i]; }));
}

// 1. Verlet lists (Verlet 1967) at x_listed: the pairs within re + skin. Built from the cell-linked
//    list (bin the fluid, reorder it by cell), at x^n or, continuing a checkpoint, where the lists
//    it held were built (the same lists, so the run continues bit for bit).
void Solver::find_neighbours_(bool at_listed) {
  FluidParticles& f = fluid_;
  const int nf = f.size();
  if (!at_listed) {
    f.x_listed.assign(f.x.begin(), f.x.end());
    f.y_listed.assign(f.y.begin(), f.y.end());
  }
  listed_centre_ = {0, 0};
  fluid_grid_.bin(f.x_listed.data(), f.y_listed.data(), nf);
  const auto& order = fluid_grid_.order();
  reorder_(order, f.x, f.y, f.x_listed, f.y_listed, f.u, f.v, f.p, f.n, f.id, f.free_surface, f.role, f.ax_explicit, f.ay_explicit, f.x_last,
           f.y_last, f.held_travel, f.held_time);
  if (f.sps) reorder_(order, f.nu_t, f.tau_xx, f.tau_xy, f.tau_yy);  // the held stress: the due particles' neighbours'
  const Real radius = re_ + skin_;
  const Real *xl = f.x_listed.data(), *yl = f.y_listed.data();
  find_neighbours(fluid_grid_, xl, yl, xl, yl, nf, nullptr, radius, true, ff_);
  if (wall_.size() > 0) {
    find_neighbours(wall_grid_, wall_.x.data(), wall_.y.data(), xl, yl, nf, nullptr, radius, false, fw_);
    find_neighbours(fluid_grid_, xl, yl, wall_.x.data(), wall_.y.data(), wall_.size(), wall_.is_wall.data(), radius, false, wf_);
  }
  lists_current_ = true;
  listed_layout_ = f.layout_changes;
}

// A pair left out of the lists was re + skin apart at x_listed; with d = x - x_listed it stays
// beyond re while |d_i - d_j| < skin. For any c, |d_i - d_j| <= 2 max_k |d_k - c|, the walls'
// d = 0 among the d_k; c is the centre of the box of the d (with 0), so a flow that moves as a
// whole moves none of its pairs. The lists hold for this step if max |d - c| is under skin/2 at
// x^n with room for the step's move to x* and x^{n+1}: twice the larger of the last step's move and
// dt |u|_max. It is measured at x* and x^{n+1} (max_listed_displacement_, a health check).
bool Solver::lists_hold_() {
  const FluidParticles& f = fluid_;
  const auto m = max_over_particles_each<5>(f.size(), [&](int i) {
    const Real dx = f.x[i] - f.x_listed[i], dy = f.y[i] - f.y_listed[i];
    return std::array<Real, 5>{dx, -dx, dy, -dy, f.u[i] * f.u[i] + f.v[i] * f.v[i]};
  });
  speed_n_ = std::sqrt(m[4]);
  if (!lists_held()) return false;
  listed_centre_ = box_centre_(&m[0]);
  const Real d = max_over_particles(f.size(), [&](int i) { return listed_offset2_(i); });
  return listed_distance_(d) + 2 * step_move_(clock_.dt) < 0.5 * skin_;
}

// The bound on this step's move of a particle: the larger of the last step's travel and dt |u|_max,
// and the shift's part of that (at most zeta times the travel).
Real Solver::step_move_(Real dt) const {
  return (1 + shifting_->most_over_travel()) * std::max(max_step_displacement_, dt * speed_n_);
}

// The pair weights of fluid particle i's fluid and wall neighbours at the current positions.
template <class W>
void Solver::weigh_pairs_(const W& w, int i) {
  const FluidParticles& f = fluid_;
  ff_weights_.compute_row(w, ff_, i, f.x[i], f.y[i], f.x.data(), f.y.data());
  if (wall_.size() > 0) fw_weights_.compute_row(w, fw_, i, f.x[i], f.y[i], wall_.x.data(), wall_.y.data());
}

// 2. Explicit forces at x^n: a = a_visc + a_turb + g, then u* = u^n + dt a, x* = x^n + dt u*. The
//    viscous and turbulent part of each particle is evaluated when models/viscous_hold.hpp says it
//    is due, else held from the step that evaluated it (FluidParticles::ax_explicit, ay_explicit).
//    The pair weights at x^n of a due particle's rows are computed in the turbulence model's pass
//    (its stress) or, without one, in the forces' pass, where a model reads them.
void Solver::explicit_forces_(StepContext& c, Real dt) {
  FluidParticles& f = fluid_;
  const Vec2 g = c.g;
  const std::vector<int>& due = hold_.due(f, fluid_grid_, fw_, step_move_(dt), dt);
  if (!due.empty()) evaluate_explicit_forces_(c, due);
  const auto m = max_over_particles_each<2>(f.size(), [&](int i) {
    if (!f.role[i]) {  // buffer particles: moved by their boundary (step 5)
      f.u[i] += dt * (f.ax_explicit[i] + g.x);
      f.v[i] += dt * (f.ay_explicit[i] + g.y);
      f.x[i] += dt * f.u[i];
      f.y[i] += dt * f.v[i];
    }
    return std::array<Real, 2>{f.role[i] ? Real(0) : f.u[i] * f.u[i] + f.v[i] * f.v[i], listed_offset2_(i)};
  });
  max_step_displacement_ = dt * std::sqrt(m[0]);
  max_listed_displacement_ = listed_distance_(m[1]);
}

// The due particles' accelerations; the others' stress (with SPS) is held where they were evaluated.
void Solver::evaluate_explicit_forces_(StepContext& c, const std::vector<int>& due) {
  FluidParticles& f = fluid_;
  const bool stress = turbulence_->keeps_stress();
  const bool weigh = viscosity_->reads_pairs() && !stress;
  const int n = static_cast<int>(due.size());
  ff_weights_.set_near_distance(0);
  fw_weights_.set_near_distance(0);
  std::visit([&](const auto& w) {
    if (stress)
      for_each_particle(n, [&](int k) {
        weigh_pairs_(w, due[k]);
        turbulence_->prepare(c, due[k]);
      });
    for_each_particle(n, [&](int k) {
      const int i = due[k];
      if (weigh) weigh_pairs_(w, i);
      Vec2 a = turbulence_->acceleration(c, i);
      a += viscosity_->acceleration(c, i);
      f.ax_explicit[i] = a.x;
      f.ay_explicit[i] = a.y;
    });
  }, weight_);
  const Real DL = scene_.mps.DL;
  const Real nu_t_max = stress ? max_over_particles(f.size(), [&](int i) { return f.nu_t[i]; }) : Real(0);
  hold_.evaluated(held_viscous_limit(viscosity_->time_step_limit(DL), nu_t_max, scene_.mps.viscous_number, DL));
  force_evaluations_ += n;
}

Real Solver::listed_displacement_() const {
  return listed_distance_(max_over_particles(fluid_.size(), [&](int i) { return listed_offset2_(i); }));
}

// 3. Number density at x*: fluid from fluid and walls; walls from fluid plus their static part;
//    then the free surface, n* <= beta n0, of fluid and wall particles. The pair weights at x*
//    are computed here and read again up to the pressure gradient.
void Solver::number_density_(StepContext& c) {
  FluidParticles& f = fluid_;
  const bool walls = c.walls();
  const Real n0 = lattice_.n0, beta = scene_.mps.beta;
  ff_weights_.set_near_distance(near_distance_);  // the collision model's candidates at x*
  fw_weights_.set_near_distance(near_distance_);
  std::visit([&](const auto& w) {
    for_each_particle(f.size(), [&](int i) {
      weigh_pairs_(w, i);
      Real n = number_density(c.fluid_pairs(i));
      if (walls) n += number_density(c.wall_pairs(i));
      f.n[i] = n;
      f.free_surface[i] = on_free_surface(n, beta, n0);
    });
    for_each_particle(wall_.size(), [&](int k) {
      if (!wall_.is_wall[k]) {
        wall_.n[k] = wall_.n_static[k];
        return;
      }
      wall_.n[k] = wall_.n_static[k] + number_density_sum(w, wall_.x[k], wall_.y[k], f.x.data(), f.y.data(), wf_.of(k));
      wall_.free_surface[k] = on_free_surface(wall_.n[k], beta, n0);
    });
  }, weight_);
}

// 4. The scheme's pressure gradient at x*: u^{n+1} = u* - dt/rho0 grad p, x^{n+1} = x^n + dt u^{n+1}.
void Solver::pressure_gradient_(StepContext& c, Real dt) {
  FluidParticles& f = fluid_;
  scheme_->pressure_gradient(c);
  const auto m = max_over_particles_each<2>(f.size(), [&](int i) {
    Real a2 = 0;
    if (!f.role[i]) {
      f.u[i] += dt * f.ax_pressure[i];
      f.v[i] += dt * f.ay_pressure[i];
      f.x[i] += dt * dt * f.ax_pressure[i];
      f.y[i] += dt * dt * f.ay_pressure[i];
      const Real ax = f.ax_explicit[i] + c.g.x + f.ax_pressure[i], ay = f.ay_explicit[i] + c.g.y + f.ay_pressure[i];
      a2 = ax * ax + ay * ay;
    }
    return std::array<Real, 2>{a2, listed_offset2_(i)};
  });
  max_accel_ = std::sqrt(m[0]);
  max_listed_displacement_ = std::max(max_listed_displacement_, listed_distance_(m[1]));
}

// 4c. The shifting model moves the particles at x^{n+1}; the health check measures the lists there.
void Solver::shift_(StepContext& c) {
  const Real moved = shifting_->apply(c);
  if (moved == 0) return;
  max_listed_displacement_ = std::max(max_listed_displacement_, listed_displacement_());
}

// Settling drag of the scene's start-up phase.
void Solver::settle_(Real dt) {
  const Real factor = SettlingDamping{scene_.settling.until, scene_.settling.damping_time}.factor(clock_.t, dt);
  if (factor == 1) return;
  for_each_particle(fluid_.size(), [&](int i) {
    if (fluid_.role[i]) return;
    fluid_.u[i] *= factor;
    fluid_.v[i] *= factor;
  });
}

// 5. Open boundaries: the inflow buffer moves and releases, the outflow returns to the pool.
//    From rest their velocities rise with the gravity ramp; a uniform start has them at full speed.
void Solver::open_boundaries_(Real dt) {
  const Real ramp = scene_.inflow->uniform_start ? Real(1) : ramp_at_(clock_.t);
  const bool held = lists_held();
  const int entering = fluid_.size();
  if (auto e = inflow_->step(fluid_, pool_, dt, ramp)) boundary_failure_ = e;
  for (int i = entering; i < fluid_.size(); ++i) clear_held(fluid_, i);  // appended: due at the next step
  const bool appended = fluid_.layout_changes != listed_layout_;
  const int before = fluid_.size();
  if (auto e = outflow_->step(fluid_, pool_, dt, ramp)) boundary_failure_ = e;
  if (held && !appended && fluid_.size() < before) erase_from_lists_(outflow_->removed(), before);
}

// The particles the outfall removed leave the neighbour lists; the rest keep their order, so the
// lists stay those a build at x_listed would make (a checkpoint's rebuild gives the same bits).
// An appended particle is not in them: the next step builds them anew.
void Solver::erase_from_lists_(const std::vector<int>& erased, int before) {
  new_index_.resize(before);
  kept_.clear();
  for (int j = 0, e = 0, k = 0; j < before; ++j) {
    const bool gone = e < static_cast<int>(erased.size()) && erased[e] == j;
    new_index_[j] = gone ? -1 : k++;
    if (gone) ++e;
    else kept_.push_back(j);
  }
  erase_from_lists(ff_, &kept_, new_index_.data(), list_scratch_);
  if (wall_.size() > 0) {
    erase_from_lists(fw_, &kept_, nullptr, list_scratch_);
    erase_from_lists(wf_, nullptr, new_index_.data(), list_scratch_);
  }
  listed_layout_ = fluid_.layout_changes;
}

// 6. dt = min( cfl DL / courant speed (the scheme's: c0 + u_max, or u_max), the viscosity's limit,
// force sqrt(DL/max(|a|_max, |g|)), the scheme's own limit ), or the scene's fixed dt (checked
// against that limit in step()).
Real Solver::next_dt_() const {
  return scene_.mps.fixed_dt ? *scene_.mps.fixed_dt : stable_dt_();
}

Real Solver::stable_dt_() const {
  const auto& m = scene_.mps;
  const Real DL = m.DL;
  const Real speed = scheme_->courant_speed(max_speed());
  Real dt = speed > 0 ? m.cfl * DL / speed : std::numeric_limits<Real>::infinity();
  dt = std::min(dt, viscosity_->time_step_limit(DL));
  // the force limit on the largest acceleration, never less than gravity's (at rest, or while the
  // start-up ramp holds gravity back, the measured one is ~0 and would let dt run away)
  const Real a = std::max(max_accel_, std::hypot(scene_.gravity.x, scene_.gravity.y));
  if (a > 0) dt = std::min(dt, m.force_number * std::sqrt(DL / a));
  return std::min(dt, scheme_->time_step_limit(fluid_, wall_));
}

void Solver::step_() {
  const Real dt = clock_.dt;
  PhaseTimes& t = phase_times_;
  StepContext c = context_();
  t.start();
  if (!lists_current_) find_neighbours_(resume_at_listed_);  // 1 (a checkpoint's lists)
  if (!lists_hold_()) {
    find_neighbours_(false);
    ++list_builds_;
  }
  t.lap(Phase::neighbours);
  explicit_forces_(c, dt);       // 2
  t.lap(Phase::explicit_forces);
  number_density_(c);            // 3
  shifting_->measure(c, dt);     // 4c's shift, at x*
  t.lap(Phase::number_density);
  scheme_->pressure(c, dt);
  t.lap(Phase::pressure);
  pressure_gradient_(c, dt);     // 4
  t.lap(Phase::gradient);
  collision_->apply(c, dt);
  if (scene_.settling.enabled) settle_(dt);
  shift_(c);                     // 4c
  t.lap(Phase::collisions);
  if (open()) open_boundaries_(dt);  // 5
  t.lap(Phase::open_boundaries);
  clock_.t += dt;                // 6
  ++clock_.step;
  stats_.dt_min = stats_.dt_max > 0 ? std::min(stats_.dt_min, dt) : dt;
  stats_.dt_max = std::max(stats_.dt_max, dt);
  clock_.dt = next_dt_();
  t.lap(Phase::time_step);
}

std::optional<HealthFailure> Solver::step() {
  step_();
  auto failure = health_();
  phase_times_.lap(Phase::health);
  return failure;
}

std::optional<HealthFailure> Solver::health_() const {
  char buf[256];
  if (ff_.overflow || fw_.overflow || wf_.overflow) {
    std::snprintf(buf, sizeof buf, "number density beyond bound: a particle has more than %d neighbours within re", ff_.capacity);
    return HealthFailure{buf};
  }
  if (2 * max_listed_displacement_ > skin_) {
    std::snprintf(buf, sizeof buf,
                  "the particles moved %.3g DL from where the neighbour lists were built, about a common shift (%.3g DL in the last step), more than half their skin (%.2g DL)",
                  max_listed_displacement_ / scene_.mps.DL, max_step_displacement_ / scene_.mps.DL, scene_.mps.skin_over_DL);
    return HealthFailure{buf};
  }
  if (boundary_failure_) return HealthFailure{*boundary_failure_};
  if (auto e = scheme_->failure()) return HealthFailure{*e};
  if (open() && fluid_.size() + pool_.stored() != total_particles_) {
    std::snprintf(buf, sizeof buf, "particle count not conserved: %d active + %d stored != %d", fluid_.size(), pool_.stored(),
                  total_particles_);
    return HealthFailure{buf};
  }
  if (auto failure = check_fluid(scene_, fluid_, lattice_.n0)) return failure;
  if (scene_.mps.fixed_dt && *scene_.mps.fixed_dt > stable_dt_()) {
    std::snprintf(buf, sizeof buf,
                  "mps.time_step.fixed_dt = %.3g s exceeds the stability limit %.3g s (the smallest of the scheme's Courant, viscous, force and pair-force limits)",
                  *scene_.mps.fixed_dt, stable_dt_());
    return HealthFailure{buf};
  }
  if (!(clock_.dt >= scene_.mps.min_dt)) {
    std::snprintf(buf, sizeof buf, "time step collapsed to %.3g s (< mps.time_step.min_dt = %.3g s)", clock_.dt, scene_.mps.min_dt);
    return HealthFailure{buf};
  }
  return std::nullopt;
}

void Solver::refresh_diagnostics() {
  find_neighbours_(false);
  StepContext c = context_();
  number_density_(c);
  scheme_->refresh(c);
}

}  // namespace mps
