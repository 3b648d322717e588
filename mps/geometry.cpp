#include "mps/geometry.hpp"

#include <cstdio>

#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace mps {

namespace {

/// Ids after the fluid's, and the per-particle state the solver fills in.
void finish_walls(WallParticles& w, std::int32_t& next_id) {
  const int nw = w.size();
  w.id.resize(nw);
  for (int k = 0; k < nw; ++k) w.id[k] = next_id++;
  w.n_static.assign(nw, 0);
  w.p.assign(nw, 0);
  w.n.assign(nw, 0);
  w.free_surface.assign(nw, 0);
  w.is_wall.resize(nw);
  for (int k = 0; k < nw; ++k) w.is_wall[k] = w.kind[k] == static_cast<std::uint8_t>(Kind::wall);
}

/// A point on or inside a solid rectangle (the hexagonal lattice can meet a face exactly).
bool on_a_solid(const Scene& scene, Vec2 r) {
  for (const Box& b : scene.particle_walls)
    if (b.contains(r.x, r.y)) return true;
  return false;
}

/// Wall and ghost particles on the hexagonal lattice: the solid's lattice points within
/// re + DL/2 of a point the fluid can reach (open: in the domain, in no solid); the wall layer
/// is those with an open lattice neighbour (at distance a), the ghosts the rest, each taking the
/// pressure of its nearest wall particle (Xiao & Jin 2016).
void hexagonal_walls(const Scene& scene, const StartLattice& lattice, WallParticles& w, std::int32_t& next_id) {
  const Real a = lattice.dx(), reach = scene.re() + Real(0.5) * lattice.DL;
  auto open = [&](Vec2 r) { return !on_a_solid(scene, r) && scene.particle_domain.contains(r.x, r.y); };
  auto key = [](int i, int j) { return (std::int64_t(j) << 32) ^ std::uint32_t(i); };
  std::unordered_map<std::int64_t, int> wall_at;  // lattice index of a wall-layer particle -> its index
  for (const Box& b : scene.particle_walls) {
    const auto [j0, j1] = lattice.rows(b.min.y, b.max.y);
    for (int j = j0; j <= j1; ++j) {
      const auto [i0, i1] = lattice.columns(j, b.min.x, b.max.x);
      for (int i = i0; i <= i1; ++i) {
        const Vec2 r = lattice.point(i, j);
        if (wall_at.count(key(i, j)) || !b.contains(r.x, r.y)) continue;
        Real nearest = std::numeric_limits<Real>::max();
        lattice.for_each_point_near(r, reach, [&](Vec2 q, int, int) {
          if (open(q)) nearest = std::min(nearest, std::hypot(q.x - r.x, q.y - r.y));
        });
        if (nearest > reach) continue;
        const bool wall_layer = nearest < Real(1.01) * a;
        wall_at[key(i, j)] = wall_layer ? w.size() : -1 - w.size();
        w.x.push_back(r.x);
        w.y.push_back(r.y);
        w.kind.push_back(static_cast<std::uint8_t>(wall_layer ? Kind::wall : Kind::ghost));
      }
    }
  }
  const int nw = w.size();
  w.wall_of.assign(nw, -1);
  for (int k = 0; k < nw; ++k) {
    if (w.kind[k] == static_cast<std::uint8_t>(Kind::wall)) { w.wall_of[k] = k; continue; }
    Real best = std::numeric_limits<Real>::max();
    lattice.for_each_point_near({w.x[k], w.y[k]}, reach + a, [&](Vec2 q, int i, int j) {
      const auto it = wall_at.find(key(i, j));
      if (it == wall_at.end() || it->second < 0) return;
      const Real d = std::hypot(q.x - w.x[k], q.y - w.y[k]);
      if (d < best - 1e-12 * a) { best = d; w.wall_of[k] = it->second; }
    });
  }
  finish_walls(w, next_id);
}

}  // namespace

