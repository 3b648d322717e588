#pragma once
// Builds the particles of a scene on the lattice (i + 1/2) DL: fluid in the fluid rectangles,
// and in the solid rectangles one wall layer plus ghost layers behind every exposed face.
#include <cmath>
#include <string>
#include <vector>

#include "mps/particles.hpp"
#include "mps/scene.hpp"

namespace mps {

struct InitialParticles {
  FluidParticles fluid;
  WallParticles wall;
};

InitialParticles build_particles(const Scene& scene);

/// The rectangle that the lattice points strictly inside `b` fill: its edges moved to the
/// nearest lattice mid-lines k DL on the inner side. A wall edge that is not a whole number of
/// DL from the origin is represented there by the particles (0.076 m is 0.075 m at DL = 5 mm).
inline Box lattice_box(const Box& b, Real DL) {
  return {{DL * (std::floor(b.min.x / DL - Real(0.5)) + 1), DL * (std::floor(b.min.y / DL - Real(0.5)) + 1)},
          {DL * std::ceil(b.max.x / DL - Real(0.5)), DL * std::ceil(b.max.y / DL - Real(0.5))}};
}

/// The inflow (min.x) and outflow (max.x) sections of a channel as the particles see them: on
/// the lattice mid-lines next to the first and last fluid columns (x_in = -1 m is -1.00225 m at
/// DL = 4.75 mm; the reach is longer or shorter by less than DL/2 at each end).
inline Box open_sections(const Scene& scene) {
  return lattice_box({{scene.channel->x_in(), 0}, {scene.channel->x_out(), 1}}, scene.mps.DL);
}

/// One line per solid rectangle whose faces are not on the lattice mid-lines (what the particles
/// represent differs from the scene by more than DL/100), for the run to warn about.
std::vector<std::string> off_lattice_walls(const Scene& scene);

}  // namespace mps
