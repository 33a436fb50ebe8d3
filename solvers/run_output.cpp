#include "run_output.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <tuple>

#include "kerf/core/log.hpp"
#include "kerf/core/version.hpp"
#include "kerf/io/checkpoint.hpp"
#include "kerf/particles/integrator.hpp"
#include "kerf/setup/fluid_setup.hpp"
#include "tool_wear.hpp"

namespace kerf {

RunOutput::RunOutput(Simulation& sim, Engine& engine, const std::filesystem::path& out,
                     std::int64_t resume_step, std::string deck_yaml)
    : sim_(sim),
      engine_(engine),
      out_(out),
      deck_yaml_(std::move(deck_yaml)),
      series_(out / "series.csv", series_columns(), resume_step, sim.comm.root()),
      started_(std::chrono::steady_clock::now()) {
  if (sim.bonds.model.enabled) {
    if (resume_step >= 0 && sim.comm.root()) load_crack_log(resume_step);
    if (sim.bonds.broken < 0) {
      std::vector<std::int64_t> n{static_cast<std::int64_t>(crack_log_.size())};
      sim.comm.broadcast(n);
      sim.bonds.broken = n[0];
      if (!sim.bonds.regions.empty())
        log::warn("the checkpoint holds no break counts (written before 2026-12-24): damage counts the " +
                  std::to_string(n[0]) + " breaks of cracks.csv, damage_<region> only the breaks from step " +
                  std::to_string(resume_step) + " on");
    }
    cracks_ = SeriesWriter(out / "cracks.csv", {"step", "time", "x", "y", "z", "mode", "a", "b", "set"},
                           resume_step, sim.comm.root());
  }
  if (sim.output.vtk_interval > 0) vtk_ = VtkOutput(sim.comm, out / "vtk", resume_step);
  first_step_ = sim.step;
  if (resume_step < 0) {
    write_series_row();
    if (sim.output.vtk_interval > 0) write_vtk();
  } else {
    last_row_step_ = sim.step;
  }
}

std::vector<std::string> RunOutput::series_columns() const {
  std::vector<std::string> c = {"step",           "time",      "particles",        "removed",
                                "kinetic_energy", "contacts",  "surface_contacts", "max_overlap",
                                "contact_step",   "max_speed", "rebuilds"};
  for (const auto& s : sim_.surfaces) {
    const std::string& n = s->name();
    if (s->is_tool() || s->servo_held())
      for (const char* a : {"_dx", "_dy", "_dz"}) c.push_back(n + a);
    if (s->is_tool() && s->kinematics().rotating()) c.push_back(n + "_angle");
    for (const char* a : {"_fx", "_fy", "_fz"}) c.push_back(n + a);
    if (s->servo_held()) c.push_back(n + "_area");
    if (s->is_tool()) {
      for (const char* a : {"_tx", "_ty", "_tz"}) c.push_back(n + a);
      c.push_back(n + "_power");
      c.push_back(n + "_work");
      if (sim_.fluid.mode == FluidMode::Darcy)
        for (const char* a : {"_water_fx", "_water_fy", "_water_fz"}) c.push_back(n + a);
    }
    if (s->wear() != nullptr)
      for (const char* a : {"_wear_volume", "_wear_depth_max", "_wear_flat_area"}) c.push_back(n + a);
  }
  if (sim_.held > 0)
    for (const char* a : {"held_fx", "held_fy", "held_fz"}) c.push_back(a);
  if (sim_.fluid.mode == FluidMode::Darcy)
    for (const char* a : {"pore_p_min", "pore_p_max", "cavitated_volume", "fluid_iterations"}) c.push_back(a);
  if (!sim_.crushing.empty())
    for (const char* a : {"crushed", "crushed_volume"}) c.push_back(a);
  if (sim_.bonds.model.enabled) {
    for (const char* a : {"bonds", "bonds_broken", "bonds_removed", "damage"}) c.push_back(a);
    for (const DamageRegion& r : sim_.bonds.regions) c.push_back("damage_" + r.name);
  }
  return c;
}

void RunOutput::write_series_row() {
  const auto sums = engine_.take_surface_sums();
  std::vector<double> buf;
  const auto& p = sim_.particles;
  buf.push_back(kinetic_energy(p));
  buf.push_back(engine_.pair_stats().contacts);
  buf.push_back(static_cast<double>(engine_.surface_stats().contacts));
  const std::size_t ns = sim_.surfaces.size();
  for (std::size_t k = 0; k < ns; ++k) {
    // Mean over the steps since the last row; the current step alone for the first row.
    const Vec3 f =
        sums.steps > 0 ? Vec3(sums.force[k] / static_cast<double>(sums.steps)) : sim_.surfaces[k]->step_force;
    const Vec3 t = sums.steps > 0 ? Vec3(sums.torque[k] / static_cast<double>(sums.steps))
                                  : sim_.surfaces[k]->step_torque;
    for (int d = 0; d < 3; ++d) buf.push_back(f[d]);
    for (int d = 0; d < 3; ++d) buf.push_back(t[d]);
  }
  const std::size_t bond_at = buf.size();
  const BondRun& bonds = sim_.bonds;
  if (bonds.model.enabled) {
    const std::vector<double> counts = count_bonds(p, sim_.pair_list, bonds.regions.size());
    buf.insert(buf.end(), counts.begin(), counts.end());
  }
  const std::size_t held_at = buf.size();
  if (sim_.held > 0) {
    const Vec3 h = sums.steps > 0 ? Vec3(sums.held / static_cast<double>(sums.steps)) : Vec3::Zero();
    for (int d = 0; d < 3; ++d) buf.push_back(h[d]);
  }
  sim_.comm.sum_in_place(buf);
  double overlap =
      std::max(engine_.pair_stats().max_overlap_ratio, engine_.surface_stats().max_overlap_ratio);
  overlap = sim_.comm.max(overlap);
  const double contact_step = engine_.contact_step();
  // The fastest grain at this step (Chen et al. compare its speed dry and wet).
  double v2 = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i) v2 = std::max(v2, p.v[i].squaredNorm());
  const double max_speed = std::sqrt(sim_.comm.max(v2));
  std::vector<double> row = {static_cast<double>(sim_.step),
                             sim_.time,
                             static_cast<double>(sim_.n_global),
                             static_cast<double>(sim_.removed),
                             buf[0],
                             buf[1],
                             buf[2],
                             overlap,
                             contact_step,
                             max_speed,
                             static_cast<double>(sim_.rebuilds)};
  const bool darcy = sim_.fluid.mode == FluidMode::Darcy;
  sim_.surface_work.resize(ns, 0.0);
  for (std::size_t k = 0; k < ns; ++k) {
    const Surface& s = *sim_.surfaces[k];
    // The tool force includes the pore water's pressure on it (the same value on every rank).
    const Vec3 water = darcy ? sim_.fluid.surface_water_force[k] : Vec3::Zero();
    double f[3];
    for (int d = 0; d < 3; ++d) f[d] = buf[3 + 6 * k + static_cast<std::size_t>(d)] + water[d];
    const double* t = &buf[3 + 6 * k + 3];
    const Kinematics& kin = s.kinematics();
    if (s.is_tool() || s.servo_held())
      for (int d = 0; d < 3; ++d) row.push_back(s.offset()[d]);
    if (s.is_tool() && kin.rotating()) row.push_back(s.pose().angle);
    for (int d = 0; d < 3; ++d) row.push_back(f[d]);
    if (s.servo_held())
      for (const ServoWall& w : sim_.servos)
        if (w.surface == k) row.push_back(servo_area(w, sim_.surfaces));
    if (s.is_tool()) {
      for (int d = 0; d < 3; ++d) row.push_back(t[d]);
      // Power the tool delivers to the particles: -(force on tool) . velocity, less
      // (torque about the rotation centre) . omega for a rotating one. Velocity and
      // omega are constant, so the power of the mean force is the mean power, and the
      // work grows by it times the time since the last row.
      double power = -(f[0] * kin.velocity[0] + f[1] * kin.velocity[1] + f[2] * kin.velocity[2]);
      if (kin.rotating()) {
        const Vec3 w = kin.omega();
        power -= t[0] * w[0] + t[1] * w[1] + t[2] * w[2];
      }
      sim_.surface_work[k] += power * static_cast<double>(sums.steps) * sim_.dt();
      row.push_back(power);
      row.push_back(sim_.surface_work[k]);
      if (darcy)
        for (int d = 0; d < 3; ++d) row.push_back(water[d]);
    }
    if (const MeshWear* wear = s.wear()) {
      const WearMap m = wear->map(global_wear_counts(sim_.comm, *wear), s.name());
      row.insert(row.end(), {m.total, m.depth_max, m.flat_area});
    }
  }
  if (sim_.held > 0)
    for (int d = 0; d < 3; ++d) row.push_back(buf[held_at + static_cast<std::size_t>(d)]);
  if (darcy) {
    const CouplingStats& st = sim_.fluid.coupling->stats();
    const bool solved = st.exchanges > 0;
    const PressureGrid& grid = sim_.fluid.coupling->grid();
    // Before the first solve the grid holds the still-water start.
    row.push_back(solved ? st.p_min : grid.min(FluidField::Pressure));
    row.push_back(solved ? st.p_max : grid.max(FluidField::Pressure));
    row.push_back(st.cavitated_volume);
    row.push_back(static_cast<double>(st.iterations));
  }
  if (!sim_.crushing.empty()) row.insert(row.end(), {static_cast<double>(sim_.crushed), sim_.crushed_volume});
  if (bonds.model.enabled) {
    write_cracks();  // counts this row's breaks
    auto damage = [](std::int64_t broken, std::int64_t initial) {
      return initial > 0 ? static_cast<double>(broken) / static_cast<double>(initial) : 0.0;
    };
    const double now = std::round(buf[bond_at]);
    row.push_back(now);
    row.push_back(static_cast<double>(bonds.broken));
    row.push_back(static_cast<double>(bonds.initial - bonds.broken) - now);
    row.push_back(damage(bonds.broken, bonds.initial));
    for (const DamageRegion& r : bonds.regions) row.push_back(damage(r.broken, r.initial));
  }
  series_.write_row(row);
  if (sim_.comm.root()) rows_.push_back(row);
  last_row_step_ = sim_.step;
}

