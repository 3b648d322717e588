#include "mps/scene_keys.hpp"

#include <algorithm>
#include <cstdio>

#include "mps/models/builtin.hpp"
#include "mps/operators/weight_function.hpp"

namespace mps {

std::string format_number(Real v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string Range::text() const {
  if (lo == -inf && hi == inf) return "a finite number";
  if (hi == inf) return std::string("a number ") + (lo_open ? "> " : ">= ") + format_number(lo);
  if (lo == -inf) return std::string("a number ") + (hi_open ? "< " : "<= ") + format_number(hi);
  return "a number in " + std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
}

namespace {

using nlohmann::json;
using K = KeyType;

SceneKey number(std::string key, Range r, std::string unit, json def, std::string sentence, std::string def_text = {}) {
  return {std::move(key), K::number, r, std::move(unit), std::move(def), std::move(def_text), std::move(sentence), {}, {}};
}
SceneKey whole(std::string key, Range r, json def, std::string sentence) {
  return {std::move(key), K::whole_number, r, "(a whole number)", std::move(def), {}, std::move(sentence), {}, {}};
}
SceneKey flag(std::string key, bool def, std::string sentence) {
  return {std::move(key), K::boolean, {}, {}, def, {}, std::move(sentence), {}, {}};
}
SceneKey text(std::string key, json def, std::string sentence) {
  return {std::move(key), K::text, {}, {}, std::move(def), {}, std::move(sentence), {}, {}};
}
SceneKey names(std::string key, std::vector<std::string> n, json def, std::string sentence) {
  return {std::move(key), K::choice, {}, {}, std::move(def), {}, std::move(sentence), std::move(n), {}};
}
SceneKey model(std::string key, std::string family, json def, std::string sentence, std::string def_text = {}) {
  return {std::move(key), K::choice, {}, {}, std::move(def), std::move(def_text), std::move(sentence), {}, std::move(family)};
}
SceneKey point(std::string key, Range r, std::string unit, std::string sentence) {
  return {std::move(key), K::point, r, std::move(unit), nullptr, {}, std::move(sentence), {}, {}};
}
SceneKey block(std::string key, std::string sentence) { return {std::move(key), K::block, {}, {}, nullptr, {}, std::move(sentence), {}, {}}; }
SceneKey list(std::string key, std::string sentence) { return {std::move(key), K::list, {}, {}, nullptr, {}, std::move(sentence), {}, {}}; }

std::vector<SceneKey> box(const std::string& key, const std::string& what) {
  return {point(key + ".min", any_number, "m", "the lower-left corner of " + what),
          point(key + ".max", any_number, "m", "the upper-right corner of " + what)};
}

std::vector<SceneKey> flow_keys() {
  std::vector<SceneKey> k = {
      text("name", nullptr, "the scene's name: run folders, reports and the scene hash carry it"),
      text("description", "", "what the scene is and where its numbers come from"),
      point("gravity", any_number, "m/s^2", "the acceleration of gravity"),
      number("gravity_ramp_time", non_negative, "s", 0.0, "gravity rises smoothly from 0 over this time (0: from the start)"),
      block("settling", "a start-up phase whose drag -u/tau brings still water to rest (optional)"),
      number("settling.until", positive, "s", nullptr, "velocities are damped before this time"),
      number("settling.damping_time", positive, "s", nullptr, "tau of the drag"),
      block("fluid", "the liquid"),
      number("fluid.density", positive, "kg/m^3", nullptr, "rho0"),
      number("fluid.kinematic_viscosity", non_negative, "m^2/s", nullptr, "nu"),
      block("channel", "a channel with a sharp-edged rectangular weir, x = 0 at the weir's upstream face, y = 0 on the bed; it derives "
                       "the domain, the walls and the water at t = 0 (a scene gives either a channel or domain and geometry)"),
      number("channel.breadth", positive, "m", nullptr, "b: the 2D section carries q = Q / b"),
      number("channel.upstream_length", positive, "m (inflow section at x = -upstream_length)", nullptr, "the inflow section's distance upstream of the weir"),
      number("channel.downstream_length", positive, "m (outflow section at x = L + downstream_length)", nullptr,
             "the outflow section's distance downstream of the crest's end"),
      number("channel.height", positive, "m (top of the section above the bed)", nullptr, "the top of the section (open atmosphere)"),
      block("channel.weir", "the weir (a plain channel has none)"),
      number("channel.weir.height", positive, "m", nullptr, "P"),
      number("channel.weir.crest_length", positive, "m", nullptr, "L, the crest's length in the flow direction"),
      block("domain", "a closed tank's extent: particles leaving it stop the run"),
  };
  for (auto& b : box("domain", "the domain")) k.push_back(b);
  k.push_back(block("geometry", "a closed tank's water and solids"));
  k.push_back(list("geometry.fluid", "rectangles filled with water at t = 0"));
  for (auto& b : box("geometry.fluid[]", "a block of water")) k.push_back(b);
  k.push_back(list("geometry.walls", "solid rectangles (wall particles on their faces, ghost layers behind)"));
  for (auto& b : box("geometry.walls[]", "a solid")) k.push_back(b);
  for (auto& e : std::vector<SceneKey>{
           block("inflow", "a channel's upstream section: a fixed discharge"),
           number("inflow.discharge", positive, "m^3/s (Q over the breadth b)", nullptr, "Q"),
           number("inflow.initial_depth", positive, "m", nullptr, "the depth of the upstream reach at t = 0 (the flow sets its own depth)"),
           names("inflow.initial_flow", {"rest", "uniform"}, "rest",
                 "rest: the water starts still, the boundaries' velocities rise with the gravity ramp; uniform: each block of water "
                 "starts at q over its depth (with gravity_ramp_time 0)"),
           block("outflow", "a channel's downstream section"),
           names("outflow.type", {"tailwater", "free"}, nullptr, "tailwater: hold a level at the section; free: a free outfall"),
           number("outflow.depth", positive, "m (the tailwater level held at the outflow)", nullptr, "the tailwater level (type tailwater)"),
           number("outflow.initial_depth", positive, "m (downstream water at t = 0)", nullptr, "the downstream water at t = 0 (type free)"),
           block("sampling", "where both methods sample a channel"),
           block("sampling.stations", "water-surface stations from..to every spacing"),
           number("sampling.stations.from", any_number, "m", nullptr, "the first station's x (inside the channel)"),
           number("sampling.stations.to", any_number, "m", nullptr, "the last station's x (inside the channel, > from)"),
           number("sampling.stations.spacing", positive, "m", nullptr, "the stations' spacing"),
           list("sampling.sections", "x of the vertical sections on which u(y), v(y), p(y) and alpha(y) are written (inside the channel)"),
           number("sampling.upstream_station", any_number, "m (where the upstream depth is read)", nullptr,
                  "x of the upstream depth (< 0, inside the channel): steadiness and reports"),
           text("sampling.reference_condition", "", "the condition of the reference file this scene reproduces (free, modular_limit, submerged; compare --reference)"),
           point("sampling.averaging_window", Range{0, 1e9}, "s", "[t0, t1], t1 > t0, of compare's time averages (default: from 5 s before the steady state to the end)"),
           block("time", "the run's times"),
           number("time.end", positive, "s", nullptr, "the end time"),
           number("time.snapshot_interval", positive, "s", nullptr, "particle snapshots and VOF fields"),
           number("time.probe_interval", positive, "s", nullptr, "observer rows of probes.csv", "time.snapshot_interval"),
           flag("time.stop_when_steady", false, "a channel: stop once the upstream depth is steady"),
           block("output", "what the snapshots carry beyond the standard fields"),
           list("output.extra_fields", "\"free_surface\" (the flag), \"nu_t\" (the SPS eddy viscosity)"),
           block("observers", "what probes.csv records every probe interval"),
           block("observers.surge_front", "x of the 0.5 fluid-fraction crossing along a bed line"),
           point("observers.surge_front.from", any_number, "m", "the line's wet end"),
           point("observers.surge_front.to", any_number, "m", "the line's dry end"),
           block("observers.column_height", "y of the 0.5 crossing along a vertical line"),
           point("observers.column_height.from", any_number, "m", "the line's wet end"),
           point("observers.column_height.to", any_number, "m", "the line's dry end"),
           block("observers.pressure", "gauge pressures (Shepard-interpolated from the particles; 0 where no water lies within re)"),
           list("observers.pressure.points", "[x, y] of each gauge (m, inside the domain)"),
           block("observers.kinematics", "the largest speed and the kinetic energy ({})"),
       })
    k.push_back(std::move(e));
  return k;
}

std::vector<SceneKey> mps_keys() {
  std::vector<std::string> weights;
  for (const auto& [name, sentence] : weight_function_entries()) weights.push_back(name);
  return {
      block("mps", "the particle method"),
      number("mps.resolution", positive, "m (the particle spacing DL)", nullptr, "DL, the initial particle spacing (--resolution overrides it)"),
      names("mps.weight_function", weights, weights.front(), "w(r) of every MPS operator (operators/weight_function.hpp)"),
      number("mps.re_over_DL", Range{1.5, 8}, "", 3.5, "the support re = re_over_DL DL"),
      number("mps.free_surface_beta", Range{0.5, 1, false, true}, "", 0.97, "free surface where n* <= beta n0; semi-implicit: below the second row's n/n0 under a flat surface (0.919 hexagonal, 0.937 square)"),
      names("mps.lattice", {"square", "hexagonal"}, "square",
            "the start lattice of fluid, wall and ghost particles (hexagonal: closed tanks only)"),
      block("mps.pressure", "the pressure scheme and its options"),
      model("mps.pressure.scheme", "pressure_scheme", "weakly_compressible", "how pressure follows from the particles (schemes/)"),
      model("mps.pressure.surface_pressure", "surface_pressure", nullptr, "where p = 0 holds at the free surface",
            "particle (weakly compressible), edge (semi-implicit)"),
      names("mps.pressure.source", {"mixed", "number_density"}, "mixed",
            "semi-implicit: the Poisson source, the number-density error alone or mixed with the velocity divergence"),
      number("mps.pressure.relaxation", Range{0, 1}, "(weight of the number-density error in the mixed source)", 0.05,
             "semi-implicit, mixed source: gamma, the weight of the number-density error"),
      names("mps.pressure.divergence", {"mps", "number_density_rate"}, "mps",
            "semi-implicit, mixed source: the velocity divergence, the MPS operator or -(1/n0) Dn/Dt"),
      number("mps.pressure.tolerance", Range{0, 1e-2, true, true}, "(relative residual of the linear solve)", 1e-8,
             "semi-implicit: the relative residual |b - A p| / |b| of the linear solve"),
      whole("mps.pressure.max_iterations", Range{1, 1e6}, 2000, "semi-implicit: a solve that needs more stops the run as diverged"),
      names("mps.pressure.preconditioner", {"jacobi", "incomplete_factorisation", "amg"}, "jacobi", "semi-implicit: the Krylov solve's preconditioner, the diagonal, an incomplete factorisation (Cholesky for conjugate gradients, LU with threshold dropping for BiCGSTAB with the implicit pair term) or algebraic multigrid (hypre's BoomerAMG, one V-cycle per iteration), made afresh each solve"),
      flag("mps.pressure.clip_negative", true, "semi-implicit: tension is not sustained, p = max(p, 0)"),
      model("mps.pressure.gradient", "pressure_gradient", "toyota_2005", "semi-implicit: the pressure gradient (the weakly compressible scheme's is toyota_2005)"),
      names("mps.pressure.pair_term", {"implicit", "explicit"}, "implicit",
            "semi-implicit with toyota_2005: the divergence of the gradient's pair term in the Poisson matrix, or left to the next step"),
      block("mps.equation_of_state", "the weakly compressible scheme's equation of state"),
      model("mps.equation_of_state.type", "equation_of_state", nullptr, "the equation of state"),
      number("mps.equation_of_state.gamma", Range{1, 10}, "", 7.0, "the Tait exponent"),
      number("mps.equation_of_state.sound_speed", positive, "m/s (or \"auto\": 10 sqrt(2 g H))", nullptr,
             "c0, at least 10 sqrt(2 g H) for the scene's fluid height H (Mach 0.1); \"auto\": that least value rounded up to the mm/s"),
      flag("mps.equation_of_state.allow_low_sound_speed", false, "accept c0 < 10 sqrt(2 g H)"),
      flag("mps.equation_of_state.clip_negative", true, "tension is not sustained: p = max(p, 0)"),
      model("mps.viscosity", "viscosity", "laminar", "the viscous term"),
      block("mps.turbulence", "a turbulence closure"),
      model("mps.turbulence.model", "turbulence", nullptr, "the closure"),
      number("mps.turbulence.Cs", Range{0, 1, true, false}, "(Smagorinsky constant)", 0.12, "les_sps: the Smagorinsky constant"),
      number("mps.turbulence.CI", Range{0, 1}, "(SPS kinetic energy coefficient)", 0.0066, "les_sps: the SPS kinetic energy coefficient"),
      block("mps.collision", "a collision model: the block switches it on ({} for the defaults); without it, none"),
      model("mps.collision.model", "collision", "koshizuka_1998", "the collision model"),
      number("mps.collision.distance_over_DL", Range{0, 1, true, true}, "", 0.5, "alpha: pairs closer than alpha DL collide"),
      number("mps.collision.restitution", Range{0, 1}, "", 0.2, "e"),
      block("mps.shifting", "particle shifting: the block switches it on ({} for the defaults); without it, none"),
      model("mps.shifting.model", "shifting", "skillen_2013", "the shifting model"),
      number("mps.shifting.coefficient", Range{0, 10}, "", 2.0, "skillen_2013: A in D = A (re/2) U dt, U the particle's speed"),
      number("mps.shifting.most_over_travel", Range{0, 1}, "", 0.5, "skillen_2013: zeta, a shift is at most zeta U dt (the particle's travel in the step)"),
      block("mps.time_step", "the adaptive time step's limits"),
      number("mps.time_step.cfl", Range{0, 1, true, false}, "", 0.2, "dt <= cfl DL / (c0 + u_max); semi-implicit: cfl DL / u_max"),
      number("mps.time_step.viscous_number", Range{0, 0.5, true, false}, "", 0.125, "laminar: dt <= viscous_number DL^2 / nu"),
      number("mps.time_step.viscous_hold_over_DL", Range{0, 0.5}, "", 0.1,
             "each particle's viscous and SPS accelerations are held over the steps in which none of its pairs changes its separation by more than twice this many DL since they were evaluated (docs/method.md, held viscous forces); 0: evaluated every step"),
      number("mps.time_step.force_number", Range{0, 1, true, false}, "", 0.25, "dt <= force_number sqrt(DL / |a|_max)",
             "0.25; 0.1 with the semi-implicit scheme"),
      number("mps.time_step.min_dt", positive, "s", 1e-9, "a smaller dt is a collapse"),
      number("mps.time_step.fixed_dt", positive, "s (the time step every step takes)", nullptr,
             "every step takes it (stability campaigns); a step whose limits fall below it stops the run", "none (adaptive)"),
      block("mps.health", "the run's health checks"),
      number("mps.health.max_density_ratio", Range{1, 3, true, false}, "", 1.3, "n / n0 above this is a blow-up"),
      number("mps.checkpoint_interval", positive, "s of wall-clock time", 300.0, "wall-clock seconds between checkpoints"),
      whole("mps.storage_particles", Range{0, 1e8}, 10000, "the pool that the outflow fills and the inflow draws from"),
      whole("mps.max_particles", Range{1, 1e12}, 2000000, "fluid, wall, ghost and pool particles a scene may build (a guard before allocation)"),
  };
}

std::vector<SceneKey> foam_keys() {
  std::vector<SceneKey> k = {
      block("foam", "the interFoam side (foam_cases/)"),
      number("foam.cell_size", positive, "m", nullptr, "the base cell size, at most a quarter of the section (--cell-size overrides it and scales the refinement)"),
      list("foam.refinement", "boxes of finer cells, each overlapping the domain"),
  };
  for (auto& b : box("foam.refinement[]", "a refinement box")) k.push_back(b);
  for (auto& e : std::vector<SceneKey>{
           number("foam.refinement[].cell_size", positive, "m (no larger than foam.cell_size)", nullptr, "the cell size inside the box"),
           list("foam.vents", "air vents: the wall edges inside each box are open to the atmosphere's air, as a vent pipe aerates a nappe that the section's side walls would seal (water may not leave there)"),
       })
    k.push_back(std::move(e));
  for (auto& b : box("foam.vents[]", "a vent: the wall edges it contains")) k.push_back(b);
  for (auto& e : std::vector<SceneKey>{
           names("foam.turbulence", {"laminar", "kOmegaSST"}, "laminar", "interFoam's momentum transport"),
           number("foam.max_courant", Range{0, 5, true, false}, "", 0.5, "maxCo"),
           number("foam.max_alpha_courant", Range{0, 5, true, false}, "", 0.5, "maxAlphaCo"),
           number("foam.max_dt", positive, "s", 0.01, "maxDeltaT"),
           block("foam.air", "the gas phase (the particle method has none)"),
           number("foam.air.density", positive, "kg/m^3", 1.204, "air at 20 C"),
           number("foam.air.kinematic_viscosity", positive, "m^2/s", 1.516e-5, "air at 20 C"),
           number("foam.surface_tension", non_negative, "N/m", 0.0728, "water-air"),
       })
    k.push_back(std::move(e));
  return k;
}

std::vector<SceneKey> all_keys() {
  std::vector<SceneKey> k = flow_keys();
  for (auto&& part : {mps_keys(), foam_keys()})
    for (const SceneKey& e : part) k.push_back(e);
  return k;
}

std::string default_text(const SceneKey& k) {
  if (!k.def_text.empty()) return k.def_text;
  if (k.def.is_null()) return k.type == K::block || k.type == K::list ? "" : "required";
  if (k.def.is_number()) return format_number(k.def.get<Real>());
  if (k.def.is_string()) return k.def.get<std::string>().empty() ? "\"\"" : k.def.get<std::string>();
  return k.def.dump();
}

std::string type_text(const SceneKey& k, const Models& models) {
  switch (k.type) {
    case K::number: return k.range.text() + (k.unit.empty() || k.unit[0] == '(' ? "" : " " + k.unit.substr(0, k.unit.find(' ')));
    case K::whole_number: return "a whole number in [" + format_number(k.range.lo) + ", " + format_number(k.range.hi) + "]";
    case K::boolean: return "true or false";
    case K::text: return "a string";
    case K::point: return "[x, y]" + (k.unit.empty() ? "" : " (" + k.unit + ")");
    case K::block: return "block";
    case K::list: return "list";
    case K::choice: {
      std::string s;
      for (const auto& n : choice_names(k, models)) s += (s.empty() ? "" : ", ") + ("`" + n + "`");
      return s;
    }
  }
  return {};
}

}  // namespace

const std::vector<SceneKey>& scene_keys() {
  static const std::vector<SceneKey> keys = all_keys();  // a constant table, built once
  return keys;
}

const SceneKey* find_scene_key(std::string_view dotted) {
  std::string key;  // [n] -> []
  for (std::size_t i = 0; i < dotted.size(); ++i) {
    key += dotted[i];
    if (dotted[i] == '[') {
      while (i + 1 < dotted.size() && dotted[i + 1] != ']') ++i;
    }
  }
  for (const SceneKey& k : scene_keys())
    if (k.key == key) return &k;
  return nullptr;
}

std::vector<std::string> choice_names(const SceneKey& k, const Models& m) {
  if (k.family.empty()) return k.names;
  std::vector<std::string> names;
  m.each_family([&](const std::string& family, const auto& registry) {
    if (family == k.family) names = registry.names();
  });
  return names;
}

std::string scene_keys_markdown(const Models& models) {
  std::string md =
      "# Scene keys\n\n"
      "Every key a scene file takes, with the values it accepts and its default, generated from the table in "
      "`mps/scene_keys.cpp` and the model registries of `mps/models/builtin.cpp` by `build/bin/mps keys` (a test fails when this "
      "file is not its output). `mps scene FILE` prints a scene with every key it takes filled in. A key not in this table is an "
      "error; a block's keys apply only where the block does (the semi-implicit keys of `mps.pressure` with "
      "`scheme = semi_implicit`, `foam` for the VOF side). Lists index their elements as `[]`.\n";
  // a table per block in the order of first appearance; top-level values in the first
  std::vector<std::pair<std::string, std::string>> sections;
  for (const SceneKey& k : scene_keys()) {
    const bool nested = k.key.find_first_of(".[") != std::string::npos;
    const std::string section = nested || k.type == K::block || k.type == K::list ? k.key.substr(0, k.key.find_first_of(".[")) : "";
    auto it = std::find_if(sections.begin(), sections.end(), [&](const auto& e) { return e.first == section; });
    if (it == sections.end()) it = sections.insert(sections.end(), {section, ""});
    it->second += "| `" + k.key + "` | " + type_text(k, models) + " | " + default_text(k) + " | " + k.sentence + " |\n";
  }
  for (const auto& [section, rows] : sections)
    md += "\n## " + (section.empty() ? std::string("Top level") : "`" + section + "`") +
          "\n\n| key | accepts | default | meaning |\n|---|---|---|---|\n" + rows;
  md += "\n## Models\n\nThe models each family registers, by the name a scene gives (`mps/models/builtin.cpp`).\n\n"
        "| family | name | model |\n|---|---|---|\n";
  for (const auto& [name, sentence] : weight_function_entries()) md += "| weight_function | `" + name + "` | " + sentence + " |\n";
  models.each_family([&](const std::string& family, const auto& registry) {
    for (const auto& e : registry.entries()) md += "| " + family + " | `" + e.name + "` | " + e.sentence + " |\n";
  });
  return md;
}

}  // namespace mps