InitialParticles build_particles(const Scene& scene) {
  const Real DL = scene.mps.DL;
  InitialParticles out;
  // Lattice points (i + 1/2) DL, i integer, in the global frame: faces at multiples of DL then
  // lie half a spacing from the particles on both sides.
  auto lattice_range = [DL](Real lo, Real hi) {
    const int i0 = static_cast<int>(std::ceil(lo / DL - 0.5 - 1e-9));
    const int i1 = static_cast<int>(std::floor(hi / DL - 0.5 + 1e-9));
    return std::pair{i0, i1};
  };
  auto in_box = [](const Box& b, Real x, Real y) { return b.strictly_contains(x, y); };

  // ---- fluid -----------------------------------------------------------------------------
  const StartLattice lattice = scene.start_lattice();
  std::int32_t next_id = 0;
  std::unordered_set<std::int64_t> taken;  // overlapping fluid rectangles fill a point once
  std::vector<Vec2> velocity;                 // each particle's velocity at t = 0: its block's
  for (const Box& b : scene.fluid_blocks) {
    auto [j0, j1] = lattice.rows(b.min.y, b.max.y);
    // A moving block (a uniform start, q over its depth h): its particles carry the water as
    // the depth between the filled rows' faces (lattice.hpp, filled_faces), (j1 - j0 + 1) dy, so
    // they pass the same discharge at u h / ((j1 - j0 + 1) dy).
    Vec2 u0 = scene.initial_velocity(b);
    if (j1 >= j0) u0 = (b.height() / ((j1 - j0 + 1) * lattice.dy())) * u0;
    for (int j = j0; j <= j1; ++j) {
      auto [i0, i1] = lattice.columns(j, b.min.x, b.max.x);
      for (int i = i0; i <= i1; ++i) {
        const Vec2 r = lattice.point(i, j);
        // the hexagonal rows meet vertical faces anywhere: keep the points strictly inside
        if (lattice.kind == LatticeKind::hexagonal && (!in_box(b, r.x, r.y) || on_a_solid(scene, r))) continue;
        if (!taken.insert((std::int64_t(j) << 32) ^ std::uint32_t(i)).second) continue;
        out.fluid.x.push_back(r.x);
        out.fluid.y.push_back(r.y);
        velocity.push_back(u0);
      }
    }
  }
  const int nf = static_cast<int>(out.fluid.x.size());
  {
    auto x = out.fluid.x, y = out.fluid.y;
    out.fluid.resize(nf);
    out.fluid.x = x;
    out.fluid.y = y;
    for (int i = 0; i < nf; ++i) { out.fluid.u[i] = velocity[i].x; out.fluid.v[i] = velocity[i].y; }
    for (int i = 0; i < nf; ++i) out.fluid.id[i] = next_id++;
  }

  // ---- walls: rasterise the solid, keep the layers within reach of a non-solid point ------
  if (scene.particle_walls.empty()) return out;
  Box solid_bounds = scene.particle_walls.front();
  for (const Box& b : scene.particle_walls) {
    solid_bounds.min.x = std::min(solid_bounds.min.x, b.min.x);
    solid_bounds.min.y = std::min(solid_bounds.min.y, b.min.y);
    solid_bounds.max.x = std::max(solid_bounds.max.x, b.max.x);
    solid_bounds.max.y = std::max(solid_bounds.max.y, b.max.y);
  }
  if (lattice.kind == LatticeKind::hexagonal) {
    hexagonal_walls(scene, lattice, out.wall, next_id);
    return out;
  }
  const int layers = scene.ghost_layers() + 1;  // wall layer + ghosts
  auto [i0, i1] = lattice_range(solid_bounds.min.x - layers * DL, solid_bounds.max.x + layers * DL);
  auto [j0, j1] = lattice_range(solid_bounds.min.y - layers * DL, solid_bounds.max.y + layers * DL);
  const int nx = i1 - i0 + 1, ny = j1 - j0 + 1;
  std::vector<std::uint8_t> solid(static_cast<std::size_t>(nx) * ny, 0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Real x = (i0 + i + 0.5) * DL, y = (j0 + j + 0.5) * DL;
      for (const Box& b : scene.particle_walls) solid[j * nx + i] |= in_box(b, x, y) ? 1 : 0;
    }
  // A lattice point outside the domain is not a place fluid can reach: faces there are not exposed.
  auto open = [&](int i, int j) {
    if (i < 0 || j < 0 || i >= nx || j >= ny) return false;
    const Real x = (i0 + i + 0.5) * DL, y = (j0 + j + 0.5) * DL;
    return !solid[j * nx + i] && scene.particle_domain.contains(x, y);
  };
  // depth: Chebyshev distance (in lattice steps) to the nearest open point; 1 = wall layer.
  std::vector<int> depth(solid.size(), 0), wall_index(solid.size(), -1);
  WallParticles& w = out.wall;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (!solid[j * nx + i]) continue;
      int d = layers + 1;
      for (int dj = -layers; dj <= layers; ++dj)
        for (int di = -layers; di <= layers; ++di)
          if (open(i + di, j + dj)) d = std::min(d, std::max(std::abs(di), std::abs(dj)));
      if (d > layers) continue;
      depth[j * nx + i] = d;
      w.x.push_back((i0 + i + 0.5) * DL);
      w.y.push_back((j0 + j + 0.5) * DL);
      w.kind.push_back(static_cast<std::uint8_t>(d == 1 ? Kind::wall : Kind::ghost));
      if (d == 1) wall_index[j * nx + i] = static_cast<int>(w.x.size()) - 1;
    }
  // Each ghost takes the pressure of its nearest wall particle (Xiao & Jin 2016: ghosts carry the
  // wall's velocity and pressure).
  const int nw = w.size();
  w.wall_of.assign(nw, -1);
  for (int k = 0; k < nw; ++k) {
    if (w.kind[k] == static_cast<std::uint8_t>(Kind::wall)) { w.wall_of[k] = k; continue; }
    const int i = static_cast<int>(std::lround(w.x[k] / DL - 0.5)) - i0;
    const int j = static_cast<int>(std::lround(w.y[k] / DL - 0.5)) - j0;
    Real best = std::numeric_limits<Real>::max();
    for (int dj = -layers; dj <= layers; ++dj)
      for (int di = -layers; di <= layers; ++di) {
        const int ii = i + di, jj = j + dj;
        if (ii < 0 || jj < 0 || ii >= nx || jj >= ny || wall_index[jj * nx + ii] < 0) continue;
        const Real r2 = Real(di) * di + Real(dj) * dj;
        if (r2 < best) { best = r2; w.wall_of[k] = wall_index[jj * nx + ii]; }
      }
  }
  finish_walls(w, next_id);
  return out;
}

