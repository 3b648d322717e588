#include "mps/solver.hpp"

#include "mps/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "mps/boundaries/free_surface.hpp"
#include "mps/boundaries/ghost_pressure.hpp"
#include "mps/loop.hpp"
#include "mps/models/collision_koshizuka1998.hpp"
#include "mps/models/eos_tait.hpp"
#include "mps/models/free_surface_pressure.hpp"
#include "mps/models/ppe_source.hpp"
#include "mps/models/settling_damping.hpp"
#include "mps/models/sps_smagorinsky.hpp"
#include "mps/models/viscosity_laminar.hpp"
#include "mps/operators/divergence.hpp"
#include "mps/operators/number_density.hpp"
#include "mps/operators/number_density_rate.hpp"
#include "mps/operators/pressure_gradient_koshizuka1996.hpp"
#include "mps/operators/pressure_gradient_toyota2005.hpp"
#include "mps/operators/pressure_pair_divergence.hpp"

namespace mps {
namespace {

// Neighbour lists are built at x^n with radius re + skin and used again at x* (step 3, 4); the
// skin covers the relative motion of a pair within one step (checked every step).
// The semi-implicit scheme's steps are longer (no sound speed in its limit): a wider skin.
Real skin_over_DL(const Scene& s) { return s.mps.scheme == PressureScheme::semi_implicit ? 0.5 : 0.2; }

std::variant<CubicSpiky, KoshizukaOka1996> make_weight(const Scene& s) {
  const Real re = s.re();
  if (s.mps.weight == WeightKind::cubic_spiky) return CubicSpiky{re};
  return KoshizukaOka1996{re};
}

Box grid_bounds(const Scene& s) {
  Box b = s.particle_domain;
  const Real margin = (s.ghost_layers() + 2) * s.mps.DL;
  b.min.x -= margin; b.min.y -= margin; b.max.x += margin; b.max.y += margin;
  return b;
}

}  // namespace

Solver::Solver(const Scene& scene, InitialParticles particles)
    : scene_(scene), weight_(make_weight(scene)), re_(scene.re()), skin_(skin_over_DL(scene) * scene.mps.DL),
      fluid_(std::move(particles.fluid)), wall_(std::move(particles.wall)) {
  std::visit([&](const auto& w) { lattice_ = lattice_constants(w, scene.start_lattice()); }, weight_);
  if (scene.mps.scheme == PressureScheme::semi_implicit && scene.mps.ppe.gradient == PpeGradient::toyota_2005)
    std::visit([&](const auto& w) { pair_frequency_ = pressure_pair_frequency(w, scene.start_lattice()); }, weight_);
  const Real radius = re_ + skin_;
  // room for the lattice neighbours plus 32: n/n0 = 1.3 (the health bound) packs about 1.3 times as many
  const int capacity = lattice_neighbour_count(radius, scene.mps.DL) + 32;
  fluid_grid_.reset(grid_bounds(scene), radius);
  wall_grid_.reset(grid_bounds(scene), radius);
  // the solids as the wall particles represent them: the square lattice's mid-lines next to each
  // face; the hexagonal lattice's zigzag columns straddle the face itself
  for (const Box& w : scene.particle_walls)
    solids_.push_back(scene.mps.lattice == LatticeKind::square ? lattice_box(w, scene.mps.DL) : w);

  // Walls do not move: bin them once and keep them in cell order.
  const int nw = wall_.size();
  if (nw > 0) {
    wall_grid_.bin(wall_.x.data(), wall_.y.data(), nw);
    const std::vector<int> order = wall_grid_.order();
    std::vector<int> new_index(nw);
    for (int k = 0; k < nw; ++k) new_index[order[k]] = k;
    apply_order(wall_.x, order, scratch_r_);
    apply_order(wall_.y, order, scratch_r_);
    apply_order(wall_.id, order, scratch_i_);
    apply_order(wall_.kind, order, scratch_u8_);
    apply_order(wall_.is_wall, order, scratch_u8_);
    apply_order(wall_.wall_of, order, scratch_i_);
    for (auto& k : wall_.wall_of) k = new_index[k];
    // Wall-wall part of the number density, fixed for the run.
    ww_.reset(nw, capacity);
    find_neighbours(wall_grid_, wall_.x.data(), wall_.y.data(), wall_.x.data(), wall_.y.data(), nw,
                    nullptr, re_, true, ww_);
    std::visit([&](const auto& w) {
      for_each_particle(nw, [&](int i) {
        wall_.n_static[i] = number_density_sum(w, wall_.x[i], wall_.y[i], wall_.x.data(), wall_.y.data(), ww_.of(i));
      });
    }, weight_);
  }
  if (scene.mps.turbulence.enabled) {  // before the reserve below: the SPS arrays grow with the rest
    fluid_.sps = true;
    for (auto* a : {&fluid_.nu_t, &fluid_.tau_xx, &fluid_.tau_xy, &fluid_.tau_yy}) a->assign(fluid_.size(), 0);
  }
  // Open boundaries: a fixed total of particles, the pool holding those not in the flow.
  total_particles_ = fluid_.size();
  if (scene.inflow) {
    std::int32_t next_id = 0;
    for (const auto id : fluid_.id) next_id = std::max(next_id, id + 1);
    for (const auto id : wall_.id) next_id = std::max(next_id, id + 1);
    total_particles_ = fluid_.size() + scene.mps.storage_particles;
    pool_ = StoragePool(next_id, scene.mps.storage_particles, total_particles_);
    fluid_.reserve(total_particles_);
    scratch_r_.reserve(total_particles_);
    scratch_i_.reserve(total_particles_);
    scratch_u8_.reserve(total_particles_);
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
  du_.reserve(total_particles_);
  dv_.reserve(total_particles_);
  du_.assign(fluid_.size(), 0);
  dv_.assign(fluid_.size(), 0);
  ff_.reset(total_particles_, capacity);
  fw_.reset(total_particles_, capacity);
  ff_weights_.reset(ff_);
  fw_weights_.reset(fw_);
  wf_.reset(nw, capacity);
  if (scene.mps.scheme == PressureScheme::semi_implicit) {  // the Poisson nodes: fluid, then walls
    ppe_.use_incomplete_factorisation(scene.mps.ppe.preconditioner == PpePreconditioner::incomplete_factorisation);
    const std::size_t nodes = total_particles_ + nw;
    for (auto* a : {&node_x_, &node_y_, &node_p_, &node_source_}) a->reserve(nodes);
    node_dirichlet_.reserve(nodes);
  }
  refresh_diagnostics();
  max_accel_ = std::hypot(scene.gravity.x, scene.gravity.y);
  clock_.dt = next_dt_();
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

// 1. Cell-linked list at x^n: bin the fluid, reorder it by cell, list the neighbours.
void Solver::find_neighbours_() {
  FluidParticles& f = fluid_;
  const int nf = f.size();
  fluid_grid_.bin(f.x.data(), f.y.data(), nf);
  const auto& order = fluid_grid_.order();
  apply_order(f.x, order, scratch_r_);
  apply_order(f.y, order, scratch_r_);
  apply_order(f.u, order, scratch_r_);
  apply_order(f.v, order, scratch_r_);
  apply_order(f.p, order, scratch_r_);
  apply_order(f.n, order, scratch_r_);
  apply_order(f.id, order, scratch_i_);
  apply_order(f.free_surface, order, scratch_u8_);
  apply_order(f.role, order, scratch_u8_);
  const Real radius = re_ + skin_;
  find_neighbours(fluid_grid_, f.x.data(), f.y.data(), f.x.data(), f.y.data(), nf, nullptr, radius, true, ff_);
  if (wall_.size() > 0) {
    find_neighbours(wall_grid_, wall_.x.data(), wall_.y.data(), f.x.data(), f.y.data(), nf, nullptr, radius, false, fw_);
    find_neighbours(fluid_grid_, f.x.data(), f.y.data(), wall_.x.data(), wall_.y.data(), wall_.size(),
                    wall_.is_wall.data(), radius, false, wf_);
  }
}

// The pair weights of fluid particle i's fluid and wall neighbours at the current positions.
template <class W>
void Solver::weigh_pairs_(const W& w, int i) {
  const FluidParticles& f = fluid_;
  ff_weights_.compute_row(w, ff_, i, f.x[i], f.y[i], f.x.data(), f.y.data());
  if (wall_.size() > 0) fw_weights_.compute_row(w, fw_, i, f.x[i], f.y[i], wall_.x.data(), wall_.y.data());
}

CachedPairs Solver::ff_pairs_(int i) const {
  return ff_weights_.of(ff_, i, fluid_.x[i], fluid_.y[i], fluid_.x.data(), fluid_.y.data());
}
CachedPairs Solver::fw_pairs_(int i) const {
  return fw_weights_.of(fw_, i, fluid_.x[i], fluid_.y[i], wall_.x.data(), wall_.y.data());
}

// 2a. LES-SPS stress at x^n from the MPS velocity gradient (walls at rest, no-slip); the pair
//     weights at x^n are computed here and read again by step 2's sums.
template <class W>
void Solver::sps_stress_(const W& w) {
  FluidParticles& f = fluid_;
  const LesSps sps{scene_.mps.turbulence.Cs, scene_.mps.turbulence.CI, scene_.mps.DL};
  const Real scale = dim / lattice_.n0;
  const bool walls = wall_.size() > 0;
  for_each_particle(f.size(), [&](int i) {
    weigh_pairs_(w, i);
    const Vec2 u_i{f.u[i], f.v[i]};
    Tensor2 g = velocity_gradient(ff_pairs_(i), u_i, f.u.data(), f.v.data());
    if (walls) g += velocity_gradient(fw_pairs_(i), u_i, nullptr, nullptr);
    g = scale * g;
    const SpsStress t = sps.stress(g);
    f.nu_t[i] = sps.eddy_viscosity(g);
    f.tau_xx[i] = t.xx;
    f.tau_xy[i] = t.xy;
    f.tau_yy[i] = t.yy;
  });
}

// 2. Explicit forces at x^n: a = nu lap u + (1/rho) div tau_SPS + g, then u* = u^n + dt a,
//    x* = x^n + dt u*.
template <class W>
void Solver::explicit_forces_(const W& w, Real dt) {
  FluidParticles& f = fluid_;
  const Vec2 g = gravity_at_(clock_.t);
  const bool viscous = scene_.mps.viscosity == ViscosityModel::laminar;
  const LaminarViscosity visc{scene_.fluid.kinematic_viscosity, lattice_.lambda, lattice_.n0};
  const bool walls = wall_.size() > 0;
  const bool sps = scene_.mps.turbulence.enabled;
  if (sps) sps_stress_(w);
  const Real div_scale = dim / lattice_.n0;
  for_each_particle(f.size(), [&](int i) {
    if (viscous && !sps) weigh_pairs_(w, i);  // with SPS, step 2a weighed the pairs at x^n
    Vec2 a = g;
    if (sps) {  // wall particles carry the stress of particle i: no SPS flux into the wall
      const SpsStress t_i{f.tau_xx[i], f.tau_xy[i], f.tau_yy[i]};
      a += div_scale * stress_divergence(ff_pairs_(i), t_i, f.tau_xx.data(), f.tau_xy.data(), f.tau_yy.data());
    }
    if (viscous) {
      const Vec2 u_i{f.u[i], f.v[i]};
      Vec2 sum = laplacian(ff_pairs_(i), u_i, f.u.data(), f.v.data());
      if (walls) sum += laplacian(fw_pairs_(i), u_i, nullptr, nullptr);  // no-slip wall at rest: u_j = 0
      a += visc.acceleration(sum);
    }
    f.ax_explicit[i] = a.x;
    f.ay_explicit[i] = a.y;
  });
  max_step_displacement_ = max_over_particles(f.size(), [&](int i) {
    if (f.role[i]) return Real(0);  // buffer particles: moved by their boundary (step 5)
    f.u[i] += dt * f.ax_explicit[i];
    f.v[i] += dt * f.ay_explicit[i];
    f.x[i] += dt * f.u[i];
    f.y[i] += dt * f.v[i];
    return f.u[i] * f.u[i] + f.v[i] * f.v[i];
  });
  max_step_displacement_ = dt * std::sqrt(max_step_displacement_);
}

// 3a. Number density at x*: fluid from fluid and walls; walls from fluid plus their static part.
//     The pair weights at x* are computed here and read again up to the pressure gradient.
template <class W>
void Solver::number_density_(const W& w) {
  FluidParticles& f = fluid_;
  const bool walls = wall_.size() > 0;
  for_each_particle(f.size(), [&](int i) {
    weigh_pairs_(w, i);
    Real n = number_density(ff_pairs_(i));
    if (walls) n += number_density(fw_pairs_(i));
    f.n[i] = n;
  });
  for_each_particle(wall_.size(), [&](int k) {
    wall_.n[k] = wall_.n_static[k] +
                 (wall_.is_wall[k] ? number_density_sum(w, wall_.x[k], wall_.y[k], f.x.data(), f.y.data(), wf_.of(k)) : Real(0));
  });
}

// The pressure of free-surface particle i with p = 0 on the water's edge DL/2 beyond it
// (models/free_surface_pressure.hpp), its normal from its fluid and wall neighbours.
Real Solver::edge_pressure_(int i, Vec2 g) const {
  Vec2 in = inward(ff_pairs_(i));
  if (wall_.size() > 0) in += inward(fw_pairs_(i));
  return free_surface_pressure(in, g, scene_.fluid.density, scene_.mps.DL);
}

// 3b. Free surface (n* <= beta n0: p = 0), Tait pressure elsewhere; ghosts take their wall's.
// (The semi-implicit scheme has no equation of state: its pressure is its Poisson solution,
// step 3c; here it only marks the free surface and keeps the pressures it has.)
void Solver::pressure_() {
  const Real n0 = lattice_.n0, beta = scene_.mps.beta;
  FluidParticles& f = fluid_;
  for_each_particle(f.size(), [&](int i) { f.free_surface[i] = on_free_surface(f.n[i], beta, n0); });
  for_each_particle(wall_.size(), [&](int k) {
    if (wall_.is_wall[k]) wall_.free_surface[k] = on_free_surface(wall_.n[k], beta, n0);
  });
  if (scene_.mps.scheme == PressureScheme::semi_implicit) return;
  const TaitEos eos{scene_.fluid.density, scene_.mps.sound_speed, scene_.mps.gamma, n0, scene_.mps.clip_negative_pressure};
  const Real ramp = ramp_at_(clock_.t);  // buffer pressures rise with gravity
  const bool edge = scene_.mps.wc_surface_at_edge;
  const Vec2 g = gravity_at_(clock_.t);
  const Real rho0 = scene_.fluid.density, p_edge = rho0 * std::hypot(g.x, g.y) * Real(0.5) * scene_.mps.DL;
  for_each_particle(f.size(), [&](int i) {
    switch (static_cast<Role>(f.role[i])) {  // buffer particles: their boundary's hydrostatic pressure
      case Role::inflow: f.p[i] = inflow_->pressure(f.y[i], ramp); break;
      case Role::outflow: f.p[i] = outflow_->pressure(f.y[i], ramp); break;
      default:
        if (!edge) f.p[i] = f.free_surface[i] ? Real(0) : eos(f.n[i]);  // Xiao & Jin (2016)
        else if (!f.free_surface[i]) f.p[i] = std::max(eos(f.n[i]), p_edge);  // no particle above the edge
        else f.p[i] = edge_pressure_(i, g);  // p = 0 at the water's edge DL/2 out
    }
  });
  for_each_particle(wall_.size(), [&](int k) {
    if (wall_.is_wall[k]) wall_.p[k] = wall_.free_surface[k] ? Real(0) : eos(wall_.n[k]);
  });
  for_each_particle(wall_.size(), [&](int k) {
    if (!wall_.is_wall[k]) wall_.p[k] = ghost_pressure(wall_.p.data(), wall_.wall_of[k]);
  });
}

// 3c. Semi-implicit scheme: the pressure Poisson equation at x* on the fluid and wall particles
//     (models/ppe_source.hpp, operators/pressure_poisson.hpp). Dirichlet nodes: the free surface
//     (p = 0) and the open boundaries' buffers (their hydrostatic pressure) but for the inflow
//     buffer's two columns next to the section (below); ghosts are not nodes
//     and take their wall's pressure afterwards. Walls are at rest: u = 0 in <div u*>. The
//     divergence is -(1/n0) Dn*/Dt (number_density_rate.hpp) or the MPS operator; with Toyota's
//     gradient the divergence of its pair term joins the matrix (pressure_pair_divergence.hpp).
template <class W>
void Solver::semi_implicit_pressure_(const W& w, Real dt) {
  if (scene_.mps.ppe.divergence == PpeDivergence::number_density_rate)
    semi_implicit_pressure_(w, dt, NumberDensityRateWeight{lattice_.n0});
  else
    semi_implicit_pressure_(w, dt, MpsDivergenceWeight{dim / lattice_.n0});
}

template <class W, class G>
void Solver::semi_implicit_pressure_(const W& w, Real dt, const G& g_div) {
  FluidParticles& f = fluid_;
  const int nf = f.size(), nw = wall_.size(), n = nf + nw;
  const Real n0 = lattice_.n0, rho0 = scene_.fluid.density;
  const auto& ppe = scene_.mps.ppe;
  const Real div_scale = dim / n0;
  const bool mixed = ppe.source == PpeSource::mixed;
  for (auto* a : {&node_x_, &node_y_, &node_p_, &node_source_}) a->resize(n);
  node_dirichlet_.resize(n);
  const Real ramp = ramp_at_(clock_.t);
  const Vec2 g = gravity_at_(clock_.t);
  const PpeSourceNumberDensity density_source{rho0, n0};
  const PpeSourceMixed mixed_source{rho0, n0, ppe.relaxation};
  // The inflow is a velocity boundary: the two buffer columns next to the section are unknowns
  // (their prescribed velocity enters <div u*>, so the pressure there rises as much as it must to
  // carry the delivered water on; held at hydrostatic, the buffer ran into the slower fluid ahead
  // and packed it to n/n0 = 1.3 within 0.25 s); the columns behind hold their hydrostatic pressure
  // (they lack the upstream half of their support and are flagged free surface anyway). The
  // outflow buffer holds its hydrostatic pressure: it is the tailwater's pressure condition.
  const Real inflow_unknown_from = inflow_ ? inflow_->section_x() - 2 * scene_.mps.DL : Real(0);
  // <div u>_i over one neighbour set with the pair weight g_div: -(1/n0) Dn/Dt or the MPS operator
  auto divergence = [&](Real xi, Real yi, Vec2 u_i, const Real* xj, const Real* yj, const Real* uj, const Real* vj,
                        std::span<const int> js) { return weighted_divergence_sum(w, g_div, xi, yi, u_i, xj, yj, uj, vj, js); };
  for_each_particle(nf, [&](int i) {
    Real div = 0;
    if (mixed) {
      const Vec2 u_i{f.u[i], f.v[i]};
      div = divergence(f.x[i], f.y[i], u_i, f.x.data(), f.y.data(), f.u.data(), f.v.data(), ff_.of(i));
      if (nw > 0) div += divergence(f.x[i], f.y[i], u_i, wall_.x.data(), wall_.y.data(), nullptr, nullptr, fw_.of(i));
    }
    node_x_[i] = f.x[i];
    node_y_[i] = f.y[i];
    node_source_[i] = mixed ? mixed_source(f.n[i], div, dt) : density_source(f.n[i], 0, dt);
    node_dirichlet_[i] = f.free_surface[i] || static_cast<Role>(f.role[i]) == Role::outflow ||
                         (static_cast<Role>(f.role[i]) == Role::inflow && f.x[i] < inflow_unknown_from);
    switch (static_cast<Role>(f.role[i])) {
      case Role::inflow: node_p_[i] = inflow_->pressure(f.y[i], ramp); break;
      case Role::outflow: node_p_[i] = outflow_->pressure(f.y[i], ramp); break;
      default:
        if (!f.free_surface[i]) node_p_[i] = f.p[i];
        else if (!ppe.surface_at_edge) node_p_[i] = 0;  // Koshizuka & Oka (1996)
        else node_p_[i] = edge_pressure_(i, g);
    }
  });
  for_each_particle(nw, [&](int k) {
    Real div = 0;
    if (mixed && wall_.is_wall[k]) {  // a wall at rest: sum over its fluid neighbours of u_j . g_kj
      div = divergence(wall_.x[k], wall_.y[k], Vec2{}, f.x.data(), f.y.data(), f.u.data(), f.v.data(), wf_.of(k));
    }
    const int i = nf + k;
    node_x_[i] = wall_.x[k];
    node_y_[i] = wall_.y[k];
    node_source_[i] = mixed ? mixed_source(wall_.n[k], div, dt) : density_source(wall_.n[k], 0, dt);
    node_dirichlet_[i] = !wall_.is_wall[k] || wall_.free_surface[k];
    node_p_[i] = node_dirichlet_[i] ? Real(0) : wall_.p[k];
  });
  // <lap p>_i over the fluid and wall particles within re (ghosts are behind the wall layer)
  auto neighbours = [&](int i, auto&& visit) {
    if (i < nf) {
      for (const int j : ff_.of(i)) visit(j);
      if (nw > 0)
        for (const int k : fw_.of(i))
          if (wall_.is_wall[k]) visit(nf + k);
    } else {
      const int k = i - nf;
      for (const int j : wf_.of(k)) visit(j);
      for (const int l : ww_.of(k))
        if (wall_.is_wall[l]) visit(nf + l);
    }
  };
  // The pair term of Toyota's gradient (operators/pressure_pair_divergence.hpp): S_i over the
  // whole support at x*, G_i = sum_j g_ij; only the particles the pressure moves carry it.
  const bool pair = ppe.gradient == PpeGradient::toyota_2005 && ppe.pair_term_implicit;
  if (pair) {
    pair_S_.resize(nf);
    pair_G_.resize(nf);
    for_each_particle(nf, [&](int i) {
      Vec2 S, Gi;
      if (!f.role[i]) {
        S = pair_asymmetry_sum(w, f.x[i], f.y[i], f.x.data(), f.y.data(), ff_.of(i));
        if (nw > 0) S += pair_asymmetry_sum(w, f.x[i], f.y[i], wall_.x.data(), wall_.y.data(), fw_.of(i));
        if constexpr (std::is_same_v<G, MpsDivergenceWeight>) {
          Gi = g_div.d_over_n0 * S;  // the MPS weight summed is (d/n0) S_i: no second loop
        } else {
          Gi = divergence_weight_sum(w, g_div, f.x[i], f.y[i], f.x.data(), f.y.data(), ff_.of(i));
          if (nw > 0) Gi += divergence_weight_sum(w, g_div, f.x[i], f.y[i], wall_.x.data(), wall_.y.data(), fw_.of(i));
        }
      }
      pair_S_[i] = S;
      pair_G_[i] = Gi;
    });
  }
  struct PairTerm {
    bool active;
    const W& w;
    const G& g;
    int nf;  // fluid nodes come first
    Real k;  // 2d/n0
    const Vec2* S;
    const Vec2* Gs;
    Real off_diagonal(int, int j, Real dx, Real dy) const {  // (2d/n0) S_j . g_ij, j moved by the pressure
      if (j >= nf) return 0;
      const Vec2 gij = g(w, dx, dy);
      return k * (S[j].x * gij.x + S[j].y * gij.y);
    }
    Real diagonal(int i) const { return i < nf ? -k * (S[i].x * Gs[i].x + S[i].y * Gs[i].y) : Real(0); }
  };
  const PairTerm pair_term{pair, w, g_div, nf, 2 * div_scale, pair_S_.data(), pair_G_.data()};
  const auto r = ppe_.solve(w, 2.0 * dim / (lattice_.lambda * n0), n, node_x_.data(), node_y_.data(), node_dirichlet_.data(),
                            node_source_.data(), node_p_.data(), neighbours, ppe.tolerance, ppe.max_iterations, pair_term);
  ++stats_.ppe_solves;
  stats_.ppe_iterations += r.iterations;
  stats_.ppe_max_iterations = std::max(stats_.ppe_max_iterations, r.iterations);
  stats_.ppe_max_residual = std::max(stats_.ppe_max_residual, r.residual);
  if (!r.converged) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "pressure Poisson equation not solved: relative residual %.3g after %d iterations (mps.pressure.tolerance = %.3g, "
                  "max_iterations = %d)", r.residual, r.iterations, ppe.tolerance, ppe.max_iterations);
    ppe_failure_ = buf;
  }
  const bool clip = scene_.mps.clip_negative_pressure;
  for_each_particle(nf, [&](int i) { f.p[i] = clip ? std::max(node_p_[i], Real(0)) : node_p_[i]; });
  for_each_particle(nw, [&](int k) { if (wall_.is_wall[k]) wall_.p[k] = clip ? std::max(node_p_[nf + k], Real(0)) : node_p_[nf + k]; });
  for_each_particle(nw, [&](int k) {
    if (!wall_.is_wall[k]) wall_.p[k] = ghost_pressure(wall_.p.data(), wall_.wall_of[k]);
  });
}

// 4. Pressure gradient at x*: u^{n+1} = u* - dt/rho0 grad p, x^{n+1} = x^n + dt u^{n+1}. Toyota's
//    symmetric (p_i + p_j) form, or, when a semi-implicit scene asks for it, Koshizuka & Oka's
//    (p_j - p^_i).
template <class W>
void Solver::pressure_gradient_(const W& w, Real dt) {
  FluidParticles& f = fluid_;
  const Real scale = -Real(dim) / (lattice_.n0 * scene_.fluid.density);
  const bool walls = wall_.size() > 0;
  if (scene_.mps.scheme == PressureScheme::semi_implicit && scene_.mps.ppe.gradient == PpeGradient::koshizuka_oka_1996) {
    for_each_particle(f.size(), [&](int i) {
      Real p_hat = support_min_pressure(w, f.x[i], f.y[i], f.p[i], f.x.data(), f.y.data(), f.p.data(), ff_.of(i));
      if (walls) p_hat = support_min_pressure(w, f.x[i], f.y[i], p_hat, wall_.x.data(), wall_.y.data(), wall_.p.data(), fw_.of(i));
      Vec2 sum = gradient_sum(w, f.x[i], f.y[i], p_hat, f.x.data(), f.y.data(), f.p.data(), ff_.of(i));
      if (walls)
        sum += gradient_sum(w, f.x[i], f.y[i], p_hat, wall_.x.data(), wall_.y.data(), wall_.p.data(), fw_.of(i));
      f.ax_pressure[i] = scale * sum.x;
      f.ay_pressure[i] = scale * sum.y;
    });
  } else {
    for_each_particle(f.size(), [&](int i) {  // the pair weights at x* of step 3a
      Vec2 sum = pressure_gradient_toyota2005(ff_pairs_(i), f.p[i], f.p.data());
      if (walls) sum += pressure_gradient_toyota2005(fw_pairs_(i), f.p[i], wall_.p.data());
      f.ax_pressure[i] = scale * sum.x;
      f.ay_pressure[i] = scale * sum.y;
    });
  }
  max_accel_ = max_over_particles(f.size(), [&](int i) {
    if (f.role[i]) return Real(0);
    f.u[i] += dt * f.ax_pressure[i];
    f.v[i] += dt * f.ay_pressure[i];
    f.x[i] += dt * dt * f.ax_pressure[i];
    f.y[i] += dt * dt * f.ay_pressure[i];
    const Real ax = f.ax_explicit[i] + f.ax_pressure[i], ay = f.ay_explicit[i] + f.ay_pressure[i];
    return ax * ax + ay * ay;
  });
  max_accel_ = std::sqrt(max_accel_);
}

// 4b. Collisions (Koshizuka et al. 1998) on u^{n+1}, x^{n+1}: du from the pre-collision velocities.
void Solver::collisions_(Real dt) {
  FluidParticles& f = fluid_;
  const CollisionKoshizuka1998 model{scene_.mps.collision.distance_over_DL * scene_.mps.DL, scene_.mps.collision.restitution};
  const SolidSurfaceContact surface{solids_, scene_.mps.collision.restitution};
  const bool walls = wall_.size() > 0;
  du_.resize(f.size());
  dv_.resize(f.size());
  for_each_particle(f.size(), [&](int i) {
    const Vec2 u_i{f.u[i], f.v[i]};
    Vec2 du = model.velocity_change(f.x[i], f.y[i], u_i, f.x.data(), f.y.data(), f.u.data(), f.v.data(), ff_.of(i));
    if (walls) {
      du += model.velocity_change(f.x[i], f.y[i], u_i, wall_.x.data(), wall_.y.data(), nullptr, nullptr, fw_.of(i));
      du += surface.velocity_change(f.x[i], f.y[i], u_i + du);
    }
    du_[i] = du.x;
    dv_[i] = du.y;
  });
  for_each_particle(f.size(), [&](int i) {
    if (f.role[i]) return;
    f.u[i] += du_[i];
    f.v[i] += dv_[i];
    f.x[i] += dt * du_[i];
    f.y[i] += dt * dv_[i];
  });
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
  if (auto e = inflow_->step(fluid_, pool_, dt, ramp)) boundary_failure_ = e;
  if (auto e = outflow_->step(fluid_, pool_, dt, ramp)) boundary_failure_ = e;
}

// 6. dt = min( cfl DL/(c0 + u_max), viscous DL^2/nu, force sqrt(DL/max(|a|_max, |g|)) ), or the scene's
// fixed dt (checked against that limit in step()). The semi-implicit scheme with Toyota's gradient
// also keeps omega dt <= 1 for the lattice mode that its pair forces drive, omega = kappa
// sqrt(p_max/rho0)/DL (lattice.hpp: pressure_pair_frequency; the Poisson equation corrects the
// divergence that (p_j - p_i) makes and, with pair_term = implicit, the divergence of the
// 2 p_i sum r_ij w_ij/r^2 of an uneven support, not that term's divergence-free part, which stays
// explicit). The free lattice's update is stable to omega dt = 2; the hexagonal tank at DL 2 mm
// (pair term explicit) held still at omega dt = 1.1 and diverged at 1.6.
Real Solver::next_dt_() const {
  return scene_.mps.fixed_dt ? *scene_.mps.fixed_dt : stable_dt_();
}

Real Solver::stable_dt_() const {
  const auto& m = scene_.mps;
  const Real DL = m.DL;
  // the semi-implicit scheme has no sound speed: its Courant limit is on the flow speed
  const Real c = m.scheme == PressureScheme::semi_implicit ? Real(0) : m.sound_speed;
  const Real u_max = max_speed();
  Real dt = c + u_max > 0 ? m.cfl * DL / (c + u_max) : std::numeric_limits<Real>::infinity();
  if (m.viscosity == ViscosityModel::laminar && scene_.fluid.kinematic_viscosity > 0)
    dt = std::min(dt, m.viscous_number * DL * DL / scene_.fluid.kinematic_viscosity);
  // the force limit on the largest acceleration, never less than gravity's (at rest, or while the
  // start-up ramp holds gravity back, the measured one is ~0 and would let dt run away)
  const Real a = std::max(max_accel_, std::hypot(scene_.gravity.x, scene_.gravity.y));
  if (a > 0) dt = std::min(dt, m.force_number * std::sqrt(DL / a));
  if (pair_frequency_ > 0) {
    const Real rho0 = scene_.fluid.density;
    Real p_max = max_over_particles(fluid_.size(), [&](int i) { return fluid_.p[i]; });
    p_max = std::max(p_max, max_over_particles(wall_.size(), [&](int k) { return wall_.is_wall[k] ? wall_.p[k] : Real(0); }));
    if (p_max > 0) dt = std::min(dt, Real(1) / (pair_frequency_ * std::sqrt(p_max / rho0)));
  }
  return dt;
}

template <class W>
void Solver::step_(const W& w) {
  const Real dt = clock_.dt;
  PhaseTimes& t = phase_times_;
  t.start();
  find_neighbours_();            // 1
  t.lap(Phase::neighbours);
  explicit_forces_(w, dt);       // 2
  t.lap(Phase::explicit_forces);
  number_density_(w);            // 3
  t.lap(Phase::number_density);
  pressure_();
  if (scene_.mps.scheme == PressureScheme::semi_implicit) semi_implicit_pressure_(w, dt);
  t.lap(Phase::pressure);
  pressure_gradient_(w, dt);     // 4
  t.lap(Phase::gradient);
  if (scene_.mps.collision.enabled) collisions_(dt);
  if (scene_.settling.enabled) settle_(dt);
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
  std::visit([&](const auto& w) { step_(w); }, weight_);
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
  if (2 * max_step_displacement_ > skin_) {
    std::snprintf(buf, sizeof buf, "a particle moved %.3g DL in one step, more than half the neighbour-list skin (%.2g DL)",
                  max_step_displacement_ / scene_.mps.DL, skin_over_DL(scene_));
    return HealthFailure{buf};
  }
  if (boundary_failure_) return HealthFailure{*boundary_failure_};
  if (ppe_failure_) return HealthFailure{*ppe_failure_};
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
  find_neighbours_();
  std::visit([&](const auto& w) { number_density_(w); pressure_(); }, weight_);
}

}  // namespace mps
