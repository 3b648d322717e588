#pragma once
// Particle sets in structure-of-arrays form. Fluid particles move; wall and ghost particles are
// their own set (after SPHinXsys's Contact<Wall>): fixed, binned once, with their own relations.
#include <cstdint>
#include <span>
#include <vector>

#include "mps/types.hpp"

namespace mps {

struct FluidParticles {
  // state
  std::vector<Real> x, y, u, v;
  std::vector<std::int32_t> id;
  std::vector<std::uint8_t> role;  // Role: fluid, or a buffer particle of an open boundary
  // derived each step
  std::vector<Real> p, n;
  std::vector<std::uint8_t> free_surface;
  // the positions the neighbour lists were built at (solver.hpp: the lists hold while no two
  // particles have moved the skin relative to each other since)
  std::vector<Real> x_listed, y_listed;
  // accelerations: the explicit part without gravity (viscous + turbulent, held over the steps
  // of models/viscous_hold.hpp) and the pressure part (scratch of each step)
  std::vector<Real> ax_explicit, ay_explicit, ax_pressure, ay_pressure;
  // the hold of the explicit accelerations (models/viscous_hold.hpp): x^{n-1}, each particle's
  // travel relative to its neighbours and the time since its evaluation
  std::vector<Real> x_last, y_last, held_travel, held_time;
  // LES-SPS at x^n (kept only when the scene has turbulence): eddy viscosity, tau / rho
  bool sps = false;
  std::vector<Real> nu_t, tau_xx, tau_xy, tau_yy;

  int size() const { return static_cast<int>(x.size()); }
  void resize(int count) {
    ++layout_changes;
    for_each_real([&](std::vector<Real>& a) { a.assign(count, 0); });
    id.assign(count, 0);
    role.assign(count, 0);
    free_surface.assign(count, 0);
  }
  /// Room for `cap` particles, so that open boundaries add and remove without allocating.
  void reserve(int cap) {
    for_each_real([&](std::vector<Real>& a) { a.reserve(cap); });
    id.reserve(cap);
    role.reserve(cap);
    free_surface.reserve(cap);
  }
  /// Particles removed or appended since the set was made: the neighbour lists' indices hold
  /// while it is unchanged.
  long layout_changes = 0;
  /// Removes the particles `erased` (ascending indices), the others keeping their order: a set
  /// in the neighbour lists' cell order stays in it (erase_from_lists in neighbour_search.hpp).
  void erase(std::span<const int> erased) {
    if (erased.empty()) return;
    ++layout_changes;
    for_each_real([&](std::vector<Real>& a) { erase_sorted_(a, erased); });
    erase_sorted_(id, erased);
    erase_sorted_(role, erased);
    erase_sorted_(free_surface, erased);
  }
  void append(Real x_, Real y_, Real u_, Real v_, std::int32_t id_, Role role_) {
    ++layout_changes;
    for_each_real([&](std::vector<Real>& a) { a.push_back(0); });
    x.back() = x_, y.back() = y_, u.back() = u_, v.back() = v_;
    id.push_back(id_);
    role.push_back(static_cast<std::uint8_t>(role_));
    free_surface.push_back(0);
  }

 private:
  template <class T>
  static void erase_sorted_(std::vector<T>& a, std::span<const int> erased) {
    std::size_t w = erased[0];
    for (std::size_t k = 0; k < erased.size(); ++k) {
      const std::size_t next = k + 1 < erased.size() ? std::size_t(erased[k + 1]) : a.size();
      for (std::size_t r = erased[k] + 1; r < next; ++r) a[w++] = a[r];
    }
    a.resize(w);
  }
  template <class F>
  void for_each_real(F&& f) {
    for (auto* a : {&x, &y, &u, &v, &p, &n, &x_listed, &y_listed, &ax_explicit, &ay_explicit, &ax_pressure, &ay_pressure, &x_last, &y_last, &held_travel,
                   &held_time})
      f(*a);
    if (sps)
      for (auto* a : {&nu_t, &tau_xx, &tau_xy, &tau_yy}) f(*a);
  }
};

struct WallParticles {
  std::vector<Real> x, y;
  std::vector<std::int32_t> id;
  std::vector<std::uint8_t> kind;       // Kind::wall or Kind::ghost
  std::vector<std::int32_t> wall_of;    // a ghost takes the pressure of this wall particle (itself for walls)
  std::vector<Real> n_static;           // wall-wall part of the number density (walls do not move)
  std::vector<Real> p, n;
  std::vector<std::uint8_t> free_surface;
  std::vector<std::uint8_t> is_wall;    // 1 for Kind::wall: the targets of the wall-fluid relation

  int size() const { return static_cast<int>(x.size()); }
};

}  // namespace mps