namespace {

/// A crack event from its cracks.csv row (step, time, x, y, z, mode, a, b, set).
CrackEvent crack_from_row(const std::vector<double>& r) {
  CrackEvent e;
  e.step = static_cast<std::int64_t>(r[0]);
  e.time = r[1];
  e.x = Vec3(r[2], r[3], r[4]);
  e.mode = static_cast<BondFailure>(static_cast<int>(r[5]));
  e.a = static_cast<std::int64_t>(r[6]);
  e.b = static_cast<std::int64_t>(r[7]);
  e.set = static_cast<int>(r[8]);
  return e;
}

}  // namespace

void RunOutput::write_cracks() {
  // cracks.csv's nine columns, then the bond's damage regions (a mask a double holds exactly).
  constexpr std::size_t kColumns = 9, kFields = kColumns + 1;
  std::vector<double> mine;
  for (const CrackEvent& e : sim_.bonds.events)
    mine.insert(mine.end(), {static_cast<double>(e.step), e.time, e.x.x(), e.x.y(), e.x.z(),
                             static_cast<double>(e.mode), static_cast<double>(e.a), static_cast<double>(e.b),
                             static_cast<double>(e.set), static_cast<double>(e.regions)});
  sim_.bonds.events.clear();
  std::vector<std::byte> bytes(mine.size() * sizeof(double));
  std::memcpy(bytes.data(), mine.data(), bytes.size());
  const std::vector<std::byte> all = sim_.comm.all_gather(bytes);
  std::vector<double> values(all.size() / sizeof(double));
  std::memcpy(values.data(), all.data(), values.size() * sizeof(double));
  // Every rank counts every break, so all agree on the damage columns.
  BondRun& b = sim_.bonds;
  for (std::size_t k = 0; k + kFields <= values.size(); k += kFields) {
    ++b.broken;
    const auto mask = static_cast<std::uint64_t>(values[k + kColumns]);
    for (std::size_t r = 0; r < b.regions.size(); ++r)
      if (mask & (std::uint64_t{1} << r)) ++b.regions[r].broken;
  }
  if (!sim_.comm.root()) return;
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k + kFields <= values.size(); k += kFields)
    rows.emplace_back(values.begin() + static_cast<std::ptrdiff_t>(k),
                      values.begin() + static_cast<std::ptrdiff_t>(k + kColumns));
  // (step, a, b) is unique: the order of the ranks' parts does not matter.
  std::sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) {
    return std::tie(x[0], x[6], x[7]) < std::tie(y[0], y[6], y[7]);
  });
  for (const auto& r : rows) {
    cracks_.write_row(r);
    crack_log_.push_back(crack_from_row(r));
  }
}

