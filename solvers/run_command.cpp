#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "engine.hpp"
#include "kerf/core/deck.hpp"
#include "kerf/core/error.hpp"
#include "kerf/core/loaded_libraries.hpp"
#include "kerf/core/log.hpp"
#include "kerf/core/version.hpp"
#include "kerf/coupling/oscillation_watch.hpp"
#include "kerf/io/checkpoint.hpp"
#include "kerf/io/run_info.hpp"
#include "kerf/setup/bond_setup.hpp"
#include "kerf/setup/build_simulation.hpp"
#include "kerf/setup/clump_setup.hpp"
#include "kerf/setup/deck_schema.hpp"
#include "kerf/setup/fluid_setup.hpp"
#include "kerf/setup/particle_hold.hpp"
#include "run_output.hpp"
#include "sample_preparation.hpp"
#include "tool_wear.hpp"

namespace kerf {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// Particle material ids in a checkpoint index the materials of the deck that wrote
/// it, in deck order: a deck that renames, reorders or drops materials would silently
/// change what they mean. New materials may be appended.
void check_checkpoint_materials(const std::filesystem::path& file, const std::string& checkpoint_deck,
                                const MaterialTable& materials) {
  std::vector<std::string> then;
  try {
    const YAML::Node root = YAML::Load(checkpoint_deck);
    for (const auto& kv : root["materials"]) then.push_back(kv.first.as<std::string>());
  } catch (const YAML::Exception&) {
    return;  // no readable deck stored: nothing to compare against
  }
  const std::vector<std::string> now = materials.names();
  if (then.size() <= now.size() && std::equal(then.begin(), then.end(), now.begin())) return;
  throw InputError("materials",
                   "the checkpoint " + file.string() + " was written with the materials [" + joined(then) +
                       "] in this order, this deck has [" + joined(now) +
                       "]: keep the checkpoint's materials and their order (new ones may follow)");
}

std::string yaml_text(const YAML::Node& node) {
  YAML::Emitter e;
  e << node;
  return e.c_str();
}

std::size_t peak_rss_bytes() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmHWM:", 0) == 0) return static_cast<std::size_t>(std::stoull(line.substr(6))) * 1024;
  return 0;
}

std::filesystem::path resolve_restart(const RunOptions& opts, const std::filesystem::path& out) {
  if (opts.restart.empty()) return {};
  if (opts.restart == "auto") return latest_checkpoint(out / "checkpoint");
  std::filesystem::path file = opts.restart;
  if (!std::filesystem::exists(file)) throw InputError("--restart", "checkpoint not found: " + file.string());
  return file;
}

/// Particles of a fresh run: from the file, or generated (reusing OUT/bed.h5 when it was
/// generated with the same settings).
void initial_particles(const Deck& deck, Simulation& sim, const std::filesystem::path& out) {
  const DeckView part = deck.root().sub("particles");
  if (part.str("source") == "file") {
    load_particles_from_file(deck, sim);
    return;
  }
  // A submerged bed settles under its buoyant weight (drained): a bed settled dry
  // would relax at the start of a wet run.
  const DeckView fluid = deck.root().sub("fluid");
  const bool submerged = fluid.str("mode") != "off";
  std::string settings = yaml_text(deck.resolved()["particles"]) + "\n" +
                         yaml_text(deck.resolved()["materials"]) + "\n" +
                         yaml_text(deck.resolved()["walls"]) + "\n" + yaml_text(deck.resolved()["domain"]);
  if (submerged) settings += "\nsettled under water of density " + std::to_string(fluid.real("density"));
  const auto bed = out / "bed.h5";
  if (part.sub("generate").flag("reuse") && bed_settings(bed) == settings) {
    log::info("particles: reusing the bed in " + bed.string());
    HistoryRecords a, b;
    a.stride = sim.pair_history_stride;
    b.stride = sim.surface_history_stride();
    const CheckpointMeta meta = read_checkpoint(sim.comm, bed, sim.particles, a, b);
    const int mat = sim.materials.id(part.str("material"));
    const Vec3 v0 = part.vec3("velocity");
    for (std::size_t i = 0; i < sim.particles.n_owned(); ++i) {
      sim.particles.material[i] = mat;
      sim.particles.v[i] = v0;
      sim.particles.x_list_ref[i] = sim.particles.x[i];
    }
    sim.next_gid = meta.next_gid;
    sim.n_global = meta.n_particles;
    derive_particle_masses(sim);
    return;
  }
  if (submerged) {
    sim.fluid.mode = FluidMode::Drained;
    sim.fluid.water_density = fluid.real("density");
  }
  prepare_bed(deck, sim);
  sim.fluid.mode = FluidMode::Off;  // configure_fluid() decides for the run itself
  if (sim.comm.root()) std::filesystem::create_directories(out);
  sim.comm.barrier();
  save_bed(sim, bed, settings);
  const Vec3 v0 = part.vec3("velocity");
  for (std::size_t i = 0; i < sim.particles.n_owned(); ++i) sim.particles.v[i] = v0;
}

