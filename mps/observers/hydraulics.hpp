#pragma once
// The hydraulics of a channel run, from its probe rows (docs/method.md, "Samples and steadiness"; foam_cases/collect.py and
// scripts/weir_report.py use the same definitions):
//   steady      the upstream depth averaged over the last 5 s differs from its average over the
//               5 s before by less than 0.5 mm: the mean level no longer drifts (particle noise
//               and a seiche about the mean are averaged out);
//   summary     over the last 5 s: the mean and range of the upstream depth, and the discharges
//               q_in = d(volume_in)/dt and q_out = d(volume_out)/dt per unit breadth, each the
//               least-squares slope of the cumulative volume.
#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mps/types.hpp"

namespace mps {

constexpr Real steady_window = 5.0;   // s
constexpr Real steady_drift = 0.0005;  // m

using ProbeRows = std::span<const std::vector<Real>>;

/// Column index of `name` in the probe columns, or -1.
inline int probe_column(const std::vector<std::string>& columns, const std::string& name) {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

/// Whether the rows (time in column 0, the last row the newest) end in a steady state.
inline bool is_steady(ProbeRows rows, int depth_col) {
  if (rows.empty() || depth_col < 0) return false;
  const Real t = rows.back()[0];
  if (t - rows.front()[0] < 2 * steady_window) return false;
  Real sa = 0, sb = 0;
  int na = 0, nb = 0;
  for (auto it = rows.rbegin(); it != rows.rend() && (*it)[0] > t - 2 * steady_window; ++it)
    if ((*it)[0] > t - steady_window) sa += (*it)[depth_col], ++na;
    else sb += (*it)[depth_col], ++nb;
  return na > 0 && nb > 0 && std::abs(sa / na - sb / nb) < steady_drift;
}

/// The first time at which the rows were steady, or -1 (a restarted run finds its steady time again).
inline Real first_steady_time(ProbeRows rows, int depth_col) {
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (is_steady(rows.first(k + 1), depth_col)) return rows[k][0];
  return -1;
}

struct ChannelHydraulics {
  Real t0 = 0, t1 = 0;  // the averaging window
  Real upstream_depth = 0, upstream_depth_min = 0, upstream_depth_max = 0;
  Real q_in = 0, q_out = 0;  // m^2/s
};

/// Least-squares slope of column `col` against time over rows with t >= t0.
inline Real probe_slope(ProbeRows rows, int col, Real t0) {
  Real st = 0, sv = 0, stt = 0, stv = 0;
  int n = 0;
  for (const auto& r : rows)
    if (r[0] >= t0) st += r[0], sv += r[col], stt += r[0] * r[0], stv += r[0] * r[col], ++n;
  const Real den = n * stt - st * st;
  return n > 1 && den > 0 ? (n * stv - st * sv) / den : Real(0);
}

/// The summary over the last steady_window seconds; nothing without the channel columns.
inline std::optional<ChannelHydraulics> channel_hydraulics(const std::vector<std::string>& columns, ProbeRows rows) {
  const int h = probe_column(columns, "upstream_depth"), vin = probe_column(columns, "volume_in"),
            vout = probe_column(columns, "volume_out");
  if (rows.size() < 2 || h < 0 || vin < 0 || vout < 0) return std::nullopt;
  ChannelHydraulics s;
  s.t1 = rows.back()[0];
  s.t0 = std::max(rows.front()[0], s.t1 - steady_window);
  Real sum = 0;
  int n = 0;
  s.upstream_depth_min = s.upstream_depth_max = rows.back()[h];
  for (const auto& r : rows)
    if (r[0] >= s.t0) {
      sum += r[h], ++n;
      s.upstream_depth_min = std::min(s.upstream_depth_min, r[h]);
      s.upstream_depth_max = std::max(s.upstream_depth_max, r[h]);
    }
  s.upstream_depth = sum / n;
  s.q_in = probe_slope(rows, vin, s.t0);
  s.q_out = probe_slope(rows, vout, s.t0);
  return s;
}

}  // namespace mps
