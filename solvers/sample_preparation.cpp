#include "sample_preparation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <utility>
#include <vector>

#include "engine.hpp"
#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"
#include "kerf/core/version.hpp"
#include "kerf/io/checkpoint.hpp"
#include "kerf/particles/integrator.hpp"
#include "kerf/setup/build_simulation.hpp"
#include "kerf/setup/sample_generator.hpp"

namespace kerf {

namespace {

/// particles.generate.fine: the band must lie in the region, be at least 4 fine radii
/// wide, and hold finer grains than the rest (or the same ones).
void read_fine_band(const DeckView& f, GenerateSpec& spec) {
  if (!f.has("region_lo") && !f.has("region_hi")) return;
  for (const char* key : {"region_lo", "region_hi", "radius_min", "radius_max"})
    if (!f.has(key)) throw InputError(f.key_path(key), "required with a fine band");
  FineBand& b = spec.fine;
  b.on = true;
  b.lo = f.vec3("region_lo");
  b.hi = f.vec3("region_hi");
  b.radius_min = f.real("radius_min");
  b.radius_max = f.real("radius_max");
  if (b.radius_max < b.radius_min)
    throw InputError(f.key_path("radius_max"),
                     "must be >= radius_min (" + std::to_string(b.radius_min) + " m)");
  // The region's own radii are allowed too: a fully fine bed placed band first, whose band
  // starts from the very spheres of the graded bed of the same seed (the control that
  // isolates what the coarse layer changes).
  const bool same_grains = b.radius_min == spec.radius_min && b.radius_max == spec.radius_max;
  if (b.radius_max > spec.radius_min && !same_grains)
    throw InputError(f.key_path("radius_max"),
                     std::to_string(b.radius_max) + " m is not below the region's radius_min (" +
                         std::to_string(spec.radius_min) +
                         " m): the band holds the finer grains (or the region's own radii)");
  for (int d = 0; d < 3; ++d) {
    if (!(b.hi[d] - b.lo[d] >= 4.0 * b.radius_max))
      throw InputError(f.key_path("region_hi"),
                       "must exceed region_lo by at least 4 radius_max on every axis");
    if (b.lo[d] < spec.lo[d] || b.hi[d] > spec.hi[d])
      throw InputError(f.key_path("region_lo"),
                       "the fine band must lie inside particles.generate.region_lo/hi");
  }
}

GenerateSpec read_spec(const DeckView& gen, const Box& box) {
  for (const char* key : {"region_lo", "region_hi", "radius_min", "radius_max"})
    if (!gen.has(key)) throw InputError(gen.key_path(key), "required when particles.source is generate");
  GenerateSpec spec;
  spec.lo = gen.vec3("region_lo");
  spec.hi = gen.vec3("region_hi");
  spec.radius_min = gen.real("radius_min");
  spec.radius_max = gen.real("radius_max");
  spec.porosity = gen.real("porosity");
  spec.seed = static_cast<std::uint64_t>(gen.integer("seed"));
  if (spec.radius_max < spec.radius_min)
    throw InputError(gen.key_path("radius_max"),
                     "must be >= radius_min (" + std::to_string(spec.radius_min) + " m)");
  for (int d = 0; d < 3; ++d) {
    if (!(spec.hi[d] > spec.lo[d]))
      throw InputError(gen.key_path("region_hi"), "must exceed region_lo in every component");
    if (spec.lo[d] < box.lo[d] || spec.hi[d] > box.hi[d])
      throw InputError(gen.key_path("region_lo"), "the region must lie inside the domain");
    if (spec.hi[d] - spec.lo[d] < 4.0 * spec.radius_max)
      throw InputError(gen.key_path("region_hi"),
                       "the region must be at least 4 radius_max wide on every axis");
  }
  read_fine_band(gen.sub("fine"), spec);
  return spec;
}

void set_scale(Simulation& sim, double scale_now, double scale_new) {
  auto& p = sim.particles;
  for (std::size_t i = 0; i < p.n_owned(); ++i) p.radius[i] *= scale_new / scale_now;
  derive_particle_masses(sim);
}

/// Runs n steps with a progress line (phase, step, kinetic energy, top speed) about
/// every 5 s on rank 0. Returns this rank's largest overlap ratio over the steps.
double run_steps(Engine& engine, Simulation& sim, std::int64_t n, const char* phase) {
  auto last = std::chrono::steady_clock::now();
  double peak = 0.0;
  for (std::int64_t k = 0; k < n; ++k) {
    bool want = false;
    if (sim.comm.root() && std::chrono::steady_clock::now() - last > std::chrono::seconds(5)) {
      want = true;
      last = std::chrono::steady_clock::now();
    }
    const StepFlags flags = engine.step(want);
    peak = std::max({peak, engine.pair_stats().max_overlap_ratio, engine.surface_stats().max_overlap_ratio});
    if (!flags.progress) continue;
    const double ke = sim.comm.sum(kinetic_energy(sim.particles));
    char line[160];
    std::snprintf(line, sizeof line, "prepare: %s, step %lld, KE %.3e J, top speed %.3g m/s", phase,
                  static_cast<long long>(sim.step), ke, flags.max_speed);
    log::info(line);
  }
  return peak;
}

double interior_porosity(const Simulation& sim, const GenerateSpec& spec) {
  const auto& p = sim.particles;
  double top = -INFINITY;
  for (std::size_t i = 0; i < p.n_owned(); ++i) top = std::max(top, p.x[i].z());
  top = sim.comm.max(top);
  const double margin = 2.0 * spec.radius_max;
  Vec3 lo = spec.lo + Vec3::Constant(margin), hi = spec.hi - Vec3::Constant(margin);
  hi.z() = std::min(hi.z(), top - 2.0 * margin);
  double solid = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const Vec3& x = p.x[i];
    if ((x.array() >= lo.array()).all() && (x.array() <= hi.array()).all())
      solid += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
  }
  solid = sim.comm.sum(solid);
  const Vec3 len = hi - lo;
  const double volume = len.x() * len.y() * len.z();
  return volume > 0.0 ? 1.0 - solid / volume : 0.0;
}

}  // namespace