/// particles.hold: the grains in its boxes held, and said so.
void hold_deck_particles(const std::vector<HoldBox>& boxes, Simulation& sim) {
  if (boxes.empty()) return;
  sim.held = hold_particles(boxes, sim.particles, sim.comm);
  log::info("particles: " + std::to_string(sim.held) + " of " + std::to_string(sim.n_global) +
            " held in place (particles.hold)");
}

void report_start(const Simulation& sim, Engine& engine, bool resumed) {
  const double imbalance = engine.particle_imbalance();
  const std::size_t bytes = sim.particles.bytes_allocated() +
                            sim.pair_list.partner.capacity() * sizeof(std::uint32_t) +
                            sim.pair_list.history.capacity() * sizeof(double);
  const double bytes_per = static_cast<double>(sim.comm.sum(static_cast<std::int64_t>(bytes))) /
                           static_cast<double>(std::max<std::int64_t>(1, sim.n_global));
  if (!sim.comm.root()) return;
  const auto& g = sim.decomp.grid();
  std::ostringstream s;
  s.precision(4);
  s << "kerf " << version() << " (" << git_describe() << ") on " << sim.comm.size() << " rank(s)\n"
    << "  case        " << sim.name << (resumed ? " (resumed at step " + std::to_string(sim.step) + ")" : "")
    << "\n"
    << "  particles   " << sim.n_global
    << (sim.particles.has_clumps()
            ? " (members of " + std::to_string(sim.n_global / 4) + " tetrahedral clumps)"
            : "")
    << ", largest radius " << sim.max_radius << " m\n"
    << "  contact     " << contact_model_name(sim.model) << ", skin " << sim.skin << " m\n"
    << "  time step   " << sim.dt() << " s = " << sim.time_step.fraction << " of the "
    << sim.time_step.reference_name << " (" << sim.time_step.reference_time << " s; stable limit "
    << sim.time_step.max_fraction << ")"
    << (sim.time_step.forced_unstable ? "  ** ABOVE THE STABLE LIMIT **" : "") << "\n"
    << "  steps       " << sim.step << " -> " << sim.steps_to_run << " ("
    << static_cast<double>(sim.steps_to_run) * sim.dt() << " s)\n"
    << "  bins        " << g.dims()[0] << " x " << g.dims()[1] << " x " << g.dims()[2] << " of "
    << g.size().x() << " m, blocks of " << sim.balance.block_bins << "^3, particle imbalance " << imbalance
    << "\n"
    << "  memory      " << bytes_per << " bytes/particle (particles + lists)\n";
  const FluidState& fl = sim.fluid;
  s << "  pore water  " << fl.reason << "\n";
  if (fl.mode != FluidMode::Off)
    s << "  regime      pore-Peclet " << fl.peclet << " (" << fl.regime << "; D = " << fl.consolidation
      << " m^2/s, v = " << fl.speed << " m/s, cut depth " << fl.cut_depth << " m), dilatancy pressure ratio "
      << fl.dilatancy_ratio << ", bed porosity " << fl.mean_porosity << ", permeability " << fl.permeability
      << " m^2\n";
  if (fl.mode == FluidMode::Darcy) {
    const CouplingSpec& c = fl.coupling->spec();
    const auto& gs = c.grid;
    s << "  fluid grid  " << gs.cells[0] << " x " << gs.cells[1] << " x " << gs.cells[2] << " cells of "
      << gs.spacing[0] << " x " << gs.spacing[1] << " x " << gs.spacing[2] << " m ("
      << gs.spacing.minCoeff() / fl.mean_diameter << " mean diameters), kernel half-width "
      << c.kernel_half_width << " m, closure " << closure_name(c.closure) << ", ambient " << fl.ambient_top
      << " Pa at the top"
      << (c.cavitation ? ", cavitation at " + std::to_string(c.vapour_pressure) + " Pa" : "") << "\n"
      << "  coupling    every " << fl.interval << " steps ";
    if (fl.start_limit.mode.porosity >= 1.0)
      s << "(no skeleton in the water: no stability limit)";
    else if (fl.start_limit.max_interval >= 1000000)
      s << "(no stability limit: the densest cell, porosity " << fl.start_limit.mode.porosity
        << ", is too loose for the held force to over-correct)";
    else
      s << "(stability limit " << fl.start_limit.max_interval << " steps from the densest cell, porosity "
        << fl.start_limit.mode.porosity << ", " << (fl.undrained ? "undrained" : "drained") << ")";
    s << (fl.interval_from_limit ? ", chosen from it (coupling_interval 0)" : "")
      << (fl.forced_unstable ? "  ** ABOVE THE STABLE LIMIT **" : "") << "\n";
  }
  for (const auto& surf : sim.surfaces)
    s << "  surface     " << surf->name() << ": " << surf->describe() << "\n";
  std::fputs(s.str().c_str(), stdout);
  std::fflush(stdout);
}

