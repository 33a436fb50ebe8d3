#pragma once
// Two-way coupling of particles and the pore-pressure grid (module `coupling`; the one
// place where particles and fluid meet; doc/physics.md "Coupling").
//
// Every coupling interval:
//  1. particles -> cells: solid volume V_s and solid volume flux J = sum V_p v_p K, spread
//     with the smoothing kernel (smoothing_kernel.hpp); porosity n = 1 - V_s / V_cell,
//     skeleton velocity w = J / V_s where there is a skeleton (solid fraction above
//     `skeleton_fraction`, ramped to zero below half of it: a suspended grain moves
//     through still water), volumetric strain rate div w. A rigid translation gives
//     w = const and no source, whatever the packing;
//  2. the pressure step over the interval (PressureGrid, cavitation bound if set);
//  3. cells -> particles: each cell's force per unit solid volume, the pressure gradient
//     plus the drag of the water flowing through the skeleton, which balance because the
//     water has no inertia: f = (-grad p + n rho_w g) / (1 - n) (the buoyancy in still
//     water), spread to the grains with the deposit's kernel weights (its transpose), so
//     the grains of a cell take exactly the cell's share and a bed takes the whole
//     pressure drop; the grain's own drag on its motion relative to the skeleton,
//     c (w - v) with the closure's coefficient c, acts on the current velocity each DEM
//     step. The cell permeability is the closure's (kappa = n^2 mu / beta), so the grid
//     and the grains see the same momentum exchange.
// A tool occupies a volume fraction f of each cell (tool_cells.hpp): the water it
// displaces over the interval is added to the source, the grains' strain rate is
// div((1 - f) w) of the grains alone, the storage scales with the free part 1 - f, and a
// cell closes (impermeable, its displaced water handed to its neighbours) as f reaches
// kToolSeal. The water force on a tool is the excess pressure sampled 1.5 cells off its
// surface, integrated over its triangles, plus its buoyancy.
#include <array>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "kerf/coupling/coupling_limit.hpp"
#include "kerf/coupling/drag_closure.hpp"
#include "kerf/coupling/oscillation_watch.hpp"
#include "kerf/coupling/smoothing_kernel.hpp"
#include "kerf/coupling/tool_cells.hpp"
#include "kerf/fluid/permeability.hpp"
#include "kerf/fluid/pressure_grid.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

struct CouplingSpec {
  FluidGridSpec grid;
  double kernel_half_width = 0.0;         ///< b [m]
  double compressibility = 4.5e-10;       ///< beta_f [1/Pa]
  double skeleton_compressibility = 0.0;  ///< C_s [1/Pa], added to the storage
  KozenyCarman permeability;
  double porosity_min = 0.2;       ///< porosity is clamped to [porosity_min, 1]
  double skeleton_fraction = 0.1;  ///< solid fraction above which w = J / V_s holds fully
  DragClosure closure = DragClosure::Darcy;
  /// The Darcy closure's drag on a grain's own motion relative to the skeleton: from
  /// Kozeny-Carman at the grain's own diameter (true: a scaled model's grains feel the
  /// drag of grains their size, while the flow through the skeleton keeps the scaled
  /// permeability), or from the cell permeability (false).
  bool grain_size_drag = true;
  /// The skeleton velocity on a face between two cells, for the grains' strain rate: the
  /// mean of the two cells' weighted by their grains' solid fraction of the free part
  /// (true: a dense layer that moves into open water strains none of its own cells, the
  /// water it displaces is the open cell's), or the plain mean (false), which gives half
  /// of that water to the layer's surface cell.
  bool solid_weighted_faces = false;
  /// The grains' flux across a face a tool partly covers, for their strain rate: the
  /// face's open part times the two cells' mean skeleton velocity (true: grains a tool
  /// bulldozes strain exactly what it displaces, in the cell it is entering), or the mean
  /// of the two cells' skeleton velocities each times its cell's free part 1 - f (false),
  /// which leaves a compression of (1 - f) U / 2h in the cell ahead of a tool face.
  bool tool_face_shares = true;
  double mean_grain_diameter = 2.0e-3;  ///< [m], for the stability estimate of grain_size_drag
  bool cavitation = true;
  double vapour_pressure = 2.34e3;     ///< [Pa absolute]
  double grain_density = 2650.0;       ///< rho_s for the stability estimate [kg/m^3]
  double tool_permeability = 1.0e-20;  ///< of a cell the tool fills (tool fraction >= kToolSeal)
  /// No grain is faster [m/s] (the speed guard stops far slower ones); sets the flux
  /// quantum of the deposit, so it must not depend on the state (restarts).
  double velocity_scale = 1000.0;
};

struct CouplingStats {
  double p_min = 0.0, p_max = 0.0;
  double cavitated_volume = 0.0;
  int iterations = 0;
  double densest_porosity = 1.0;  ///< smallest skeleton-cell porosity of the last exchange (this rank)
  double seconds_coarse_grain = 0.0, seconds_solve = 0.0, seconds_interpolate = 0.0;
  std::int64_t exchanges = 0;
  /// The most growing sign flips in a row of any cell's pressure change (all ranks):
  /// OscillationWatch stops the run at kFlipsNeeded with a swing past its share.
  int oscillation_flips = 0;
};