PreparedBed prepare_bed(const Deck& deck, Simulation& sim) {
  const auto t0 = std::chrono::steady_clock::now();
  const DeckView part = deck.root().sub("particles");
  const DeckView gen = part.sub("generate");
  const GenerateSpec spec = read_spec(gen, sim.box);
  const int mat = sim.materials.id(part.str("material"));
  if (gen.real("youngs_modulus") > 0.0 && sim.model != ContactModel::HertzMindlin)
    throw InputError(gen.key_path("youngs_modulus"),
                     "applies to contact.model hertz_mindlin only (the linear law's stiffness is "
                     "materials.<name>.normal_stiffness): remove it or set it to 0");

  // The target porosity sets the particle count. They grow to size in a region taller
  // than the bed, at a solid fraction far from jamming, so growth never locks up.
  constexpr double kGrowthSolidFraction = 0.45;
  const double solid = 1.0 - spec.porosity;
  GenerateSpec growth = spec;
  if (solid > kGrowthSolidFraction) {
    const double height = (spec.hi.z() - spec.lo.z()) * solid / kGrowthSolidFraction;
    growth.hi.z() = std::min(sim.box.hi.z(), spec.lo.z() + height);
    // The band stretches with the region, so it settles back to about where it was given.
    const double stretch = (growth.hi.z() - growth.lo.z()) / (spec.hi.z() - spec.lo.z());
    for (double* z : {&growth.fine.lo.z(), &growth.fine.hi.z()})
      *z = spec.lo.z() + (*z - spec.lo.z()) * stretch;
  }
  const double growth_solid = solid * (spec.hi.z() - spec.lo.z()) / (growth.hi.z() - growth.lo.z());
  if (growth_solid > 0.55)
    throw InputError(
        gen.key_path("region_hi"),
        "the domain is too low above the region to grow the particles without jamming: "
        "raise domain.hi z to at least " +
            std::to_string(spec.lo.z() + (spec.hi.z() - spec.lo.z()) * solid / kGrowthSolidFraction));
  const std::int64_t count = sphere_count_for_porosity(spec);
  const double scale0 = std::min(0.9, std::cbrt(0.05 / growth_solid));
  sim.comm.on_root([&] {
    auto spheres = place_spheres(growth, scale0, count);
    assign_spatial_ids(spheres, sim.box);
    for (const auto& s : spheres) sim.particles.add_owned(s.gid, mat, scale0 * s.radius, 1.0, s.x);
  });
  sim.n_global = sim.comm.sum(static_cast<std::int64_t>(sim.particles.n_owned()));
  sim.next_gid = sim.n_global;
  derive_particle_masses(sim);
  // A stiff material packs as a soft one: growth by 1% stages into Hertz contacts of a
  // rock's modulus flings grains at tens of m/s and leaves a loose, boiling bed. The
  // deck's materials come back after settling; the time step is chosen again then.
  const MaterialTable deck_materials = sim.materials;
  const PairTable run_pairs = sim.pairs;
  const double prep_modulus = gen.real("youngs_modulus");
  if (prep_modulus > 0.0) {
    MaterialTable soft;
    for (int m = 0; m < sim.materials.size(); ++m) {
      Material copy = sim.materials[m];
      copy.youngs_modulus = prep_modulus;
      soft.add(copy);
    }
    sim.materials = soft;
    sim.pairs = PairTable(sim.materials, sim.pair_overrides);
  }
  log::info("prepare: " + std::to_string(sim.n_global) + " spheres (porosity " +
            std::to_string(spec.porosity) + " in the region), growing from " + std::to_string(scale0) +
            " of their size");

  // Time step of the smallest particle at the start size; bins for the final size.
  finalize_particle_dependent(deck, sim);
  sim.max_radius = spec.radius_max;
  if (!(deck.root().sub("contact").real("skin") > 0.0)) sim.skin = 0.1 * (spec.radius_min + spec.radius_max);

  // Growth: the growth region closed by temporary walls (not across periodic axes),
  // no gravity, strong drag, growth friction. Settling keeps the walls but the lid.
  // Tools are set aside while the bed forms (a moving blade would plough through it)
  // and put back at their deck positions afterwards.
  std::vector<std::pair<std::size_t, std::unique_ptr<Surface>>> tools;
  for (std::size_t k = 0; k < sim.surfaces.size(); ++k)
    if (sim.surfaces[k]->is_tool()) tools.emplace_back(k, std::move(sim.surfaces[k]));
  std::erase_if(sim.surfaces, [](const auto& sf) { return !sf; });
  const std::size_t n_deck_surfaces = sim.surfaces.size();
  for (int d = 0; d < 3; ++d) {
    if (sim.box.periodic[static_cast<std::size_t>(d)]) continue;
    for (int side = 0; side < 2; ++side) {
      Vec3 point = side == 0 ? growth.lo : growth.hi, normal = Vec3::Zero();
      normal[d] = side == 0 ? 1.0 : -1.0;
      sim.surfaces.push_back(std::make_unique<PlaneWall>(std::string("prepare_") + "xyz"[d] + "01"[side],
                                                         "particles.generate", mat, point, normal));
    }
  }
  const PairTable deck_pairs = sim.pairs;
  {
    MaterialTable smooth;
    for (int m = 0; m < sim.materials.size(); ++m) {
      Material copy = sim.materials[m];
      copy.friction = gen.real("growth_friction");
      // Grains that stick or resist rolling would not pack: they get both back at settling.
      copy.cohesion = 0.0;
      copy.adhesion = 0.0;
      copy.rolling_friction = 0.0;
      smooth.add(copy);
    }
    sim.pairs = PairTable(smooth, {});
  }
  const Vec3 gravity = sim.gravity;
  sim.gravity = Vec3::Zero();
  // Servo walls stand at their deck poses while the bed forms (the servo starts with the run).
  std::vector<ServoWall> servos;
  std::swap(servos, sim.servos);
  // Settling is not a load test: no grain crushes while the bed forms.
  std::vector<CrushingLaw> crushing;
  std::swap(crushing, sim.crushing);
  Engine engine(sim);
  engine.start();
  const double dt = sim.dt();
  engine.set_drag(1.0 / (200.0 * dt));
  // A stage grows every radius by 1% of its final size, relaxed for a time set by the
  // smallest grains. Coarse grains around a fine band grow by more than a fine grain's
  // 1% in that time, and a fine grain caught between two of them took the pair's overlap
  // on its own radius past the guard (sand_blade graded: seeds 8-11 of 7-11; 0.103 and
  // 0.112 for 8 and 9, guard 0.1). Stages finer by the ratio of the classes' mean radii
  // add at most a fine grain's increment: seeds 7-9 then peak at 0.065-0.068.
  const double size_ratio =
      spec.fine.on
          ? std::max(1.0, (spec.radius_min + spec.radius_max) / (spec.fine.radius_min + spec.fine.radius_max))
          : 1.0;
  const int stages = static_cast<int>(std::ceil((1.0 - scale0) / 0.01 * size_ratio));
  const auto steps_per_stage =
      static_cast<std::int64_t>(std::max(20.0, std::ceil(5.0 * sim.time_step.reference_time / dt)));
  double scale = scale0, growth_peak = 0.0;
  for (int k = 1; k <= stages; ++k) {
    const double next = scale0 + (1.0 - scale0) * k / stages;
    set_scale(sim, scale, next);
    scale = next;
    engine.force_rebuild();
    engine.recompute_forces();
    growth_peak = std::max(growth_peak, run_steps(engine, sim, steps_per_stage, "growing"));
  }
  log::info("prepare: grown in " + std::to_string(stages) + " stages of " + std::to_string(steps_per_stage) +
            " steps; largest overlap / radius " + std::to_string(sim.comm.max(growth_peak)) +
            " (guards.warn_overlap " + std::to_string(sim.guards.warn_overlap) + ", max_overlap " +
            std::to_string(sim.guards.max_overlap) + ")");

  // Settling: lid off. The column first compacts under amplified gravity (a fall of
  // the stretched height takes ~1/sqrt(factor) as long) with growth friction and drag,
  // then relaxes under true gravity with the deck's friction while the drag takes out
  // what kinetic energy is left.
  sim.surfaces.erase(
      std::remove_if(sim.surfaces.begin() + static_cast<std::ptrdiff_t>(n_deck_surfaces), sim.surfaces.end(),
                     [](const auto& sf) { return sf->name() == "prepare_z1"; }),
      sim.surfaces.end());
  sim.surface_lists.clear();
  constexpr double kCompactionGravityFactor = 10.0;
  sim.gravity = kCompactionGravityFactor * gravity;
  engine.set_drag(20.0);
  engine.force_rebuild();
  engine.recompute_forces();
  // The full-size particles allow the case's own time step (Rayleigh time grows with r).
  finalize_particle_dependent(deck, sim);
  const auto settle_steps = static_cast<std::int64_t>(std::ceil(gen.real("settle_time") / sim.dt()));
  run_steps(engine, sim, settle_steps / 2, "compacting");
  sim.gravity = gravity;
  sim.pairs = deck_pairs;
  run_steps(engine, sim, settle_steps * 3 / 10, "settling with friction");
  engine.set_drag(200.0);
  run_steps(engine, sim, settle_steps - settle_steps / 2 - settle_steps * 3 / 10, "coming to rest");
  if (prep_modulus > 0.0) {
    // The soft packing's overlaps (a few 0.1% of a radius under its own weight) would
    // be, at a rock's modulus, hundreds of N per contact, locked in against the bonds
    // made at zero load: their release rings through the undamped bonds for the whole
    // run. Shrinking every radius by the largest overlap ratio leaves no overlap.
    const double ratio = sim.comm.max(
        std::max(engine.pair_stats().max_overlap_ratio, engine.surface_stats().max_overlap_ratio));
    set_scale(sim, 1.0, 1.0 - ratio);
    log::info("prepare: radii shrunk by " + std::to_string(ratio) +
              " (the largest overlap ratio of the soft packing), so the bed starts unloaded");
  }

  auto& p = sim.particles;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    p.v[i].setZero();
    p.omega[i].setZero();
    p.f[i].setZero();
    p.torque[i].setZero();
    p.x_list_ref[i] = p.x[i];
  }
  p.clear_ghosts();
  sim.pair_list.clear();
  sim.surfaces.resize(n_deck_surfaces);
  sim.materials = deck_materials;
  sim.pairs = run_pairs;
  std::swap(servos, sim.servos);
  std::swap(crushing, sim.crushing);
  for (auto& [k, tool] : tools)
    sim.surfaces.insert(sim.surfaces.begin() + static_cast<std::ptrdiff_t>(k), std::move(tool));
  sim.surface_lists.clear();
  sim.step = 0;
  sim.time = 0.0;
  sim.list_time = 0.0;
  sim.rebuilds = 0;

  PreparedBed bed;
  bed.particles = sim.n_global;
  bed.porosity = interior_porosity(sim, spec);
  bed.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  log::info("prepare: settled " + std::to_string(bed.particles) + " particles, interior porosity " +
            std::to_string(bed.porosity) + " (the count was set for " + std::to_string(spec.porosity) +
            "; lower particles.generate.growth_friction for a denser bed, raise it for a looser one), " +
            std::to_string(bed.wall_seconds) + " s");
  return bed;
}

void save_bed(Simulation& sim, const std::filesystem::path& file, const std::string& settings) {
  CheckpointMeta meta;
  meta.next_gid = sim.next_gid;
  meta.removed = sim.removed;
  meta.deck_yaml = settings;
  meta.version = version();
  HistoryRecords pairs, surfaces;
  pairs.stride = sim.pair_history_stride;
  surfaces.stride = sim.surface_history_stride();
  write_checkpoint(sim.comm, file, meta, sim.particles, pairs, surfaces);
}

std::string bed_settings(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) return {};
  try {
    return read_checkpoint_meta(Comm(MPI_COMM_SELF), file).deck_yaml;
  } catch (const Error&) {
    return {};
  }
}

}  // namespace kerf