nlohmann::json run_json(const Deck& deck, const Simulation& sim, const Engine& engine, double wall,
                        double timed, double pss, bool resumed, const std::filesystem::path& restart_from) {
  nlohmann::json j;
  j["kerf_version"] = version();
  j["git"] = git_describe();
  // PETSc's reductions round as the loaded BLAS does, and a run's trajectory follows them.
  j["blas"] = loaded_blas();
  j["ranks"] = sim.comm.size();
  j["deck"] = yaml_to_json(deck.resolved());
  j["model"] = {{"contact", std::string(contact_model_name(sim.model))},
                {"dt", sim.dt()},
                {"dt_reference", sim.time_step.reference_name},
                {"dt_reference_time", sim.time_step.reference_time},
                {"dt_fraction", sim.time_step.fraction},
                {"dt_forced_unstable", sim.time_step.forced_unstable},
                {"skin", sim.skin}};
  const FluidState& fl = sim.fluid;
  nlohmann::json fluid = {{"requested", fl.requested},
                          {"mode", fl.mode == FluidMode::Off       ? "off"
                                   : fl.mode == FluidMode::Drained ? "drained"
                                                                   : "darcy"},
                          {"reason", fl.reason}};
  if (fl.mode != FluidMode::Off) {
    fluid["peclet"] = fl.peclet;
    fluid["regime"] = fl.regime;
    fluid["consolidation_coefficient"] = fl.consolidation;
    fluid["dilatancy_pressure_ratio"] = fl.dilatancy_ratio;
    fluid["cut_depth"] = fl.cut_depth;
    fluid["speed"] = fl.speed;
    fluid["bed_porosity"] = fl.mean_porosity;
    fluid["bed_permeability"] = fl.permeability;
    fluid["ambient_pressure_top"] = fl.ambient_top;
  }
  if (fl.mode == FluidMode::Darcy) {
    const CouplingSpec& c = fl.coupling->spec();
    const CouplingStats& st = fl.coupling->stats();
    fluid["cells"] = {c.grid.cells[0], c.grid.cells[1], c.grid.cells[2]};
    fluid["cell_size"] = {c.grid.spacing[0], c.grid.spacing[1], c.grid.spacing[2]};
    fluid["cell_over_diameter"] = c.grid.spacing.minCoeff() / fl.mean_diameter;
    fluid["kernel_half_width"] = c.kernel_half_width;
    fluid["closure"] = std::string(closure_name(c.closure));
    fluid["coupling_interval"] = fl.interval;
    fluid["coupling_interval_limit"] = fl.start_limit.max_interval;
    fluid["coupling_interval_from_limit"] = fl.interval_from_limit;
    fluid["coupling_interval_advised"] = fl.start_limit.advised;
    fluid["coupling_interval_limit_min"] = fl.run_limit.max_interval;
    fluid["coupling_limit_min_porosity"] = fl.run_limit.mode.porosity;
    fluid["coupling_limit_min_step"] = fl.run_limit.step;
    fluid["coupling_interval_past_limit_step"] = fl.past_limit_step;
    fluid["coupling_limit_porosity"] = fl.start_limit.mode.porosity;
    fluid["coupling_limit_kind"] = fl.undrained ? "undrained" : "drained";
    fluid["coupling_forced_unstable"] = fl.forced_unstable;
    fluid["exchanges"] = st.exchanges;
    fluid["pressure_oscillation_longest_flips"] = st.oscillation_flips;
    fluid["pressure_oscillation_flips_stop"] = OscillationWatch::kFlipsNeeded;
    fluid["seconds_coarse_grain"] = st.seconds_coarse_grain;
    fluid["seconds_solve"] = st.seconds_solve;
    fluid["seconds_interpolate"] = st.seconds_interpolate;
  }
  j["model"]["fluid"] = fluid;
  j["run"] = {{"resumed", resumed},
              {"restart_from", restart_from.string()},
              {"final_step", sim.step},
              {"final_time", sim.time},
              {"particles", sim.n_global},
              {"removed", sim.removed},
              {"crushed", sim.crushed},
              {"crushed_volume", sim.crushed_volume},
              {"rebuilds", sim.rebuilds},
              {"repartitions", engine.repartitions()},
              {"wall_seconds", wall},
              {"timed_seconds", timed},
              {"particle_steps_per_second", pss}};
  // The overlap the guards saw: a contact law pressed outside its small-strain range.
  const Engine::OverlapRecord& ov = engine.overlap_record();
  j["run"]["max_overlap"] = {{"value", ov.peak},
                             {"step", ov.peak_step},
                             {"warn_limit", sim.guards.warn_overlap},
                             {"stop_limit", sim.guards.max_overlap},
                             {"warned_step", ov.warned_step},
                             {"warning", ov.warning}};
  nlohmann::json phases;
  for (int k = 0; k < static_cast<int>(Phase::Count); ++k)
    phases[std::string(kPhaseNames[static_cast<std::size_t>(k)])] =
        engine.timers().get(static_cast<Phase>(k));
  j["timings_rank0"] = phases;
  return j;
}

