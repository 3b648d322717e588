#include "compare/run_results.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "compare/csv_table.hpp"
#include "compare/errors.hpp"

namespace compare {
namespace {

RunInfo read_info(const std::string& dir, const mps::Scene& scene) {
  const std::string path = dir + "/run.json";
  std::ifstream in(path);
  if (!in) throw CompareError(path, "(file)", "the run record of a run directory (not found: is " + dir + " a run of mps run or scripts/foam_run?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw CompareError(path, "(file)", std::string("JSON (") + e.what() + ")");
  }
  if (!j.is_object()) throw CompareError(path, "(file)", "a JSON object, the run record");
  auto need = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw CompareError(path, key, "a key of run.json (docs/design.md)");
    return j.at(key);
  };
  auto text = [&](const char* key) {
    const auto& v = need(key);
    if (!v.is_string()) throw CompareError(path, key, "a string, got " + v.dump());
    return v.get<std::string>();
  };
  auto number = [&](const char* key) {
    const auto& v = need(key);
    if (!v.is_number()) throw CompareError(path, key, "a number, got " + v.dump());
    return v.get<Real>();
  };
  RunInfo r;
  r.dir = dir;
  r.method = text("method");
  r.label = r.method;
  r.scene = text("scene");
  r.status = text("status");
  r.reason = j.contains("reason") && j["reason"].is_string() ? j["reason"].get<std::string>() : std::string();
  if (r.scene != scene.name)
    throw CompareError(path, "scene", "a run of scene \"" + scene.name + "\" (" + scene.file + "), got a run of \"" + r.scene + "\"");
  // the same flow: a run of a changed scene under the same name is not a run of this one
  const std::string flow = mps::flow_hash(scene);
  if (j.contains("flow_hash") && j["flow_hash"].is_string() && j["flow_hash"].get<std::string>() != flow)
    throw CompareError(path, "flow_hash", "a run of the flow " + scene.file + " describes (flow hash " + flow + "), got a run of \"" + r.scene +
                                              "\" with flow hash " + j["flow_hash"].get<std::string>() +
                                              ": the names match, the scenes do not (geometry, fluid, inflow, outflow or sampling differ)");
  if (r.status == "diverged" || r.status == "failed")
    throw CompareError(path, "status", "a completed run, got \"" + r.status + "\"" + (r.reason.empty() ? "" : " (" + r.reason + ")"));
  if (r.status == "running")
    throw CompareError(path, "status", "a completed run, got \"running\" (still running, or killed without a record)");
  r.resolution = number("resolution");
  if (j.contains("cells")) r.size = static_cast<long>(number("cells")), r.size_kind = "cells";
  else r.size = static_cast<long>(number("particles")), r.size_kind = "particles";
  r.workers = j.contains("threads") ? static_cast<int>(number("threads")) : j.contains("ranks") ? static_cast<int>(number("ranks")) : 1;
  r.wall_seconds = number("wall_seconds");
  r.time_reached = number("time_reached");
  const nlohmann::json* steady = j.contains("steady_at") ? &j["steady_at"] : nullptr;
  if (!steady && j.contains("hydraulics") && j["hydraulics"].contains("steady_at")) steady = &j["hydraulics"]["steady_at"];
  if (steady && steady->is_number()) r.steady_at = steady->get<Real>();
  return r;
}

/// Groups rows (t, key, ...) into times and sorted keys; value(row) gives the sample.
template <class F>
void group(const std::vector<Real>& t, const std::vector<Real>& key, std::vector<Real>& keys, Series& s, F&& value) {
  std::map<Real, std::map<Real, Real>> by_time;
  std::map<Real, int> seen;
  for (std::size_t r = 0; r < t.size(); ++r) {
    by_time[t[r]][key[r]] = value(r);
    seen[key[r]] = 0;
  }
  keys.clear();
  for (auto& [k, _] : seen) keys.push_back(k);
  for (auto& [time, row] : by_time) {
    s.t.push_back(time);
    std::vector<Real> v(keys.size(), std::nan(""));
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (auto it = row.find(keys[i]); it != row.end()) v[i] = it->second;
    s.value.push_back(std::move(v));
  }
}

bool near(Real a, Real b) { return std::abs(a - b) < 1e-6; }

}  // namespace

RunResults read_run(const std::string& dir, const mps::Scene& scene) {
  if (!scene.sampling) throw CompareError(scene.file, "sampling", "a sampling block (the stations and sections to compare)");
  RunResults r;
  r.info = read_info(dir, scene);

  const CsvTable surface = CsvTable::read(dir + "/surface.csv");
  const auto& eta = surface.column("eta");
  group(surface.column("t"), surface.column("x"), r.surface.x, r.surface.eta, [&](std::size_t k) { return eta[k]; });
  if (r.surface.eta.t.empty()) throw CompareError(surface.path(), "(rows)", "samples of the water surface, got none");
  const auto& sa = *scene.sampling;
  if (sa.stations) {
    const Real lo = r.surface.x.front(), hi = r.surface.x.back();
    if (lo > sa.stations_from + 1e-6 || hi < sa.stations_to - 1e-6)
      throw CompareError(surface.path(), "x", "the scene's stations " + fmt(sa.stations_from) + " to " + fmt(sa.stations_to) +
                                                  " m, got " + fmt(lo) + " to " + fmt(hi) + " m");
  }

  const CsvTable sections = CsvTable::read(dir + "/sections.csv");
  const auto &t = sections.column("t"), &xs = sections.column("x"), &ys = sections.column("y");
  const auto &alpha = sections.column("alpha"), &u = sections.column("u"), &p = sections.column("p");
  for (const Real x : sa.sections) {
    std::vector<std::size_t> rows;
    for (std::size_t k = 0; k < xs.size(); ++k)
      if (near(xs[k], x)) rows.push_back(k);
    if (rows.empty()) {
      std::map<Real, int> have;
      for (const Real v : xs) have[v] = 0;
      std::string list;
      for (auto& [v, _] : have) list += (list.empty() ? "" : ", ") + fmt(v);
      throw CompareError(sections.path(), "x", "the scene's section x = " + fmt(x) + " m (the run has: " + list + ")");
    }
    SectionSamples s;
    s.x = x;
    std::vector<Real> tr, yr;
    for (const std::size_t k : rows) tr.push_back(t[k]), yr.push_back(ys[k]);
    auto pick = [&](const std::vector<Real>& col, Series& out) {
      group(tr, yr, s.y, out, [&](std::size_t k) { return col[rows[k]]; });
    };
    pick(alpha, s.alpha);
    pick(u, s.u);
    pick(p, s.p);
    r.sections.push_back(std::move(s));
  }
  return r;
}

}  // namespace compare
