#include "compare/time_average.hpp"

#include <cmath>
#include <cstdio>

#include "compare/errors.hpp"
#include "mps/observers/hydraulics.hpp"

namespace compare {

Window averaging_window(const mps::Scene& scene, const RunInfo& run, const Series& samples) {
  char buf[256];
  Window w;
  if (scene.sampling && scene.sampling->averaging_window) {
    w = {scene.sampling->averaging_window->first, scene.sampling->averaging_window->second, "scene"};
  } else {
    if (!run.steady_at)
      throw CompareError(run.dir + "/run.json", "steady_at",
                         "a steady state to average over; the run never became steady (it reached t = " +
                             std::to_string(run.time_reached) + " s) and " + scene.file +
                             " names no sampling.averaging_window [t0, t1]");
    w = {std::max(Real(0), *run.steady_at - mps::steady_window), run.time_reached, "steady"};
  }
  const Real t_first = samples.t.empty() ? 0 : samples.t.front(), t_last = samples.t.empty() ? 0 : samples.t.back();
  if (samples.t.empty() || t_last < w.t1 - 1e-6 || t_first > w.t0 + 1e-6) {
    std::snprintf(buf, sizeof buf, "samples covering the averaging window %g-%g s (%s), got %g-%g s", w.t0, w.t1, w.source.c_str(),
                  t_first, t_last);
    throw CompareError(run.dir + "/surface.csv", "t", buf);
  }
  return w;
}

Averaged time_average(const Series& s, const Window& w) {
  const std::size_t n = s.value.empty() ? 0 : s.value.front().size();
  Averaged a{std::vector<Real>(n, 0), std::vector<Real>(n, 0), std::vector<int>(n, 0)};
  for (std::size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] >= w.t0 - 1e-9 && s.t[k] <= w.t1 + 1e-9)
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.value[k][i])) a.mean[i] += s.value[k][i], ++a.count[i];
  for (std::size_t i = 0; i < n; ++i) a.mean[i] = a.count[i] ? a.mean[i] / a.count[i] : std::nan("");
  for (std::size_t k = 0; k < s.t.size(); ++k)
    if (s.t[k] >= w.t0 - 1e-9 && s.t[k] <= w.t1 + 1e-9)
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.value[k][i])) a.std[i] += (s.value[k][i] - a.mean[i]) * (s.value[k][i] - a.mean[i]);
  for (std::size_t i = 0; i < n; ++i) a.std[i] = a.count[i] ? std::sqrt(a.std[i] / a.count[i]) : std::nan("");
  return a;
}

}  // namespace compare
