#pragma once
// Everything a run holds, as plain data: built from a deck by build_simulation(), advanced
// by the step loop in solvers/, written by io. No behaviour lives here.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kerf/contact/bond_forces.hpp"
#include "kerf/contact/contact_models.hpp"
#include "kerf/contact/crushing_law.hpp"
#include "kerf/contact/material.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/core/box.hpp"
#include "kerf/coupling/pore_coupling.hpp"
#include "kerf/geometry/servo_wall.hpp"
#include "kerf/geometry/surface_contacts.hpp"
#include "kerf/parallel/comm.hpp"
#include "kerf/parallel/decomposition.hpp"
#include "kerf/particles/history_records.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

struct OutputControl {
  std::int64_t series_interval = 100;
  std::int64_t vtk_interval = 0;
  std::int64_t checkpoint_interval = 0;
  int checkpoint_keep = 2;
  double progress_seconds = 5.0;
};

struct GuardLimits {
  double warn_overlap = 0.1;      ///< overlap / smaller radius: warned once past it
  double max_overlap = 0.3;       ///< overlap / smaller radius: the run stops past it
  double initial_overlap = 0.05;  ///< overlap / radius with surfaces at the start
  double max_speed = 0.0;         ///< m/s (resolved, > 0)
  double max_contact_step = 0.7;  ///< dt sqrt(k_n / m*) at the deepest contacts
};

struct BalanceControl {
  int block_bins = 2;
  double threshold = 1.25;
  std::int64_t interval = 2000;
};

/// How the time step was chosen, for the start-up report and run.json.
struct TimeStepChoice {
  double dt = 0.0;
  double reference_time = 0.0;  ///< the law's critical time (Rayleigh time, sqrt(m/k))
  std::string reference_name;
  double fraction = 0.0;  ///< dt / reference_time
  double max_fraction = 0.0;
  bool forced_unstable = false;
};

enum class FluidMode { Off, Drained, Darcy };

/// Pore water of a run: the mode chosen (and why), the coupling schedule and, in darcy
/// mode, the coupled pressure grid. Built by configure_fluid() once particles exist.
struct FluidState {
  std::string requested = "off";  ///< the deck's fluid.mode
  FluidMode mode = FluidMode::Off;
  std::string reason;                ///< why this mode (for the log and run.json)
  std::int64_t interval = 10;        ///< DEM steps per pressure solve
  bool interval_from_limit = false;  ///< the deck asked for 0: the stability limit, capped
  CouplingLimit start_limit;         ///< the densest cell's mode and limit at the start
  bool undrained = false;            ///< that mode is limited by the water's compressibility
  /// The part of each stability limit kerf advises (CouplingLimit::advised): 1, or
  /// kBondedCouplingShare in a bonded bed.
  double limit_share = 1.0;
  // The limit followed through the run: a bed compacted by a tool or settling gets
  // denser cells than it started with (Engine::follow_coupling_limit).
  CouplingLimit run_limit;            ///< the densest cell of the run so far
  std::int64_t past_limit_step = -1;  ///< first step the interval exceeded it (-1: never)
  bool forced_unstable = false;
  double water_density = 1000.0;
  double ambient_top = 0.0;  ///< absolute pressure at the top of the domain [Pa]
  // Regime estimate at the start (doc/physics.md "Drained or not").
  double mean_porosity = 0.0, mean_diameter = 0.0, permeability = 0.0;
  double speed = 0.0, cut_depth = 0.0;
  double consolidation = 0.0, peclet = 0.0, dilatancy_ratio = 0.0;
  std::string regime;
  std::unique_ptr<PoreCoupling> coupling;
  std::vector<Vec3> surface_water_force;  ///< per surface, after the last exchange (tools only)
};

/// A box whose bond damage series.csv reports (bonds.damage_regions).
struct DamageRegion {
  std::string name;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::int64_t initial = 0;  ///< bonds with their centre inside at installation
  std::int64_t broken = 0;   ///< of those, broken so far (all ranks)
};

