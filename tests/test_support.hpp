#pragma once
// Helpers shared by the tests: scene files of the repository, a scratch directory, lattices.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <nlohmann/json.hpp>
#include <string>

#include "mps/scene.hpp"

namespace mps::test {

inline std::string source_path(const std::string& rel) { return std::string(WEIRLAB_SOURCE_DIR) + "/" + rel; }

inline std::string scratch_dir(const std::string& name) {
  const std::string d = std::string(WEIRLAB_TEST_TMP) + "/" + name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace mps::test

#include <sstream>
#include <vector>

namespace mps::test {

/// A numeric CSV with a header row; lines starting with '#' are comments.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string& name) const {
    for (std::size_t c = 0; c < columns.size(); ++c)
      if (columns[c] == name) {
        std::vector<double> out;
        for (const auto& r : rows) out.push_back(r[c]);
        return out;
      }
    throw std::runtime_error("no column " + name);
  }
};

inline Table read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Table t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.columns.empty()) { t.columns = cells; continue; }
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(std::stod(c));
    t.rows.push_back(row);
  }
  return t;
}

/// A full square lattice of (2K + 1)^2 points DL apart around (x0, y0); `interior` are the
/// points with the whole kernel support inside it; `neighbours` by brute force (r < re, j != i).
struct Lattice {
  std::vector<double> x, y;
  std::vector<int> interior;
  std::vector<std::vector<int>> neighbours;
};

inline Lattice make_lattice(double DL, double re, int K, double x0, double y0) {
  Lattice L;
  for (int j = -K; j <= K; ++j)
    for (int i = -K; i <= K; ++i) {
      L.x.push_back(x0 + i * DL);
      L.y.push_back(y0 + j * DL);
      if (std::max(std::abs(i), std::abs(j)) * DL + re < K * DL) L.interior.push_back(static_cast<int>(L.x.size()) - 1);
    }
  const int n = static_cast<int>(L.x.size());
  L.neighbours.resize(n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double dx = L.x[b] - L.x[a], dy = L.y[b] - L.y[a];
      if (a != b && dx * dx + dy * dy < re * re) L.neighbours[a].push_back(b);
    }
  return L;
}

/// Linear interpolation of y(x) at xq (x increasing); NaN outside the range.
inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  for (std::size_t k = 1; k < x.size(); ++k)
    if (x[k] >= xq && x[k - 1] <= xq) return y[k - 1] + (y[k] - y[k - 1]) * (xq - x[k - 1]) / (x[k] - x[k - 1]);
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mps::test

#include <map>
#include <memory>

#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "mps/run.hpp"

