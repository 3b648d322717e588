#pragma once
// A scene file (JSON) read into a typed, validated Scene (after deal.II's Data_Storage: every
// key has a type, a range and a sentence; an unknown key is an error). Errors are reported as
//   error: <file>: <key>: <what was expected>
// before any work starts. The solver takes the Scene by const reference.
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "mps/lattice.hpp"
#include "mps/types.hpp"

namespace mps {

struct Models;

struct SceneError : std::runtime_error {
  SceneError(const std::string& file, const std::string& key, const std::string& expected)
      : std::runtime_error("error: " + file + ": " + key + ": " + expected) {}
};

enum class PpeSource { number_density, mixed };
/// The velocity divergence in the mixed source: from the rate of change of the number density,
/// -(1/n0) Dn/Dt (Khayyer & Gotoh 2009), or the MPS divergence operator (Tanaka & Masunaga 2010).
enum class PpeDivergence { number_density_rate, mps };
/// The Krylov solve's preconditioner (operators/pressure_poisson.hpp).
enum class PpePreconditioner { jacobi, incomplete_factorisation, amg };
enum class FoamTurbulence { laminar, kOmegaSST };

struct Scene {
  std::string file;  // where it was read from (for messages)
  std::string name;
  std::string description;

  Vec2 gravity;               // m/s^2
  Real gravity_ramp_time = 0;  // s; gravity rises smoothly from 0 over this time (0: none)
  struct Settling {
    bool enabled = false;
    Real until = 0;         // s; velocities are damped before this time
    Real damping_time = 0;  // s; tau of the drag -u/tau
  } settling;

  struct Fluid {
    Real density = 1000;               // rho0, kg/m^3
    Real kinematic_viscosity = 1e-6;   // nu, m^2/s
  } fluid;

  Box domain;                  // particles leaving it stop the run
  std::vector<Box> fluid_blocks;  // rectangles filled with fluid at t = 0
  std::vector<Box> walls;         // solid rectangles (wall + ghost particles at their faces)

  /// A channel with a sharp-edged rectangular weir (docs/design.md, "Coordinates and units": x = 0 at the weir's
  /// upstream face, y = 0 on the bed). When a scene has one, `domain`, `walls` and
  /// `fluid_blocks` are derived from it (and the scene may not give them).
  struct Channel {
    Real breadth = 0;            // b, m (the 2D section carries q = Q / b)
    Real upstream_length = 0;    // the inflow section is at x = -upstream_length
    Real downstream_length = 0;  // the outflow section is at x = L + downstream_length
    Real height = 0;             // top of the section above the bed (open atmosphere), m
    Real weir_height = 0;        // P, m
    Real crest_length = 0;       // L, m
    Real x_in() const { return -upstream_length; }
    Real x_out() const { return crest_length + downstream_length; }
  };
  std::optional<Channel> channel;

  /// Fixed discharge at the inflow section; its depth is the flow's (initial_depth only fills
  /// the upstream reach at t = 0).
  struct Inflow {
    Real discharge = 0;      // Q, m^3/s
    Real initial_depth = 0;  // m
    /// "rest": the water starts still and the open boundaries' velocities rise from 0 with the
    /// gravity ramp; "uniform": each block of water starts at q over its depth, the boundaries
    /// at their full velocity (no surge at the inflow from an impulsive start).
    bool uniform_start = false;
  };
  std::optional<Inflow> inflow;

  /// The outflow section: a tailwater level held there, or a free outfall.
  struct Outflow {
    bool tailwater = false;  // true: hold `depth`; false: free outfall, `depth` is initial only
    Real depth = 0;          // m
  };
  std::optional<Outflow> outflow;

  /// Where both methods sample: water-surface stations (x from..to every spacing) and the
  /// vertical sections on which u(y), p(y) are written.
  struct Sampling {
    bool stations = false;
    Real stations_from = 0, stations_to = 0, stations_spacing = 0;  // m
    std::vector<Real> sections;                                     // x, m
    Real upstream_station = 0;  // x where the upstream depth is read (steadiness, reports)
    std::string reference_condition;  // the reference file's condition this scene reproduces ("free", ...), or empty
    std::optional<std::pair<Real, Real>> averaging_window;  // s; compare's time averages (default: steady to end)
  };
  std::optional<Sampling> sampling;

  /// The interFoam side (foam_cases/): the mesh and the solver controls.
  struct Foam {
    Real cell_size = 0;  // base cell size, m
    struct Refinement { Box box; Real cell_size; };
    std::vector<Refinement> refinement;  // finer cells inside these boxes
    std::vector<Box> vents;              // wall edges inside these boxes admit the atmosphere's air
    FoamTurbulence turbulence = FoamTurbulence::laminar;
    Real max_courant = 0.5;        // maxCo
    Real max_alpha_courant = 0.5;  // maxAlphaCo
    Real max_dt = 0.01;            // maxDeltaT, s
    Real air_density = 1.204;          // kg/m^3 (20 C); the particle method has no air
    Real air_kinematic_viscosity = 1.516e-5;  // m^2/s
    Real surface_tension = 0.0728;     // N/m, water-air
  };
  std::optional<Foam> foam;