void RunOutput::load_crack_log(std::int64_t up_to_step) {
  std::ifstream in(out_ / "cracks.csv");
  std::string line;
  if (!std::getline(in, line)) return;  // header
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() < 9 || static_cast<std::int64_t>(v[0]) > up_to_step) continue;
    crack_log_.push_back(crack_from_row(v));
  }
}

GridBlock RunOutput::cell_block(FluidField field, const std::string& name) const {
  const PressureGrid& grid = sim_.fluid.coupling->grid();
  GridBlock b = owned_grid_block(grid, name);
  grid.visit(field, [&](int i, int j, int k, double v) { b.values[b.offset(i, j, k)] = v; });
  return b;
}

void RunOutput::append_watch_blocks(std::vector<GridBlock>& grids) const {
  const PoreCoupling& coupling = *sim_.fluid.coupling;
  if (!coupling.watch_started()) return;  // the same on every rank: exchanges are collective
  std::array<GridBlock, 3> watch;
  for (std::size_t f = 0; f < watch.size(); ++f)
    watch[f] = owned_grid_block(coupling.grid(), kOscillationWatchFields[f]);
  coupling.visit_watch([&](int i, int j, int k, double change, int in_a_row, int most) {
    const std::size_t at = watch[0].offset(i, j, k);
    watch[0].values[at] = change;
    watch[1].values[at] = in_a_row;
    watch[2].values[at] = most;
  });
  for (GridBlock& b : watch) grids.push_back(std::move(b));
}