/// Mean tool forces over the second half of the run (the steady part of a cut).
void print_tool_means(const Simulation& sim, const RunOutput& output) {
  const auto& rows = output.rows();
  const auto& cols = output.columns();
  if (rows.size() < 2) return;
  // Rows hold means over the steps since the previous row: take those past half way.
  const double half = 0.5 * (rows.front()[0] + rows.back()[0]);
  std::size_t from = 0;
  while (from + 1 < rows.size() && rows[from][0] <= half) ++from;
  auto mean_of = [&](const std::string& prefix) {
    Vec3 mean = Vec3::Zero();
    for (int d = 0; d < 3; ++d) {
      const std::string name = prefix + "xyz"[d];
      const auto col = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), name) - cols.begin());
      for (std::size_t r = from; r < rows.size(); ++r) mean[d] += rows[r][col];
      mean[d] /= static_cast<double>(rows.size() - from);
    }
    return mean;
  };
  for (const auto& surf : sim.surfaces) {
    if (!surf->is_tool()) continue;
    const Vec3 mean = mean_of(surf->name() + "_f");
    std::printf("mean force on %s (steps %lld-%lld): Fx %.5g N, Fy %.5g N, Fz %.5g N\n", surf->name().c_str(),
                static_cast<long long>(rows[from - 1][0]) + 1, static_cast<long long>(rows.back()[0]),
                mean[0], mean[1], mean[2]);
    if (sim.fluid.mode != FluidMode::Darcy) continue;
    const Vec3 water = mean_of(surf->name() + "_water_f");
    std::printf("  of which pore water: Fx %.5g N, Fy %.5g N, Fz %.5g N\n", water[0], water[1], water[2]);
  }
}

}  // namespace