  Real q() const { return inflow && channel ? inflow->discharge / channel->breadth : 0; }  // m^2/s
  /// The velocity of a fluid block's water at t = 0: at rest, or with inflow.initial_flow =
  /// "uniform" downstream at q over the block's depth (continuity: every section passes q).
  Vec2 initial_velocity(const Box& block) const {
    return inflow && inflow->uniform_start ? Vec2{q() / block.height(), 0} : Vec2{0, 0};
  }

  /// What the particle method covers: the domain and solids above, extended at open boundaries by
  /// the buffer zones (open_boundary_width() beyond the inflow and outflow sections, with the bed
  /// under them). Equal to domain and walls in a closed tank.
  Box particle_domain;
  std::vector<Box> particle_walls;
  Real open_boundary_width() const;  // ceil(re/DL) DL: a full kernel support of buffer particles

  struct Time {
    Real end = 0;                // s
    Real snapshot_interval = 0;  // s, particle snapshots
    Real probe_interval = 0;     // s, observer rows in probes.csv
    bool stop_when_steady = false;  // a channel: stop once the upstream depth is steady
  } time;

  struct Output {
    bool free_surface = false;  // write the free-surface flag
    bool nu_t = false;          // write the SPS eddy viscosity (needs mps.turbulence)
  } output;

  struct Observers {
    struct Segment { Vec2 wet, dry; };     // from inside the water out to where it is dry
    std::optional<Segment> surge_front;    // x of the 0.5 fluid-fraction crossing along a bed line
    std::optional<Segment> column_height;  // y of the crossing along a vertical line (residual column)
    std::vector<Vec2> pressure_points;     // Shepard-interpolated gauge pressure
    bool kinematics = false;               // max speed, kinetic energy
  } observers;

  struct Mps {
    // Models are chosen by name from their family's registry (models/builtin.hpp).
    Real DL = 0;                  // initial particle spacing, m
    std::string weight_function = "cubic_spiky";  // operators/weight_function.hpp
    Real re_over_DL = 3.5;        // re = re_over_DL * DL
    Real beta = 0.97;             // free surface where n* <= beta n0
    /// The start lattice of fluid, wall and ghost particles (lattice.hpp): square, or hexagonal
    /// (the packing Toyota's gradient holds at rest; closed tanks only).
    LatticeKind lattice = LatticeKind::square;
    /// How pressure follows from the particles (schemes/): an equation of state (weakly
    /// compressible, `equation_of_state`) or a pressure Poisson equation (semi-implicit, `pressure`).
    std::string scheme = "weakly_compressible";
    std::string equation_of_state = "tait";  // the weakly compressible scheme's
    /// Where p = 0 holds (models/free_surface_pressure.hpp): on the surface particle (the weakly
    /// compressible default, Xiao & Jin 2016) or on the water's edge DL/2 out (the semi-implicit default).
    std::string surface_pressure = "particle";
    std::string pressure_gradient = "toyota_2005";  // the semi-implicit scheme may take koshizuka_oka_1996
    /// Neighbour lists are built at x^n with radius re + skin and used again at x*; the skin covers
    /// the relative motion of a pair within one step (checked every step). The semi-implicit
    /// scheme's steps are longer (no sound speed in its limit): 0.5 DL, else 0.2 DL; with particle
  /// shifting, (1 + zeta) times that.
    Real skin_over_DL = 0.2;
    Real gamma = 7;               // Tait exponent
    Real sound_speed = 0;         // c0, m/s
    bool allow_low_sound_speed = false;
    bool clip_negative_pressure = true;  // tension is not sustained: p = max(p, 0)
    struct Ppe {  // the semi-implicit scheme's pressure Poisson equation (models/ppe_source.hpp)
      PpeSource source = PpeSource::mixed;
      Real relaxation = 0.05;     // gamma of the mixed source: weight of the number-density error
      PpeDivergence divergence = PpeDivergence::mps;
      /// Toyota's gradient only: the divergence of its 2 p_i sum r_ij w_ij/r^2 part in the Poisson
      /// matrix (`implicit`, operators/pressure_pair_divergence.hpp) or left to the next step.
      bool pair_term_implicit = true;
      Real tolerance = 1e-8;      // relative residual |b - A p| / |b| of the linear solve
      PpePreconditioner preconditioner = PpePreconditioner::jacobi;
      int max_iterations = 2000;  // a solve that needs more stops the run as diverged
    } ppe;
    std::string viscosity = "laminar";
    struct Turbulence {       // LES-SPS (models/sps_smagorinsky.hpp)
      std::string model = "none";
      bool enabled() const { return model != "none"; }
      Real Cs = 0.12;         // Smagorinsky constant
      Real CI = 0.0066;       // SPS kinetic energy coefficient
    } turbulence;
    struct Collision {
      std::string model = "none";
      Real distance_over_DL = 0.5;  // alpha
      Real restitution = 0.2;       // e
    } collision;
    struct Shifting {               // models/shifting_skillen2013.hpp
      std::string model = "none";
      Real coefficient = 2;         // A: D = A h |u| dt
      Real most_over_travel = 0.5;  // zeta: a shift is at most zeta |u| dt
    } shifting;
    Real cfl = 0.2;               // dt <= cfl DL / (c0 + u_max); semi-implicit: cfl DL / u_max
    Real viscous_number = 0.125;  // dt <= viscous_number DL^2 / nu
    Real viscous_hold_over_DL = 0.1;  // each particle's viscous and SPS accelerations held while its pairs' separations change less than twice this (models/viscous_hold.hpp)
    Real force_number = 0.25;     // dt <= force_number sqrt(DL / |a|_max); semi-implicit default 0.1
    Real min_dt = 1e-9;           // s; a smaller dt is a collapse
    std::optional<Real> fixed_dt; // s; every step takes it (stability campaigns): a step whose
                                  // limits above fall below it stops the run as diverged
    Real max_density_ratio = 1.3; // n / n0 above this is a blow-up
    Real checkpoint_interval = 300;  // wall-clock seconds between checkpoints
    int storage_particles = 10000;   // the pool that outflow fills and inflow draws from
    long max_particles = 2000000;    // fluid + wall + ghost + pool particles a scene may build
    bool sound_speed_auto = false;   // sound_speed "auto": c0 = 10 sqrt(2 g H), the least it may be
  } mps;