void RunOutput::write_vtk() {
  if (sim_.bonds.model.enabled) count_particle_bonds(sim_.particles, sim_.pair_list);
  vtk_.write_particles(sim_.step, sim_.time, sim_.particles);
  std::vector<SurfaceMesh> meshes;
  const auto forces = engine_.global_step_forces();
  for (std::size_t k = 0; k < sim_.surfaces.size(); ++k) {
    SurfaceMesh m;
    m.name = sim_.surfaces[k]->name();
    sim_.surfaces[k]->triangulate(m.points, m.triangles);
    m.force = forces[k];
    if (const MeshWear* wear = sim_.surfaces[k]->wear()) {
      WearMap map = wear->map(global_wear_counts(sim_.comm, *wear), m.name);
      m.wear_volume = std::move(map.volume);
      m.wear_depth = std::move(map.depth);
    }
    meshes.push_back(std::move(m));
  }
  vtk_.write_surfaces(sim_.step, sim_.time, meshes);
  if (sim_.fluid.mode == FluidMode::Darcy) write_fluid_vtk();
  if (sim_.bonds.model.enabled) {
    write_cracks();
    PointCloud cloud;
    std::vector<double> mode, time, set;
    for (const CrackEvent& e : crack_log_) {
      cloud.points.push_back(e.x);
      mode.push_back(static_cast<double>(e.mode));
      time.push_back(e.time);
      set.push_back(static_cast<double>(e.set));
    }
    cloud.fields = {{"mode", std::move(mode)}, {"time", std::move(time)}, {"set", std::move(set)}};
    vtk_.write_cracks(sim_.step, sim_.time, cloud);
  }
}

void RunOutput::write_fluid_vtk() {
  PressureGrid& grid = sim_.fluid.coupling->grid();
  grid.compute_gradients();  // Darcy flux of the current pressure
  const FluidGridSpec& g = grid.spec();
  CellGridPiece piece;
  piece.origin = g.lo;
  piece.spacing = g.spacing;
  piece.dims = g.cells;
  const CellWindow own = grid.owned();
  piece.lo = own.lo;
  piece.n = own.n;
  const std::pair<const char*, FluidField> fields[] = {
      {"pressure", FluidField::Pressure},         {"porosity", FluidField::Porosity},
      {"permeability", FluidField::Permeability}, {"darcy_flux_x", FluidField::FluxX},
      {"darcy_flux_y", FluidField::FluxY},        {"darcy_flux_z", FluidField::FluxZ},
      {"strain_rate", FluidField::Source}};
  for (const auto& [name, field] : fields) piece.fields.emplace_back(name, cell_block(field, name).values);
  // Excess over still water and the cavitated flag, for colouring in ParaView.
  std::vector<double> excess(own.size()), cavitated(own.size());
  grid.visit(FluidField::Pressure, [&](int i, int j, int k, double p) {
    const std::size_t a = own.index(i - own.lo[0], j - own.lo[1], k - own.lo[2]);
    excess[a] = p - g.hydrostatic.pressure_at(grid.centre(i, j, k), g.gravity, g.water_density);
    cavitated[a] = grid.cavitated(p) ? 1.0 : 0.0;
  });
  piece.fields.emplace_back("excess_pressure", std::move(excess));
  piece.fields.emplace_back("cavitated", std::move(cavitated));
  vtk_.write_cells(sim_.step, sim_.time, piece);
}

