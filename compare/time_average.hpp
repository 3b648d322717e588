#pragma once
// Time averages over the steady window, with the temporal standard deviation beside each
// average, so that unsteadiness (a seiche, particle noise) is not mistaken for disagreement.
//
//   window    the scene's sampling.averaging_window if it names one; else from 5 s before the
//             run's recorded steady time (the 5 s whose mean passed the steady test,
//             mps/observers/hydraulics.hpp) to the end of the run;
//   mean_i  = 1/K sum_k v_k,i      std_i = sqrt( 1/K sum_k (v_k,i - mean_i)^2 )
// over the K samples in the window where v_k,i is a number (a dry station gives NaN samples).
#include <string>
#include <vector>

#include "compare/run_results.hpp"

namespace compare {

struct Window {
  Real t0 = 0, t1 = 0;
  std::string source;  // "scene" or "steady"
};

/// The averaging window of a run; a CompareError when there is none (never steady, no scene window)
/// or when the run does not cover it.
Window averaging_window(const mps::Scene& scene, const RunInfo& run, const Series& samples);

struct Averaged {
  std::vector<Real> mean, std;
  std::vector<int> count;  // samples averaged at each position
};

Averaged time_average(const Series& s, const Window& w);

}  // namespace compare