namespace mps::test {

/// A shipped scene run once per test process (the validation tests read its outputs).
struct SceneRun {
  Scene scene;
  std::string dir;
  RunExit status;
};

inline const SceneRun& run_once(const std::string& scene_file, const std::string& name) {
  static std::map<std::string, std::unique_ptr<SceneRun>> runs;
  auto& r = runs[name];
  if (!r) {
    r = std::make_unique<SceneRun>(SceneRun{read_scene_file(source_path(scene_file)), scratch_dir(name), run_error});
    r->status = run(r->scene, {r->dir, 0, false, false});
  }
  return *r;
}

/// Time-mean of each pressure probe from 0.4 s after the settling drag has stopped to the end
/// (NaN for a probe with fewer than 20 rows there).
inline std::vector<double> settled_pressures(const SceneRun& run) {
  const Table t = read_csv(run.dir + "/probes.csv");
  const double settled = run.scene.settling.until + 0.4;
  const auto time = t.column("t");
  std::vector<double> means;
  for (std::size_t k = 0; k < run.scene.observers.pressure_points.size(); ++k) {
    const auto p = t.column("p" + std::to_string(k));
    double sum = 0;
    int count = 0;
    for (std::size_t r = 0; r < time.size(); ++r)
      if (time[r] >= settled) { sum += p[r]; ++count; }
    means.push_back(count >= 20 ? sum / count : std::numeric_limits<double>::quiet_NaN());
  }
  return means;
}

/// The still water's level: the top face of the rows the start lattice filled in the scene's
/// first fluid block (lattice.hpp, filled_faces), where the weight of the water above puts
/// p = 0. The block's own top only on the square lattice; the hexagonal rows hold 0.1005 m of
/// water in the tank's 0.1 m block at DL = 4 and 2 mm, 4.8 Pa more at every depth.
inline double still_water_level(const SceneRun& run) {
  const Box& b = run.scene.fluid_blocks.at(0);
  return run.scene.start_lattice().filled_faces(b.min.y, b.max.y).second;
}

/// The largest particle speed in the probe log from 0.4 s after the settling drag has stopped
/// to the end (the still-water check: below 1% of sqrt(g h)).
inline double settled_max_speed(const SceneRun& run) {
  const Table t = read_csv(run.dir + "/probes.csv");
  const double settled = run.scene.settling.until + 0.4;
  const auto time = t.column("t"), speed = t.column("max_speed");
  double max_speed = 0;
  for (std::size_t r = 0; r < time.size(); ++r)
    if (time[r] >= settled) max_speed = std::max(max_speed, speed[r]);
  return max_speed;
}

/// RMS relative deviation of a probe column from a Martin & Moyce (1952) table (scenes/reference/),
/// the simulated time and length scaled to the table's variables, over the rows with time <= t_max
/// that the run covers; `points` is how many rows were used.
inline double martin_moyce_rms(const SceneRun& run, const std::string& ref_file, const std::string& column, double time_scale,
                               double length_scale, double t_max, int* points) {
  const Table ref = read_csv(source_path("scenes/reference/" + ref_file));
  const Table sim = read_csv(run.dir + "/probes.csv");
  std::vector<double> T, Z;
  for (double t : sim.column("t")) T.push_back(t * time_scale);
  for (double z : sim.column(column)) Z.push_back(z / length_scale);
  double sum = 0;
  int n = 0;
  for (const auto& row : ref.rows) {
    if (row[0] > t_max) continue;
    const double z = interpolate(T, Z, row[0]);
    if (std::isnan(z)) continue;
    sum += std::pow((z - row[1]) / row[1], 2);
    ++n;
  }
  *points = n;
  return n > 0 ? std::sqrt(sum / n) : std::numeric_limits<double>::quiet_NaN();
}

/// The dam-break checks of either pressure scheme. Martin & Moyce's surge front Z = z/a against
/// T = t sqrt(2g/a): within 10% RMS of Table 2 for T <= 3 (all 13 rows covered).
inline void expect_front_follows_martin_moyce(const SceneRun& run) {
  const double a = run.scene.fluid_blocks[0].width(), g = 9.81;
  int n = 0;
  const double rms = martin_moyce_rms(run, "martin_moyce_1952_n2_2_a2.25in_front_table2.csv", "front_x", std::sqrt(2 * g / a), a, 3.0, &n);
  EXPECT_EQ(n, 13);  // every Table 2 point with T <= 3
  EXPECT_LE(rms, 0.10) << "RMS relative deviation of Z(T)";
  ::testing::Test::RecordProperty("front_rms", std::to_string(rms));
}

/// Their residual column H = h/(2a) against tau = t sqrt(g/a) during the collapse: within 3% RMS
/// of Table 6 over its 9 rows with tau <= 2. Later the residual layer of a 2D model of the ideal
/// collapse drains more slowly than the experiment's, in either method (docs/validation.md).
inline void expect_early_collapse_follows_martin_moyce(const SceneRun& run) {
  const double a = run.scene.fluid_blocks[0].width(), g = 9.81;
  int n = 0;
  const double rms = martin_moyce_rms(run, "martin_moyce_1952_n2_2_a2.25in_height_table6.csv", "column_height", std::sqrt(g / a),
                                      2 * a, 2.0, &n);
  EXPECT_EQ(n, 9);  // every Table 6 point with tau <= 2
  EXPECT_LE(rms, 0.03) << "RMS relative deviation of H(tau) from Table 6 over tau <= 2: " << rms << " over " << n << " points";
  ::testing::Test::RecordProperty("early_height_rms", std::to_string(rms));
}

/// A shipped scene with its JSON changed by `patch` (a scheme variant), run once per test process.
template <class Patch>
const SceneRun& run_variant_once(const std::string& scene_file, const std::string& name, Patch&& patch) {
  static std::map<std::string, std::unique_ptr<SceneRun>> runs;
  auto& r = runs[name];
  if (!r) {
    std::ifstream in(source_path(scene_file));
    nlohmann::json j = nlohmann::json::parse(in);
    patch(j);
    r = std::make_unique<SceneRun>(SceneRun{parse_scene(j, source_path(scene_file)), scratch_dir(name), run_error});
    r->status = run(r->scene, {r->dir, 0, false, false});
  }
  return *r;
}

/// The semi-implicit variant of a weakly compressible scene: the pressure block in place of the
/// equation of state and a free-surface beta that flags the first row alone, everything else as shipped.
inline void semi_implicit(nlohmann::json& j) {
  j["mps"].erase("equation_of_state");
  j["mps"]["pressure"] = {{"scheme", "semi_implicit"}};
  j["mps"]["free_surface_beta"] = 0.9;  // below the second row's n/n0 (0.919 hexagonal, 0.937 square; scene.cpp)
}

}  // namespace mps::test
