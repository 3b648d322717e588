#pragma once
// The channel samples of a scene's `sampling` block, every probe interval, in the files the VOF
// side writes too (foam_cases/collect.py), so compare/ reads both alike:
//
//   surface.csv   t, x, eta: the water-surface elevation at each station, the 0.5 crossing of
//                 the kernel-smoothed fluid fraction (fluid_fraction.hpp) walking down the
//                 vertical line from the top of the section to the bed or crest (the definition
//                 a VOF alpha = 0.5 surface uses)
//   sections.csv  t, x, y, alpha, u, v, p: on each section, points DL/2 apart from the bed or
//                 crest to the top; alpha the fluid fraction, u, v, p interpolated from the
//                 fluid particles by linear moving least squares (mls.hpp: exact for a linear
//                 field, also beside the bed and the surface; NaN where alpha = 0)
#include <string>

#include "mps/io/probe_log.hpp"
#include "mps/solver.hpp"

namespace mps {

class ChannelSampler {
 public:
  ChannelSampler(const Scene& scene, const std::string& dir);
  bool active() const { return active_; }
  void sample(const Solver& solver);
  void write() const;
  void load_until(Real t);

 private:
  Real solid_top_(Real x) const;  // the bed or the crest under x
  const Scene& scene_;
  bool active_ = false;
  ProbeLog surface_, sections_;
};

}  // namespace mps
