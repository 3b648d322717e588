#pragma once
// Basic types of the WC-MPS solver: 2D, SI units, double precision.
#include <cstdint>

namespace mps {

using Real = double;
inline constexpr int dim = 2;  // d in the MPS operators

struct Vec2 {
  Real x = 0, y = 0;
  Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(Real s, Vec2 a) { return {s * a.x, s * a.y}; }

/// Particle kinds as written to the `kind` field (docs/design.md, "Particle output"; 3 and 4 are the
/// buffer particles of open boundaries).
enum class Kind : std::uint8_t { fluid = 0, wall = 1, ghost = 2, inflow = 3, outflow = 4 };

/// What moves a particle of the fluid set: the scheme (fluid), or an open boundary that
/// prescribes its velocity and pressure (boundaries/inflow.hpp, outflow.hpp).
enum class Role : std::uint8_t { fluid = 0, inflow = 1, outflow = 2 };

/// Axis-aligned rectangle [min, max].
struct Box {
  Vec2 min, max;
  bool contains(Real x, Real y) const { return x >= min.x && x <= max.x && y >= min.y && y <= max.y; }
  bool strictly_contains(Real x, Real y) const { return x > min.x && x < max.x && y > min.y && y < max.y; }
  Real width() const { return max.x - min.x; }
  Real height() const { return max.y - min.y; }
};

}  // namespace mps
