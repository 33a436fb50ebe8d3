#include "kerf/setup/fluid_setup.hpp"

#include <petscsys.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"
#include "kerf/core/number_text.hpp"
#include "kerf/fluid/regime.hpp"
#include "kerf/io/checkpoint.hpp"

namespace kerf {

namespace {

std::string fmt(double v) { return number_text(v, 4); }

FluidFaceBC face_condition(const std::string& kind, double inflow) {
  if (kind == "ambient") return {FluidFaceBC::Kind::Ambient, 0.0};
  if (kind == "inflow") return {FluidFaceBC::Kind::Inflow, inflow};
  return {FluidFaceBC::Kind::NoFlow, 0.0};
}

DragClosure closure_from_name(const std::string& name) {
  if (name == "ergun") return DragClosure::Ergun;
  if (name == "di_felice") return DragClosure::DiFelice;
  return DragClosure::Darcy;
}

/// Unit vector against gravity (+z without gravity).
Vec3 up_direction(const Vec3& g) { return g.norm() > 0.0 ? Vec3(-g / g.norm()) : Vec3(0.0, 0.0, 1.0); }

void insert_petsc_options(const std::string& text, const char* source) {
  if (text.empty()) return;
  if (PetscOptionsInsertString(nullptr, text.c_str()) != 0)
    throw InputError(source, "PETSc cannot parse the options \"" + text + "\"");
}

}  // namespace

std::vector<ToolShape> tool_shapes(const Simulation& sim, std::int64_t interval_steps) {
  std::vector<ToolShape> out;
  // The last exchange's time to the bit (the engine's clock is step x dt), so that the
  // tools' cells measured then serve as this exchange's earlier pose.
  const double before = static_cast<double>(sim.step - interval_steps) * sim.dt();
  for (const auto& s : sim.surfaces) {
    if (!s->is_tool()) continue;
    ToolShape t;
    const Surface* surf = s.get();
    t.distance = [surf](const Vec3& x, Vec3& n) {
      Vec3 p;
      return surf->signed_distance(x, n, p);
    };
    if (interval_steps > 0)
      t.previous_distance = [surf, pose = surf->pose_at(before)](const Vec3& x, Vec3& n) {
        Vec3 p;
        return surf->signed_distance_at(x, pose, n, p);
      };
    t.velocity = s->kinematics().velocity;
    t.rotating = s->kinematics().rotating();
    t.omega = s->kinematics().omega();
    t.centre = s->reference_point();
    t.max_speed = s->max_speed();
    t.time = s->time();  // its pose's: at a restart's set-up the surfaces may not have moved yet
    t.previous_time = before;
    t.prescribed = !s->servo_held();
    s->triangulate(t.points, t.triangles);
    out.push_back(std::move(t));
  }
  return out;
}

void configure_fluid(const Deck& deck, Simulation& sim, const std::string& petsc_args,
                     const std::filesystem::path& restart) {
  const DeckView f = deck.root().sub("fluid");
  FluidState& fl = sim.fluid;
  fl.requested = f.str("mode");
  fl.surface_water_force.assign(sim.surfaces.size(), Vec3::Zero());
  if (fl.requested == "off") {
    fl.mode = FluidMode::Off;
    fl.reason = "fluid.mode is off: dry";
    return;
  }
  const double rho_w = f.real("density"), mu = f.real("viscosity");
  const double g_head = sim.gravity.norm() > 0.0 ? sim.gravity.norm() : 9.81;
  fl.water_density = rho_w;
  fl.ambient_top = f.real("atmospheric_pressure") + rho_w * g_head * f.real("water_depth");

  // Particle sizes over all ranks.
  const auto& p = sim.particles;
  const Vec3 up = up_direction(sim.gravity);
  // The mean diameter sets the default cell and kernel sizes: summed in whole
  // nanometres, so it is the same bits however the particles are spread over ranks
  // (a restart must rebuild exactly the same grid and kernel).
  std::int64_t diam_nm = 0;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    diam_nm += std::llround(2.0 * p.radius[i] * 1e9);
  }
  const std::int64_t count = sim.comm.sum(static_cast<std::int64_t>(p.n_owned()));
  if (count == 0) throw InputError("fluid.mode", "pore water needs particles; the run has none");
  const double d_mean = static_cast<double>(sim.comm.sum(diam_nm)) * 1e-9 / static_cast<double>(count);
  fl.mean_diameter = d_mean;