class PoreCoupling {
 public:
  PoreCoupling(MPI_Comm comm, const CouplingSpec& spec);

  const CouplingSpec& spec() const { return spec_; }
  PressureGrid& grid() { return *grid_; }
  const PressureGrid& grid() const { return *grid_; }
  /// Still water: the hydrostatic pressure of grid.hydrostatic in every cell.
  void set_hydrostatic_pressure();
  /// Steps 1-3 over dt_couple (collective).
  void exchange(ParticleStore& particles, std::span<const ToolShape> tools, double dt_couple);
  /// Step 1 only: porosity, permeability, storage, skeleton velocity and source
  /// (collective). The tools' displacement over dt_couple enters the source when they
  /// have a previous_distance and dt_couple > 0.
  void coarse_grain(const ParticleStore& particles, std::span<const ToolShape> tools, double dt_couple = 0.0);
  /// Step 3 only, from the current pressure (collective).
  void interpolate(ParticleStore& particles);
  /// Water force on each tool from the current pressure, on every rank (collective).
  std::vector<Vec3> tool_forces(std::span<const ToolShape> tools);
  /// Smallest skeleton-cell porosity after coarse_grain(), over all ranks (collective; 1
  /// if no cell holds a skeleton).
  double densest_porosity() const;
  /// The linearised coupling mode of a skeleton cell of porosity n (local).
  CouplingMode mode_at(double porosity) const;
  /// The mode of the densest skeleton cell, the stiffest one (collective).
  CouplingMode densest_mode() const { return mode_at(densest_porosity()); }
  /// Mean porosity of the cells with a skeleton after coarse_grain() (collective; 0 if none).
  double mean_skeleton_porosity() const;
  /// Highest point along `up` of the cells with a skeleton (collective; -1e300 if none).
  double skeleton_top(const Vec3& up) const;
  const CouplingStats& stats() const { return stats_; }

  /// The oscillation watch's state, for a checkpoint: f(i, j, k, last change [Pa], growing
  /// flips in a row, most in a row so far) per owned cell. Nothing before the first
  /// exchange, when the watch has no state yet.
  void visit_watch(const std::function<void(int, int, int, double, int, int)>& f) const;
  bool watch_started() const { return watch_.started(); }
  /// Continues the watch from a checkpoint: state(i, j, k) is the cell's {last change,
  /// flips in a row, most in a row}; the last pressures are the grid's (restored first).
  void restore_watch(const std::function<std::array<double, 3>(int, int, int)>& state);

 private:
  CellWindow particle_window(const ParticleStore& particles) const;
  /// Force per unit solid volume in every owned cell (ForceX..Z) from the pressure.
  void cell_forces();
  /// Permeability of a packed cell consistent with the drag closure at Darcy flux |q|.
  double cell_permeability(double porosity, double flux) const;
  /// Kozeny-Carman at a grain's own diameter (grain_size_drag).
  double grain_size_permeability(double porosity, double diameter) const;
  CellWindow clamp_window(const std::array<double, 3>& lo_cell, const std::array<double, 3>& hi_cell) const;
  /// Feeds the new pressure to the watch; throws GuardError on every rank when a cell on
  /// any rank oscillates with growing amplitude (collective).
  void watch_oscillation(double dt_couple);
  /// The owned cells in visit order and their still-water scale, once.
  void take_watched_cells();
  /// The owned cells' pressures now, in the same order.
  void take_watched_pressures();

  CouplingSpec spec_;
  MPI_Comm comm_;
  std::unique_ptr<PressureGrid> grid_;
  CouplingStats stats_;
  OscillationWatch watch_;
  std::vector<double> watched_pressure_;
  /// The owned cells in visit order and their still-water pressure, taken once.
  std::vector<double> watched_ambient_;
  std::vector<std::array<int, 3>> watched_cells_;
  std::vector<double> window_values_, cell_major_;
  /// The kernel spans of coarse_grain(), three per owned grain, reused by interpolate().
  class StoredSpans {
   public:
    void clear() {
      head_.clear();
      w_.clear();
    }
    void store(const KernelSpan1D& s) {
      head_.push_back({s.first, s.count, w_.size()});
      w_.insert(w_.end(), s.w, s.w + s.count);
    }
    void load(std::size_t k, KernelSpan1D& s) const {
      const Head& h = head_[k];
      s.first = h.first;
      s.count = h.count;
      std::copy_n(w_.begin() + static_cast<std::ptrdiff_t>(h.offset), h.count, s.w);
    }
    std::size_t count() const { return head_.size(); }

   private:
    struct Head {
      int first, count;
      std::size_t offset;
    };
    std::vector<Head> head_;
    std::vector<double> w_;
  };
  StoredSpans spans_;
  CellWindow window_;  ///< the particle window of the last coarse_grain()
  /// The cells the tools cannot have reached since they were last measured.
  ToolCellCache tool_cache_;
  FaceShareCache face_cache_;
  double skeleton_porosity_sum_ = 0.0, skeleton_cells_ = 0.0;
  Vec3 skeleton_centres_max_ = Vec3::Zero(), skeleton_centres_min_ = Vec3::Zero();
};

/// Each DEM step: f += fluid_force - fluid_drag v on the owned particles.
void add_held_fluid_forces(ParticleStore& particles);

}  // namespace kerf