void RunOutput::write_checkpoint_now(const std::filesystem::path& file) {
  HistoryRecords pairs, surfaces;
  engine_.collect_history(pairs, surfaces);
  CheckpointMeta meta;
  meta.step = sim_.step;
  meta.time = sim_.time;
  meta.dt = sim_.dt();
  meta.list_time = sim_.list_time;
  meta.next_gid = sim_.next_gid;
  meta.removed = sim_.removed;
  meta.rebuilds = sim_.rebuilds;
  meta.crushed = sim_.crushed;
  meta.crushed_volume = sim_.crushed_volume;
  meta.surface_work = sim_.surface_work;
  meta.tool_wear = tool_wear_words(sim_);
  meta.deck_yaml = deck_yaml_;
  meta.version = version();
  meta.servo_state = servo_state(sim_.servos);
  if (sim_.bonds.model.enabled) {
    // Breaks up to this step are on disk before a restart could begin from it.
    write_cracks();
    cracks_.flush();
    meta.bonds_initial = sim_.bonds.initial;
    meta.bonds_broken = sim_.bonds.broken;
    for (const DamageRegion& r : sim_.bonds.regions) {
      meta.region_bonds_initial.push_back(r.initial);
      meta.region_bonds_broken.push_back(r.broken);
    }
  }
  if (sim_.comm.root()) std::filesystem::create_directories(file.parent_path());
  sim_.comm.barrier();
  std::vector<GridBlock> grids;
  if (sim_.fluid.mode == FluidMode::Darcy) {
    grids.push_back(cell_block(FluidField::Pressure, "pressure"));
    append_watch_blocks(grids);
  }
  write_checkpoint(sim_.comm, file, meta, sim_.particles, pairs, surfaces, grids);
}

void RunOutput::after_step(bool progress_due) {
  const auto& o = sim_.output;
  if (sim_.step % o.series_interval == 0) write_series_row();
  if (o.vtk_interval > 0 && sim_.step % o.vtk_interval == 0) write_vtk();
  if (o.checkpoint_interval > 0 && sim_.step % o.checkpoint_interval == 0) {
    write_checkpoint_now(checkpoint_path(out_ / "checkpoint", sim_.step));
    if (sim_.comm.root()) prune_checkpoints(out_ / "checkpoint", o.checkpoint_keep);
  }
  if (progress_due) print_progress();
}

void RunOutput::write_final() {
  if (last_row_step_ != sim_.step) write_series_row();
  series_.flush();
  cracks_.flush();
  if (sim_.output.vtk_interval > 0 && sim_.step % sim_.output.vtk_interval != 0) write_vtk();
  const auto file = checkpoint_path(out_ / "checkpoint", sim_.step);
  if (!std::filesystem::exists(file)) write_checkpoint_now(file);
  if (sim_.comm.root()) prune_checkpoints(out_ / "checkpoint", sim_.output.checkpoint_keep);
}

void RunOutput::print_progress() {
  const double ke = sim_.comm.sum(kinetic_energy(sim_.particles));
  double overlap =
      std::max(engine_.pair_stats().max_overlap_ratio, engine_.surface_stats().max_overlap_ratio);
  overlap = sim_.comm.max(overlap);
  if (!sim_.comm.root()) return;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const auto done = sim_.step - first_step_;
  const double pss = wall > 0.0 ? static_cast<double>(sim_.n_global) * static_cast<double>(done) / wall : 0.0;
  const double eta =
      done > 0 ? wall / static_cast<double>(done) * static_cast<double>(sim_.steps_to_run - sim_.step) : 0.0;
  char line[256];
  std::snprintf(line, sizeof line,
                "step %lld/%lld (%3.0f%%)  t = %.4e s  %.3g particle-steps/s  ETA %dm%02ds  KE = %.3e J  "
                "max overlap/r = %.2e",
                static_cast<long long>(sim_.step), static_cast<long long>(sim_.steps_to_run),
                100.0 * static_cast<double>(sim_.step) /
                    static_cast<double>(std::max<std::int64_t>(1, sim_.steps_to_run)),
                sim_.time, pss, static_cast<int>(eta / 60), static_cast<int>(std::fmod(eta, 60.0)), ke,
                overlap);
  log::info(line);
}

}  // namespace kerf