std::vector<std::string> off_lattice_walls(const Scene& scene) {
  std::vector<std::string> out;
  const Real DL = scene.mps.DL, tol = 0.01 * DL;  // below DL/100 the difference is immaterial
  const Box& d = scene.particle_domain;
  if (scene.mps.lattice == LatticeKind::hexagonal) {  // rows h apart: horizontal faces at k h
    const Real h = scene.start_lattice().dy(), re = scene.re();
    // a face the water meets at the start: a fluid block beside it within re, overlapping it in x
    auto wetted = [&](const Box& w, Real face) {
      for (const Box& f : scene.fluid_blocks)
        if (f.min.x < w.max.x && w.min.x < f.max.x && f.min.y < face + re && face - re < f.max.y) return true;
      return false;
    };
    for (const Box& w : scene.particle_walls)
      for (const Real face : {w.min.y, w.max.y}) {
        const Real k = std::round(face / h);
        if (!(face > d.min.y + tol && face < d.max.y - tol && std::abs(face - k * h) > tol && wetted(w, face))) continue;
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "the face y = %g m lies between two rows of the hexagonal lattice (rows %g m apart): the particles "
                      "represent it at y = %g m or a row off",
                      face, h, k * h);
        out.push_back(buf);
      }
    return out;
  }
  for (const Box& w : scene.particle_walls) {
    const Box b = lattice_box(w, DL);
    // a face on or beyond the domain's edge faces no fluid
    auto off = [&](Real lattice, Real face, Real lo, Real hi) { return face > lo + tol && face < hi - tol && std::abs(lattice - face) > tol; };
    if (!(off(b.min.x, w.min.x, d.min.x, d.max.x) || off(b.max.x, w.max.x, d.min.x, d.max.x) ||
          off(b.min.y, w.min.y, d.min.y, d.max.y) || off(b.max.y, w.max.y, d.min.y, d.max.y)))
      continue;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "the solid [%g, %g] x [%g, %g] m is represented by particles as [%g, %g] x [%g, %g] m: its faces are not "
                  "whole multiples of DL = %g m (choose DL to divide them)",
                  w.min.x, w.max.x, w.min.y, w.max.y, b.min.x, b.max.x, b.min.y, b.max.y, DL);
    out.push_back(buf);
  }
  return out;
}

}  // namespace mps