/// Bonds of a run: the model, where their state sits in a pair's history line, the counts
/// damage is measured against, and this rank's breaks not yet written.
struct BondRun {
  BondModel model;
  std::vector<double> set_friction;  ///< model.set_friction(): empty without joint friction
  bool install_pending = false;      ///< make the bonds at the start (not on restart)
  std::int64_t initial = 0;          ///< bonds made at installation (all ranks)
  /// Bonds broken so far (all ranks), counted from the breaks written to cracks.csv: a
  /// bond that leaves the domain with its grains is not broken (damage counts breaks).
  std::int64_t broken = 0;
  std::vector<DamageRegion> regions;
  double local_bonds = 0.0;        ///< this rank's intact bonds after the last step
  std::vector<CrackEvent> events;  ///< breaks recorded on this rank, not yet written
};

struct Simulation {
  Comm comm;
  std::string name;
  Box box;
  Vec3 gravity = Vec3::Zero();

  MaterialTable materials;
  PairTable pairs;
  /// The deck's contact.pairs entries, kept to rebuild `pairs` from other materials
  /// (sample preparation with particles.generate.youngs_modulus).
  std::vector<PairOverride> pair_overrides;
  ContactModel model = ContactModel::HertzMindlin;
  /// History doubles of one contact of the contact law (tangential spring ...): what a
  /// surface contact carries, and the first part of a pair's history.
  int contact_history = 3;
  /// History doubles per pair: the contact law's part, then the bond state when the run
  /// has bonds (BondLayout).
  int pair_history_stride = 3;
  int surface_history_stride() const { return contact_history; }
  double skin = 0.0;
  double max_radius = 0.0;  ///< largest particle radius anywhere (bin sizing)
  /// Largest distance of a clump member's centre from its body's centre (0 without
  /// clumps): members are binned by the body centre, so bins grow by twice this.
  double clump_reach = 0.0;
  /// Bin edge: any two particles that can touch within the skin lie in neighbouring bins.
  double bin_size() const { return 2.0 * max_radius + skin + 2.0 * clump_reach; }

  TimeStepChoice time_step;
  std::int64_t steps_to_run = 0;  ///< this invocation's target step (absolute)

  ParticleStore particles;
  Decomposition decomp;
  PairList pair_list;
  SurfaceSet surfaces;
  /// Plane walls held at a stress (walls[i].servo); their surfaces are servo-held.
  std::vector<ServoWall> servos;
  std::vector<SurfaceList> surface_lists;
  /// Contact history between list teardown and rebuild (and in checkpoints).
  HistoryRecords pair_records, surface_records;

  std::int64_t step = 0;
  double time = 0.0;
  double list_time = 0.0;     ///< time of the last list build
  std::int64_t next_gid = 0;  ///< next unused global id
  std::int64_t n_global = 0;  ///< particles in the run now
  std::int64_t removed = 0;   ///< particles that left the domain
  /// The crushing laws in force, one per material (Material::crushing), or empty: no
  /// material crushes, or sample preparation, which crushes nothing.
  std::vector<CrushingLaw> crushing;
  std::int64_t crushed = 0;     ///< grains crushed so far (all ranks)
  double crushed_volume = 0.0;  ///< their solid volume [m^3]
  std::int64_t held = 0;        ///< particles held in place (particles.hold), all ranks
  std::int64_t rebuilds = 0;
  /// Work each surface has done on the particles since t = 0 [J] (series.csv, checkpoints).
  std::vector<double> surface_work;

  OutputControl output;
  GuardLimits guards;
  BalanceControl balance;
  FluidState fluid;
  BondRun bonds;
  /// Cundall local damping coefficient (0: none): each force and torque component loses
  /// alpha |F| against the sign of its velocity (quasi-static lab tests).
  double local_damping = 0.0;

  double dt() const { return time_step.dt; }
};

}  // namespace kerf
