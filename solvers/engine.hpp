#pragma once
// The step loop: the one place where particles, decomposition, lists, contact laws and
// surfaces meet (doc/architecture.md "Step loop"). `kerf run` and `kerf prepare` both
// advance a Simulation with Engine::step().
#include <cstdint>
#include <string>
#include <vector>

#include "kerf/contact/pair_forces.hpp"
#include "kerf/core/timer.hpp"
#include "kerf/geometry/surface_contacts.hpp"
#include "kerf/setup/simulation.hpp"

namespace kerf {

struct StepFlags {
  bool rebuilt = false;
  bool progress = false;   ///< rank 0 asked for a progress line this step (global)
  double max_speed = 0.0;  ///< largest particle speed after the drift, over all ranks [m/s]
};

class Engine {
 public:
  explicit Engine(Simulation& sim) : sim_(sim) {}

  /// Fresh start: partition by particle count, distribute, build lists, forces at t = 0.
  void start();
  /// Continue from a checkpoint: same lists as the original run, forces as saved.
  void resume();
  /// One velocity-Verlet step. `want_progress` is rank 0's wish, made global.
  StepFlags step(bool want_progress = false);
  /// Forces a full rebuild now (sample preparation after changing radii).
  void force_rebuild() { rebuild(true); }
  /// Forces on all particles from the current state (after changing particles).
  void recompute_forces() { compute_forces(false); }
  /// Global viscous drag rate [1/s] on owned particles, for sample preparation only
  /// (0 in every physical run): v and omega lose rate*dt of themselves per step.
  void set_drag(double rate) { drag_rate_ = rate; }

  const PhaseTimers& timers() const { return timers_; }
  const PairForceStats& pair_stats() const { return pair_stats_; }
  const SurfaceForceStats& surface_stats() const { return surface_stats_; }
  /// dt sqrt(k_n / m*) at the deepest particle-particle contact of all ranks and at the
  /// deepest particle-surface contact, the larger of the two (collective). Each rank's
  /// deepest contacts are gathered and the deepest taken, so the value does not depend
  /// on the decomposition; the per-rank maximum the step reduces is only its upper bound.
  double contact_step() const;
  std::int64_t migrated() const { return migrated_; }
  std::int64_t repartitions() const { return repartitions_; }
  /// max/mean over ranks of the owned particle count (collective).
  double particle_imbalance() const;

  /// Running sums of the surface forces/torques over steps since the last take (this
  /// rank's share), for time-averaged output.
  struct SurfaceSums {
    std::vector<Vec3> force, torque;
    Vec3 held = Vec3::Zero();  ///< force on this rank's held grains (sim.held > 0)
    std::int64_t steps = 0;
  };
  SurfaceSums take_surface_sums();
  /// Per-surface force of the last step summed over ranks (collective).
  std::vector<Vec3> global_step_forces() const;
  /// The (up to three) surfaces with the largest force of the last force evaluation, as
  /// a guard's message ends (collective).
  std::string surface_loads() const;

  /// The run's deepest contact (overlap / smaller radius, reduced over ranks, as the
  /// guards see it) and the one warning past guards.warn_overlap (warned_step -1: none).
  struct OverlapRecord {
    double peak = 0.0;
    std::int64_t peak_step = -1;
    std::int64_t warned_step = -1;
    double warned_value = 0.0;
    std::string warning;
  };
  const OverlapRecord& overlap_record() const { return overlap_; }

  /// Contact history of the current lists as records (for checkpoints).
  void collect_history(HistoryRecords& pairs, HistoryRecords& surfaces) const;

 private:
  void rebuild(bool due);
  /// `advance`: a step's forces (bonds take the step's increment); false re-evaluates
  /// the current state.
  void compute_forces(bool advance);
  void install_bonds_now();
  /// Servo walls: their contacts' force summed over ranks in gid order, the velocity of
  /// the next step (servo_wall.hpp); a wall that runs off stops the run (GuardError).
  void control_servos();
  /// Every fluid.interval steps in darcy mode: coarse-grain, solve, held forces.
  void exchange_pore_water();
  /// After an exchange: the stability limit of the densest cell now (collective); warns
  /// once when the interval in use comes to exceed it.
  void follow_coupling_limit();
  void apply_due_maintenance();
  /// Marks the owned grains a contact presses past their crushing strength; they leave
  /// at the next list build, which the next step makes due.
  void mark_crushed_grains();
  void maybe_rebalance();
  void check_guards(double max_v2, bool nan_found, double overlap_ratio, double step_omega);
  /// The first pass of guards.warn_overlap: names the contact on rank 0 (collective).
  void warn_overlap(double overlap_ratio);
  void accumulate_surface_sums();

  Simulation& sim_;
  PhaseTimers timers_;
  PairForceStats pair_stats_;
  SurfaceForceStats surface_stats_;
  SurfaceSums sums_;
  std::int64_t migrated_ = 0;
  std::int64_t repartitions_ = 0;
  std::int64_t last_balance_step_ = 0;
  double compute_at_last_balance_ = 0.0;
  double last_overlap_ratio_ = 0.0;
  double last_step_omega_ = 0.0;  ///< dt sqrt(k_n / m*) at the deepest contacts
  OverlapRecord overlap_;
  double drag_rate_ = 0.0;
  bool crush_pending_ = false;  ///< an owned grain is marked crushed and not yet removed
  std::vector<std::uint32_t> crushed_scratch_;
};

}  // namespace kerf