  /// Checks of a method this reading does not run, reported instead of refused
  /// ("warning: <file>: <key>: <expected>").
  std::vector<std::string> warnings;

  nlohmann::json effective;  // the scene as run (with command-line overrides)
  nlohmann::ordered_json keys;  // every key the reading took, given or defaulted (scene_keys.hpp)

  Real re() const { return mps.re_over_DL * mps.DL; }
  StartLattice start_lattice() const { return {mps.lattice, mps.DL}; }
  int ghost_layers() const;  // layers behind the wall layer that fill the kernel support
  Real fluid_height() const; // H for the velocity estimate sqrt(2 g H)
};

/// Which method's limits a reading enforces: a VOF run does not refuse a scene for a particle
/// limit (the sound speed, the spacing), nor a particle run for a mesh limit; the other
/// method's limits become warnings. Malformed keys are errors for every reading.
struct SceneChecks {
  bool mps = true;
  bool foam = true;
};

/// The size of a scene before anything is allocated: particles from the geometry and the
/// spacing, the memory they and their neighbour lists take, and the VOF mesh's cells.
struct SizeEstimate {
  double fluid = 0, wall = 0, pool = 0;  // particles
  double particles() const { return fluid + wall + pool; }
  double grid_cells = 0;                 // cells of the neighbour search grids
  double mps_bytes = 0;
  double foam_cells = 0, foam_bytes = 0;  // 0 without a foam block
};
SizeEstimate estimate_size(const Scene& scene);
/// The memory the machine has for a new process (MemAvailable of /proc/meminfo, else the
/// physical memory), in bytes; 0 if unknown.
double available_memory();

/// Command-line values that replace scene values before validation.
struct SceneOverrides {
  std::optional<Real> resolution;  // --resolution -> mps.resolution
  std::optional<Real> end_time;    // --end-time  -> time.end
  std::optional<Real> cell_size;   // --cell-size -> foam.cell_size (refinement scaled alike)
};

/// The model keys accept the names of builtin_models() (models/builtin.hpp), or of `models` for a
/// program or test that adds its own.
Scene read_scene_file(const std::string& path, const SceneOverrides& overrides = {}, SceneChecks checks = {});
Scene read_scene_file(const std::string& path, const SceneOverrides& overrides, SceneChecks checks, const Models& models);
Scene parse_scene(const nlohmann::json& j, const std::string& file, SceneChecks checks = {});
Scene parse_scene(const nlohmann::json& j, const std::string& file, SceneChecks checks, const Models& models);

/// The scene as both methods use it, every default filled in and the derived geometry
/// (domain, walls, fluid blocks) spelled out: what `mps scene FILE` prints for foam_cases/.
nlohmann::ordered_json resolved_json(const Scene& scene);

/// A stable 64-bit FNV-1a hash of the effective scene, as hex.
std::string scene_hash(const Scene& scene);
/// The hash of the flow a scene describes, the same for both methods and every resolution:
/// the effective scene without its method blocks (mps, foam), time, output and description.
/// compare refuses runs whose flow hash is not the scene's.
std::string flow_hash(const Scene& scene);

}  // namespace mps