  // Grid over the domain: every axis split evenly into cells of at least cell_size.
  const double target = f.real("cell_size") > 0.0 ? f.real("cell_size") : 3.0 * d_mean;
  if (target < 2.0 * d_mean * (1.0 - 1e-9))
    throw InputError(f.key_path("cell_size"),
                     fmt(target) + " m is below 2 mean particle diameters (" + fmt(2.0 * d_mean) +
                         " m): Darcy averaging needs at least 2-3 grains across a cell; use >= " +
                         fmt(2.0 * d_mean) + " m (3-5 diameters is usual)");
  CouplingSpec spec;
  FluidGridSpec& g = spec.grid;
  g.lo = sim.box.lo;
  for (int d = 0; d < 3; ++d) {
    const double len = sim.box.hi[d] - sim.box.lo[d];
    const int n = std::max(1, static_cast<int>(std::floor(len / target * (1.0 + 1e-12))));
    g.cells[static_cast<std::size_t>(d)] = n;
    g.spacing[d] = len / n;
    g.periodic[static_cast<std::size_t>(d)] = sim.box.periodic[static_cast<std::size_t>(d)];
  }
  g.viscosity = mu;
  g.water_density = rho_w;
  g.gravity = sim.gravity;
  // The still-water pressure is fl.ambient_top on the domain's top (along -gravity).
  Vec3 x_ref = 0.5 * (sim.box.lo + sim.box.hi);
  for (int d = 0; d < 3; ++d)
    if (up[d] > 0.0)
      x_ref[d] = sim.box.hi[d];
    else if (up[d] < 0.0)
      x_ref[d] = sim.box.lo[d];
  g.hydrostatic.x_ref = x_ref;
  g.hydrostatic.p_ref = fl.ambient_top;
  const DeckView bc = f.sub("boundary");
  const char* faces[6] = {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"};
  for (std::size_t k = 0; k < 6; ++k) g.faces[k] = face_condition(bc.str(faces[k]), f.real("inflow_flux"));

  spec.kernel_half_width = f.real("kernel_width") > 0.0 ? f.real("kernel_width") : 2.0 * d_mean;
  if (spec.kernel_half_width / g.spacing.minCoeff() > 7.0)
    throw InputError(f.key_path("kernel_width"), fmt(spec.kernel_half_width) +
                                                     " m spans more than 7 cells each side; use a coarser "
                                                     "fluid.cell_size or a narrower kernel");
  spec.compressibility = f.real("compressibility");
  spec.skeleton_compressibility = f.real("skeleton_compressibility");
  spec.permeability.diameter =
      f.real("permeability_diameter") > 0.0 ? f.real("permeability_diameter") : d_mean;
  spec.permeability.sphericity = f.real("sphericity");
  spec.permeability.kappa_max = f.real("permeability_max");
  spec.permeability.fixed = f.real("permeability");
  spec.porosity_min = f.real("porosity_min");
  spec.skeleton_fraction = f.real("skeleton_fraction");
  spec.closure = closure_from_name(f.str("closure"));
  spec.grain_size_drag = f.str("grain_drag") == "grain_size";
  spec.solid_weighted_faces = f.str("skeleton_faces") == "solid_weighted";
  spec.tool_face_shares = f.str("tool_faces") == "face_share";
  spec.mean_grain_diameter = d_mean;
  spec.cavitation = f.flag("cavitation");
  spec.vapour_pressure = f.real("vapour_pressure");
  const int mat = p.n_owned() > 0 ? p.material[0] : 0;
  spec.grain_density = sim.comm.max(p.n_owned() > 0 ? sim.materials[mat].density : 0.0);
  fl.interval = f.integer("coupling_interval");

  // The lowest still-water pressure must stay above the vapour pressure.
  double p_bottom = fl.ambient_top;
  for (int c = 0; c < 8; ++c) {
    const Vec3 x((c & 1) ? sim.box.hi[0] : sim.box.lo[0], (c & 2) ? sim.box.hi[1] : sim.box.lo[1],
                 (c & 4) ? sim.box.hi[2] : sim.box.lo[2]);
    p_bottom = std::min(p_bottom, g.hydrostatic.pressure_at(x, g.gravity, rho_w));
  }
  if (spec.cavitation && spec.vapour_pressure >= p_bottom)
    throw InputError(f.key_path("vapour_pressure"), fmt(spec.vapour_pressure) +
                                                        " Pa is not below the still-water pressure (" +
                                                        fmt(p_bottom) + " Pa): the water would boil");

  insert_petsc_options(f.str_or("petsc_options", ""), "fluid.petsc_options");
  insert_petsc_options(petsc_args, "command line");
  auto coupling = std::make_unique<PoreCoupling>(sim.comm.raw(), spec);
  const std::vector<ToolShape> tools = tool_shapes(sim);
  coupling->coarse_grain(sim.particles, tools);

  // Regime: pore-Peclet number and the drained dilatancy pressure over the effective stress.
  fl.mean_porosity = coupling->mean_skeleton_porosity();
  const double n_bed = fl.mean_porosity > 0.0 ? fl.mean_porosity : 0.4;
  fl.permeability = spec.permeability(n_bed);
  double low = 1e300;
  for (const ToolShape& t : tools) {
    fl.speed = std::max(fl.speed, t.max_speed);
    for (const Vec3& x : t.points) low = std::min(low, x.dot(up));
  }
  // The bed surface at cell resolution: stray grains above the bed do not count.
  const double bed_top = coupling->skeleton_top(up);
  fl.cut_depth = f.real("cut_depth") > 0.0
                     ? f.real("cut_depth")
                     : (tools.empty() || bed_top < -1e299 ? 0.0 : std::max(0.0, bed_top - low));
  const PoreRegime r = pore_regime(fl.permeability, mu, n_bed, spec.compressibility,
                                   spec.skeleton_compressibility, fl.speed, fl.cut_depth);
  fl.consolidation = r.consolidation;
  fl.peclet = r.peclet;
  fl.regime = std::string(regime_name(r.regime));
  const double submerged = std::max(std::abs(spec.grain_density - rho_w), 1.0) * (1.0 - n_bed) * g_head;
  fl.dilatancy_ratio = mu * fl.speed * f.real("dilatancy") / (fl.permeability * submerged);

  if (fl.requested == "drained") {
    fl.mode = FluidMode::Drained;
    fl.reason = "fluid.mode is drained: buoyancy only";
  } else if (fl.requested == "darcy") {
    fl.mode = FluidMode::Darcy;
    fl.reason = "fluid.mode is darcy";
  } else if (fl.peclet >= 1.0 || fl.dilatancy_ratio >= 0.01) {
    fl.mode = FluidMode::Darcy;
    fl.reason = "auto: not drained (Peclet " + fmt(fl.peclet) + ", dilatancy pressure ratio " +
                fmt(fl.dilatancy_ratio) + " >= 0.01)";
  } else {
    fl.mode = FluidMode::Drained;
    fl.reason = "auto: drained (Peclet " + fmt(fl.peclet) + " < 1, dilatancy pressure ratio " +
                fmt(fl.dilatancy_ratio) + " < 0.01): buoyancy only, no pressure solve";
  }
  if (fl.mode != FluidMode::Darcy) return;

  // Coupling stability (coupling_limit.hpp): the densest cell's mode must not grow.
  const bool bonded = sim.bonds.model.enabled;
  fl.limit_share = bonded ? kBondedCouplingShare : 1.0;
  fl.start_limit = coupling_limit(coupling->densest_mode(), sim.dt(), sim.step, fl.limit_share);
  fl.run_limit = fl.start_limit;
  const CouplingMode& limit_mode = fl.start_limit.mode;
  const std::int64_t max_interval = fl.start_limit.max_interval;
  fl.undrained =
      coupling_undrained(limit_mode, static_cast<double>(std::max<std::int64_t>(max_interval, 1)) * sim.dt());
  const std::int64_t advised = fl.start_limit.advised;
  if (fl.interval == 0) {
    // The cap keeps the held-force error of the default (doc/speed_accuracy.md: -3.8% at
    // 10 steps against every step) where the limit alone would allow more.
    if (max_interval < 1)
      throw InputError(f.key_path("coupling_interval"),
                       "0 asks for the coupling stability limit, but at dt = " + fmt(sim.dt()) +
                           " s even 1 step is too long in the densest cell (porosity " +
                           fmt(limit_mode.porosity) + "): lower time.dt");
    fl.interval = std::min<std::int64_t>(advised, kCouplingIntervalFromLimitCap);
    fl.interval_from_limit = true;
    log::info("fluid.coupling_interval 0: " + std::to_string(fl.interval) +
              " steps, the stability limit of the densest cell (porosity " + fmt(limit_mode.porosity) + ")" +
              (bonded ? ", halved in a bonded bed," : "") + " at most " +
              std::to_string(kCouplingIntervalFromLimitCap));
  }
  if (fl.interval > advised && fl.interval <= max_interval)
    log::warn("fluid.coupling_interval " + std::to_string(fl.interval) +
              " is above half the estimated limit (" + std::to_string(max_interval) +
              " steps) in a bonded bed, where the true limit was measured at 0.57-0.70 of the estimate "
              "(doc/pore_water.md): use fluid.coupling_interval <= " +
              std::to_string(advised) +
              " (the oscillation watch stops the run if its exchange goes unstable)");
  if (fl.interval > max_interval) {
    const std::string why =
        std::string("in the densest cell (porosity ") + fmt(limit_mode.porosity) + ", permeability " +
        fmt(limit_mode.kappa) + " m^2) the force held between pressure solves " +
        (fl.undrained ? "meets the pore water's compressibility (undrained: a stiff spring)"
                      : "over-corrects the Darcy friction (drained: a stiff dashpot)") +
        " and a disturbance grows " + fmt(coupling_amplification(limit_mode, sim.dt(), fl.interval)) +
        "-fold per interval";
    if (!f.flag("allow_unstable_coupling"))
      throw InputError(
          f.key_path("coupling_interval"),
          std::to_string(fl.interval) + " steps exceeds the coupling stability limit of " +
              std::to_string(max_interval) + " steps at dt = " + fmt(sim.dt()) + " s: " + why +
              (max_interval < 1 ? "; even 1 step is too long: lower time.dt"
                                : "; use fluid.coupling_interval <= " + std::to_string(max_interval)) +
              " (or fluid.allow_unstable_coupling: true to run anyway)");
    fl.forced_unstable = true;
    log::warn("fluid.coupling_interval " + std::to_string(fl.interval) + " exceeds the stability limit of " +
              std::to_string(max_interval) + " steps (" + why + "); running anyway as asked");
  }

  bool from_checkpoint = false;
  if (!restart.empty()) {
    const PressureGrid& grid = coupling->grid();
    GridBlock b = owned_grid_block(grid, "pressure");
    from_checkpoint = read_grid_block(sim.comm, restart, b);
    if (from_checkpoint)
      coupling->grid().set(FluidField::Pressure,
                           [&](int i, int j, int k) { return b.values[b.offset(i, j, k)]; });
    else
      log::warn("the checkpoint holds no pore pressure: starting from still water");
    // The oscillation watch goes on counting where it was (absent before its first
    // exchange, and in checkpoints older than the watch: it then starts afresh).
    std::array<GridBlock, 3> watch;
    bool has_watch = from_checkpoint;
    for (std::size_t field = 0; field < watch.size(); ++field) {
      watch[field] = owned_grid_block(grid, kOscillationWatchFields[field]);
      has_watch = has_watch && read_grid_block(sim.comm, restart, watch[field]);
    }
    if (has_watch)
      coupling->restore_watch([&](int i, int j, int k) {
        const std::size_t c = b.offset(i, j, k);
        return std::array<double, 3>{watch[0].values[c], watch[1].values[c], watch[2].values[c]};
      });
  }
  if (!from_checkpoint) {
    coupling->set_hydrostatic_pressure();
    coupling->interpolate(sim.particles);  // buoyancy from the first step on
  }
  fl.coupling = std::move(coupling);
}

GridBlock owned_grid_block(const PressureGrid& grid, const std::string& name) {
  const CellWindow own = grid.owned();
  GridBlock b;
  b.name = name;
  for (std::size_t d = 0; d < 3; ++d) {
    b.dims[d] = grid.spec().cells[d];
    b.lo[d] = own.lo[d];
    b.n[d] = own.n[d];
  }
  b.values.assign(own.size(), 0.0);
  return b;
}

}  // namespace kerf