int run_command(const RunOptions& opts) {
  Comm comm(MPI_COMM_WORLD);
  const std::filesystem::path out = opts.out;
  const Deck deck = Deck::load(opts.deck, opts.overrides, run_deck_schema());
  Simulation sim;
  configure_simulation(deck, comm, sim);
  if (sim.name.empty()) sim.name = std::filesystem::path(opts.deck).parent_path().filename().string();
  const std::filesystem::path restart = resolve_restart(opts, out);
  const bool resumed = !restart.empty();
  if (resumed) {
    check_checkpoint_materials(restart, read_checkpoint_meta(comm, restart).deck_yaml, sim.materials);
    configure_bonds(deck, sim);
    sim.bonds.install_pending = false;
    sim.pair_records.stride = sim.pair_history_stride;
    sim.surface_records.stride = sim.surface_history_stride();
    if (clumps_requested(deck)) sim.particles.enable_clumps();
    const CheckpointMeta meta =
        read_checkpoint(comm, restart, sim.particles, sim.pair_records, sim.surface_records);
    derive_particle_masses(sim);
    sim.step = meta.step;
    sim.time = meta.time;
    sim.list_time = meta.list_time;
    sim.next_gid = meta.next_gid;
    sim.removed = meta.removed;
    sim.rebuilds = meta.rebuilds;
    sim.crushed = meta.crushed;
    sim.crushed_volume = meta.crushed_volume;
    sim.held = count_held(sim.particles, comm);
    sim.n_global = meta.n_particles;
    // Checkpoints from before the work column carry none: it starts from 0 there.
    if (meta.surface_work.size() == sim.surfaces.size()) sim.surface_work = meta.surface_work;
    restore_tool_wear(meta.tool_wear, sim);
    if (sim.bonds.model.enabled) {
      if (meta.bonds_initial < 0 || meta.region_bonds_initial.size() != sim.bonds.regions.size())
        throw InputError("bonds", "the checkpoint " + restart.string() +
                                      " was written without these bonds (bonds.model or bonds.damage_regions "
                                      "differ from the run that wrote it)");
      sim.bonds.initial = meta.bonds_initial;
      for (std::size_t k = 0; k < sim.bonds.regions.size(); ++k)
        sim.bonds.regions[k].initial = meta.region_bonds_initial[k];
      // Checkpoints before 2026-12-24 carry no break counts: RunOutput counts cracks.csv's rows.
      const bool counted =
          meta.bonds_broken >= 0 && meta.region_bonds_broken.size() == sim.bonds.regions.size();
      sim.bonds.broken = counted ? meta.bonds_broken : -1;
      for (std::size_t k = 0; k < sim.bonds.regions.size(); ++k)
        sim.bonds.regions[k].broken = counted ? meta.region_bonds_broken[k] : 0;
    }
    if (meta.servo_state.size() != sim.servos.size() * ServoWall::kStateSize)
      throw InputError("walls", "the checkpoint " + restart.string() + " holds the state of " +
                                    std::to_string(meta.servo_state.size() / ServoWall::kStateSize) +
                                    " servo wall(s), the deck has " + std::to_string(sim.servos.size()) +
                                    ": restart with the walls of the run that wrote it");
    restore_servo_state(meta.servo_state, sim.servos, sim.surfaces);
    finalize_particle_dependent(deck, sim);
    finalize_bonds(deck, sim);
    if (sim.dt() != meta.dt) {
      log::warn("the checkpoint was written with dt = " + std::to_string(meta.dt) +
                " s; continuing with it (the deck gives " + std::to_string(sim.dt()) + " s)");
      sim.time_step.dt = meta.dt;
      sim.time_step.fraction = meta.dt / sim.time_step.reference_time;
    }
    log::info("restart: " + restart.string() + " (step " + std::to_string(meta.step) + ", written on " +
              std::to_string(meta.ranks) + " rank(s))");
  } else {
    const std::vector<HoldBox> hold = read_hold_boxes(deck);
    if (!hold.empty() && clumps_requested(deck))
      throw InputError("particles.hold", "held grains with particles.clump are not supported: hold spheres");
    initial_particles(deck, sim, out);
    hold_deck_particles(hold, sim);
    configure_bonds(deck, sim);
    make_clumps(deck, sim);
    finalize_particle_dependent(deck, sim);
    finalize_bonds(deck, sim);
    check_initial_overlaps(sim);
  }
  sim.steps_to_run = requested_steps(deck, sim.dt());
  if (sim.steps_to_run <= 0)
    throw InputError("time.steps", "nothing to run: set time.steps or time.duration > 0");
  configure_fluid(deck, sim, opts.petsc_args, restart);

  // Everything is checked: only now is the output folder touched.
  if (comm.root()) std::filesystem::create_directories(out);
  comm.barrier();
  Engine engine(sim);
  if (resumed)
    engine.resume();
  else
    engine.start();
  report_start(sim, engine, resumed);
  RunOutput output(sim, engine, out, resumed ? sim.step : -1, yaml_text(deck.resolved()));

  const auto t0 = std::chrono::steady_clock::now();
  auto last_progress = t0;
  auto t_timed = t0;
  const std::int64_t first = sim.step;
  const std::int64_t timed_from = std::min(sim.steps_to_run, first + opts.warmup);
  try {
    while (sim.step < sim.steps_to_run) {
      bool want = false;
      if (comm.root() && sim.output.progress_seconds > 0.0) {
        const auto now = std::chrono::steady_clock::now();
        if (std::chrono::duration<double>(now - last_progress).count() >= sim.output.progress_seconds) {
          want = true;
          last_progress = now;
        }
      }
      const StepFlags flags = engine.step(want);
      output.after_step(flags.progress);
      if (sim.step == timed_from) t_timed = std::chrono::steady_clock::now();
    }
  } catch (const GuardError&) {
    // Keep the last good checkpoint untouched; write the failed state beside it.
    const auto file = out / "checkpoint" / ("failed_" + std::to_string(sim.step) + ".h5");
    try {
      output.write_checkpoint_now(file);
      log::error("state at failure written to " + file.string());
    } catch (const std::exception& e) {
      log::error(std::string("could not write the failure checkpoint: ") + e.what());
    }
    throw;
  }
  const auto t_end = std::chrono::steady_clock::now();
  const double wall = std::chrono::duration<double>(t_end - t0).count();
  const double timed = std::chrono::duration<double>(t_end - t_timed).count();
  output.write_final();
  const double pss =
      timed > 0.0 ? static_cast<double>(sim.n_global) * static_cast<double>(sim.step - timed_from) / timed
                  : 0.0;
  // Balance and memory over all ranks (collective, so before the root-only part).
  const double count_imbalance = engine.particle_imbalance();
  const auto rss = static_cast<std::int64_t>(peak_rss_bytes());
  const std::int64_t rss_sum = comm.sum(rss), rss_max = comm.max(rss);
  if (comm.root()) {
    auto info = run_json(deck, sim, engine, wall, timed, pss, resumed, restart);
    info["run"]["particle_count_imbalance"] = count_imbalance;
    info["run"]["peak_rss_bytes_max_rank"] = rss_max;
    info["run"]["peak_rss_bytes_all_ranks"] = rss_sum;
    info["run"]["bytes_per_particle"] =
        sim.n_global > 0 ? static_cast<double>(rss_sum) / static_cast<double>(sim.n_global) : 0.0;
    write_json_file(out / "run.json", info);
    std::printf(
        "done: %lld steps in %.2f s wall (%lld timed in %.2f s), %.4g particle-steps/s, %lld rebuilds, "
        "%lld particles\n",
        static_cast<long long>(sim.step - first), wall, static_cast<long long>(sim.step - timed_from), timed,
        pss, static_cast<long long>(sim.rebuilds), static_cast<long long>(sim.n_global));
    print_tool_means(sim, output);
    std::fflush(stdout);
  }
  return kExitOk;
}

}  // namespace kerf
