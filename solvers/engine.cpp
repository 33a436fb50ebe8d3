#include "engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>

#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"
#include "kerf/core/number_text.hpp"
#include "kerf/geometry/grain_crushing.hpp"
#include "kerf/neighbor/pair_list_builder.hpp"
#include "kerf/parallel/partitioner.hpp"
#include "kerf/particles/clump_motion.hpp"
#include "kerf/particles/integrator.hpp"
#include "kerf/particles/pack.hpp"
#include "kerf/setup/fluid_setup.hpp"

namespace kerf {

namespace {

// Surface poses of the current lists: prescribed surfaces at list_time, servo walls where
// they were at the last list build.
std::vector<Pose> list_poses(const Simulation& sim) {
  std::vector<Pose> out;
  for (const auto& s : sim.surfaces) out.push_back(s->kinematics().pose(sim.list_time));
  for (const ServoWall& w : sim.servos) out[w.surface].offset = w.list_offset;
  return out;
}

/// How far any point of any surface may have moved since the lists were built (the
/// translation, plus for a rotating one |omega| dt times its reach from the axis).
double max_tool_shift(const Simulation& sim) {
  double shift = 0.0;
  for (const auto& s : sim.surfaces)
    if (!s->servo_held()) shift = std::max(shift, s->max_shift_since(sim.list_time));
  for (const ServoWall& w : sim.servos) shift = std::max(shift, (w.offset - w.list_offset).norm());
  return shift;
}

// What a rank knows about a guard violation, gathered so rank 0 can name the culprit.
struct Culprit {
  double value = -1.0;
  std::int64_t gid = -1;
  std::int64_t other = -1;
  double overlap = 0.0;  ///< overlap / radius of the contact that tripped the contact-step guard
  double x[3] = {0, 0, 0};
  double v[3] = {0, 0, 0};
  double radius = 0.0, other_radius = 0.0;  ///< of the contact's particles (0: not on this rank)
};

/// Position of the contact's first particle and both radii, for the message: a squeezed
/// grain is told from a pressed pair of large ones by its size.
void locate_pair(const ParticleStore& p, Culprit& c) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.gid[i] == c.gid && c.radius == 0.0) {
      c.radius = p.radius[i];
      std::memcpy(c.x, p.x[i].data(), sizeof(c.x));
    }
    if (c.other >= 0 && p.gid[i] == c.other) c.other_radius = p.radius[i];
  }
}

Culprit worst_of(const Comm& comm, const Culprit& mine) {
  std::vector<std::byte> bytes(sizeof(Culprit));
  std::memcpy(bytes.data(), &mine, sizeof(Culprit));
  const auto all = comm.all_gather(bytes);
  Culprit best;
  for (std::size_t off = 0; off + sizeof(Culprit) <= all.size(); off += sizeof(Culprit)) {
    Culprit c;
    std::memcpy(&c, all.data() + off, sizeof(Culprit));
    if (c.value > best.value) best = c;
  }
  return best;
}

std::string vec_text(const double* a) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << a[0] << ", " << a[1] << ", " << a[2] << ")";
  return s.str();
}

// Before any cost is measured a particle weighs this much against the unit cost METIS
// gives every block (scanning its empty bins), so an empty region does not pull work.
constexpr std::int64_t kStartParticleWeight = 32;

/// This rank's deepest contact, where it holds the run's deepest (`overlap_ratio`, the
/// reduced value of the last force evaluation); value -1 elsewhere, for worst_of.
Culprit deepest_contact(const ParticleStore& p, const PairForceStats& pairs,
                        const SurfaceForceStats& surfaces, double mine_ratio, double overlap_ratio) {
  Culprit c;
  if (mine_ratio != overlap_ratio) return c;
  c.value = overlap_ratio;
  if (pairs.max_overlap_ratio >= surfaces.max_overlap_ratio) {
    c.gid = pairs.worst_a;
    c.other = pairs.worst_b;
  } else {
    c.gid = surfaces.worst_gid;
    c.other = -2 - surfaces.worst_surface;
  }
  locate_pair(p, c);
  return c;
}

/// "particle A (r, at x) and particle B (r)" or "... and surface 'name'".
template <class Surfaces>
std::string contact_text(const Culprit& c, const Surfaces& surfaces) {
  const std::string partner =
      c.other >= 0 ? "particle " + std::to_string(c.other) + " (r = " + number_text(c.other_radius, 4) + " m)"
                   : "surface '" + surfaces[static_cast<std::size_t>(-2 - c.other)]->name() + "'";
  return "particle " + std::to_string(c.gid) + " (r = " + number_text(c.radius, 4) + " m, at " +
         vec_text(c.x) + ") and " + partner;
}

}  // namespace

void Engine::start() {
  sim_.decomp = Decomposition(sim_.comm, sim_.box, sim_.bin_size(), sim_.balance.block_bins);
  for (auto& s : sim_.surfaces) s->set_time(sim_.time);
  sim_.list_time = sim_.time;
  sim_.decomp.repartition(sim_.decomp.block_weights(sim_.particles, kStartParticleWeight, {}));
  sim_.pair_records.stride = sim_.pair_history_stride;
  sim_.surface_records.stride = sim_.surface_history_stride();
  sim_.pair_list.stride = sim_.contact_history;
  sim_.pair_list.bond_stride = sim_.pair_history_stride - sim_.contact_history;
  rebuild(true);
  if (sim_.bonds.install_pending) install_bonds_now();
  compute_forces(false);
  control_servos();
  accumulate_surface_sums();
  sums_ = SurfaceSums{};
}

void Engine::install_bonds_now() {
  Simulation& s = sim_;
  BondRun& b = s.bonds;
  std::vector<RegionBox> boxes;
  for (const DamageRegion& r : b.regions) boxes.push_back({r.lo, r.hi});
  install_bonds(s.particles, s.pair_list, b.model, s.box, boxes);
  std::vector<double> counts = count_bonds(s.particles, s.pair_list, boxes.size());
  const double made = counts[0];
  s.comm.sum_in_place(counts);
  b.initial = std::llround(counts[0]);
  for (std::size_t k = 0; k < b.regions.size(); ++k) b.regions[k].initial = std::llround(counts[k + 1]);
  b.local_bonds = made;
  b.install_pending = false;
}

void Engine::resume() {
  sim_.decomp = Decomposition(sim_.comm, sim_.box, sim_.bin_size(), sim_.balance.block_bins);
  for (auto& s : sim_.surfaces) s->set_time(sim_.time);
  sim_.decomp.repartition(sim_.decomp.block_weights(sim_.particles, kStartParticleWeight, {}));
  sim_.pair_list.stride = sim_.contact_history;
  sim_.pair_list.bond_stride = sim_.pair_history_stride - sim_.contact_history;
  // The lists are a function of x_list_ref and list_time, both restored: the same
  // lists as the uninterrupted run, without touching positions.
  rebuild(false);
  last_balance_step_ = sim_.step;
  // Grains marked crushed in the step before the checkpoint leave at the next step, as
  // they would have without the restart.
  const ParticleStore& p = sim_.particles;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    if (p.flags[i] & kFlagCrushed) crush_pending_ = true;
}

StepFlags Engine::step(bool want_progress) {
  StepFlags flags;
  Simulation& s = sim_;
  const double dt = s.dt();
  const double t_new = static_cast<double>(s.step + 1) * dt;

  double max_d2 = 0.0, max_v2 = 0.0;
  bool nan_found = false;
  {
    ScopedPhase ph(timers_, Phase::Integrate);
    max_d2 = verlet_first_half(s.particles, dt, s.gravity);
    if (s.particles.has_clumps()) max_d2 = std::max(max_d2, clump_first_half(s.particles, dt, s.gravity));
    for (std::size_t i = 0; i < s.particles.n_owned(); ++i) {
      const double v2 = s.particles.v[i].squaredNorm();
      if (!(v2 <= max_v2)) {
        if (std::isnan(v2))
          nan_found = true;
        else
          max_v2 = v2;
      }
    }
    if (std::isnan(max_d2)) nan_found = true;
    for (auto& surf : s.surfaces) surf->set_time(t_new);
    for (ServoWall& w : s.servos) advance_servo_wall(w, *s.surfaces[w.surface], dt);
  }

  // One reduction per step carries the rebuild criterion, the guards and the progress wish.
  double red[7] = {max_d2,
                   max_v2,
                   nan_found ? 1.0 : 0.0,
                   last_overlap_ratio_,
                   want_progress ? 1.0 : 0.0,
                   last_step_omega_,
                   crush_pending_ ? 1.0 : 0.0};
  {
    ScopedPhase ph(timers_, Phase::Comm);
    MPI_Allreduce(MPI_IN_PLACE, red, 7, MPI_DOUBLE, MPI_MAX, s.comm.raw());
  }
  flags.progress = red[4] > 0.0;
  flags.max_speed = std::sqrt(red[1]);
  check_guards(red[1], red[2] > 0.0, red[3], red[5]);

  const double half_skin = 0.5 * s.skin;
  // A crushed grain leaves at a list build, before it is pressed again.
  const bool due = red[0] > half_skin * half_skin || max_tool_shift(s) > half_skin || red[6] > 0.0;
  s.time = t_new;
  if (due) {
    rebuild(true);
    flags.rebuilt = true;
  } else {
    ScopedPhase ph(timers_, Phase::Comm);
    s.decomp.update_ghosts(s.particles);
  }
  compute_forces(true);
  control_servos();
  {
    ScopedPhase ph(timers_, Phase::Integrate);
    if (s.local_damping > 0.0) apply_local_damping(s.particles, s.local_damping, s.gravity);
    verlet_second_half(s.particles, dt, s.gravity);
    if (s.particles.has_clumps()) clump_second_half(s.particles, dt, s.gravity, s.local_damping);
    if (drag_rate_ > 0.0) {
      const double keep = 1.0 - std::min(1.0, drag_rate_ * dt);
      for (std::size_t i = 0; i < s.particles.n_owned(); ++i) {
        s.particles.v[i] *= keep;
        s.particles.omega[i] *= keep;
        if (s.particles.is_member(i)) s.particles.body_v[i] *= keep;  // the body slows as one
      }
    }
  }
  ++s.step;
  if (s.fluid.mode == FluidMode::Darcy && s.step % s.fluid.interval == 0) exchange_pore_water();
  accumulate_surface_sums();
  return flags;
}

double Engine::contact_step() const {
  const double mine[4] = {pair_stats_.max_overlap_ratio, pair_stats_.step_omega,
                          surface_stats_.max_overlap_ratio, surface_stats_.step_omega};
  std::vector<std::byte> bytes(sizeof(mine));
  std::memcpy(bytes.data(), mine, sizeof(mine));
  const auto all = sim_.comm.all_gather(bytes);
  double best[4] = {0.0, 0.0, 0.0, 0.0};
  for (std::size_t off = 0; off + sizeof(mine) <= all.size(); off += sizeof(mine)) {
    double r[4];
    std::memcpy(r, all.data() + off, sizeof(r));
    // A pair across a rank boundary is evaluated on both ranks, with the same value.
    for (int k = 0; k < 4; k += 2)
      if (r[k] > best[k] || (r[k] == best[k] && r[k + 1] > best[k + 1])) {
        best[k] = r[k];
        best[k + 1] = r[k + 1];
      }
  }
  return std::max(best[1], best[3]);
}

void Engine::warn_overlap(double overlap_ratio) {
  Simulation& s = sim_;
  const Culprit c = worst_of(
      s.comm, deepest_contact(s.particles, pair_stats_, surface_stats_, last_overlap_ratio_, overlap_ratio));
  std::ostringstream msg;
  msg.precision(6);
  msg << "step " << s.step + 1 << " (t = " << s.time << " s): overlap / radius reached " << c.value
      << " (guards.warn_overlap = " << s.guards.warn_overlap << ") between " << contact_text(c, s.surfaces)
      << ": the contact law is outside its small-strain range there; the run goes on up to "
         "guards.max_overlap = "
      << s.guards.max_overlap << surface_loads();
  overlap_.warned_step = s.step + 1;
  overlap_.warned_value = c.value;
  overlap_.warning = msg.str();
  if (s.comm.root()) log::warn(overlap_.warning);
}

void Engine::check_guards(double max_v2, bool nan_found, double overlap_ratio, double step_omega) {
  Simulation& s = sim_;
  const bool speed = max_v2 > s.guards.max_speed * s.guards.max_speed;
  const bool overlap = overlap_ratio > s.guards.max_overlap;
  if (overlap_ratio > overlap_.peak) {
    overlap_.peak = overlap_ratio;
    overlap_.peak_step = s.step + 1;
  }
  // A contact pressed past the warning is a loss of accuracy, not of stability (the
  // contact-step guard bounds that): said once, with the contact, and the run goes on.
  if (!overlap && overlap_.warned_step < 0 && overlap_ratio > s.guards.warn_overlap)
    warn_overlap(overlap_ratio);
  // step_omega bounds the deepest contacts' value from above; only past the limit is the
  // exact (gathered) value needed. Every rank holds the same step_omega, so all gather.
  if (step_omega > s.guards.max_contact_step) step_omega = contact_step();
  const bool stiff = step_omega > s.guards.max_contact_step;
  if (!nan_found && !speed && !overlap && !stiff) return;
  const auto& p = s.particles;
  Culprit mine;
  std::string what;
  if (nan_found) {
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      if (!p.x[i].allFinite() || !p.v[i].allFinite()) {
        mine.value = 1.0;
        mine.gid = p.gid[i];
        std::memcpy(mine.x, p.x[i].data(), sizeof(mine.x));
        std::memcpy(mine.v, p.v[i].data(), sizeof(mine.v));
        break;
      }
    what = "a non-finite position or velocity";
  } else if (speed) {
    for (std::size_t i = 0; i < p.n_owned(); ++i) {
      const double v2 = p.v[i].squaredNorm();
      if (v2 > mine.value) {
        mine.value = v2;
        mine.gid = p.gid[i];
        std::memcpy(mine.x, p.x[i].data(), sizeof(mine.x));
        std::memcpy(mine.v, p.v[i].data(), sizeof(mine.v));
      }
    }
  } else if (overlap) {
    mine = deepest_contact(p, pair_stats_, surface_stats_, last_overlap_ratio_, overlap_ratio);
  } else if (pair_stats_.step_omega == step_omega) {
    mine.value = step_omega;
    mine.gid = pair_stats_.worst_a;
    mine.other = pair_stats_.worst_b;
    mine.overlap = pair_stats_.max_overlap_ratio;
    locate_pair(p, mine);
  } else if (surface_stats_.step_omega == step_omega) {
    mine.value = step_omega;
    mine.gid = surface_stats_.worst_gid;
    mine.other = -2 - surface_stats_.worst_surface;
    mine.overlap = surface_stats_.max_overlap_ratio;
    locate_pair(p, mine);
  }
  const Culprit c = worst_of(s.comm, mine);
  std::ostringstream msg;
  msg.precision(6);
  msg << "step " << s.step + 1 << " (t = " << s.time << " s): ";
  if (nan_found) {
    msg << "particle " << c.gid << " has " << what << ": x = " << vec_text(c.x) << ", v = " << vec_text(c.v)
        << ". Usually the time step is too large for the stiffness (dt is " << s.time_step.fraction
        << " of the " << s.time_step.reference_name << ")";
  } else if (speed) {
    msg << "particle " << c.gid << " at " << vec_text(c.x) << " moves at " << std::sqrt(c.value)
        << " m/s, above guards.max_speed = " << s.guards.max_speed << " m/s (energy blow-up; dt is "
        << s.time_step.fraction << " of the " << s.time_step.reference_name << ")";
  } else {
    if (overlap) {
      msg << "overlap / radius reached " << c.value << " (limit guards.max_overlap = " << s.guards.max_overlap
          << ") between " << contact_text(c, s.surfaces)
          << ": the contact is too soft for the load, or a tool moves too fast into the bed"
          << (s.crushing.empty()
                  ? std::string(", or a grain is held in a force chain that nothing relieves (a real grain "
                                "crushes: materials.<name>.crushing_strength)")
                  : std::string());
    } else {
      msg << "dt sqrt(k_n / m*) reached " << c.value
          << " (limit guards.max_contact_step = " << s.guards.max_contact_step << ") at the contact of "
          << contact_text(c, s.surfaces) << ", pressed to overlap / radius " << c.overlap << ": dt ("
          << s.time_step.fraction << " of the " << s.time_step.reference_name
          << ") is too long for that contact's stiffness at that overlap; lower time.dt_fraction, or find "
             "what presses the contact so hard";
    }
    msg << surface_loads();
  }
  throw GuardError(msg.str());
}

std::string Engine::surface_loads() const {
  // Collective, as the guard's decision is. A contact pressed this deep is most often the
  // end of a force chain between a tool and a wall: the two bear the load together.
  const std::vector<Vec3> forces = global_step_forces();
  std::vector<std::size_t> order(forces.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return forces[a].norm() > forces[b].norm(); });
  std::string text;
  for (std::size_t n = 0; n < std::min<std::size_t>(3, order.size()); ++n) {
    const double f = forces[order[n]].norm();
    if (!(f > 0.0)) break;
    text += (text.empty() ? "; the surfaces bearing the most force then: '" : ", '") +
            sim_.surfaces[order[n]]->name() + "' " + number_text(f, 4) + " N";
  }
  return text;
}

void Engine::apply_due_maintenance() {
  Simulation& s = sim_;
  auto& p = s.particles;
  const BinGrid& g = s.decomp.grid();
  const Vec3 len = s.box.length();
  std::vector<std::uint8_t> keep(p.n_owned(), 1);
  bool any_gone = false;
  std::int64_t crushed = 0;
  double crushed_volume = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    // A clump wraps and leaves as one body, by its centre.
    const bool member = p.is_member(i);
    Int3 wrap{};
    g.locate(member ? p.body_x[i] : p.x[i], wrap);
    for (int d = 0; d < 3; ++d)
      if (wrap[d] != 0) {
        p.x[i][d] += wrap[d] * len[d];
        if (member) p.body_x[i][d] += wrap[d] * len[d];
      }
    if (p.flags[i] & kFlagCrushed) {
      keep[i] = 0;
      any_gone = true;
      ++crushed;
      crushed_volume += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    } else if (!s.box.inside(member ? p.body_x[i] : p.x[i])) {
      keep[i] = 0;
      any_gone = true;
    }
    p.set_list_reference(i);
  }
  for (ServoWall& w : s.servos) w.list_offset = w.offset;
  std::int64_t gone = 0;
  if (any_gone) {
    gone = static_cast<std::int64_t>(std::count(keep.begin(), keep.end(), 0));
    p.compact_owned(keep);
  }
  // One sum over the ranks: the grains gone, those of them crushed, and their volume.
  std::vector<double> sums = {static_cast<double>(gone), static_cast<double>(crushed), crushed_volume};
  s.comm.sum_in_place(sums);
  gone = std::llround(sums[0]);
  crushed = std::llround(sums[1]);
  crushed_volume = sums[2];
  if (!s.crushing.empty()) {
    if (crushed > 0 && s.crushed == 0 && s.comm.root())
      log::info("step " + std::to_string(s.step) + " (t = " + number_text(s.time, 6) +
                " s): the first grain crushed (materials.*.crushing_strength); series.csv counts them in "
                "'crushed'");
    s.crushed += crushed;
    s.crushed_volume += crushed_volume;
    crush_pending_ = false;
  }
  s.removed += gone - crushed;
  s.n_global -= gone;
  s.list_time = s.time;
}

void Engine::mark_crushed_grains() {
  Simulation& s = sim_;
  ParticleStore& p = s.particles;
  dispatch_contact_model(s.model, [&](auto law) {
    using Law = decltype(law);
    find_crushed_grains(p, s.pair_list, s.pairs, s.box, s.surfaces, s.surface_lists, s.crushing,
                        &Law::elastic_normal_force, crushed_scratch_);
  });
  for (const std::uint32_t i : crushed_scratch_) p.flags[i] |= kFlagCrushed;
  if (!crushed_scratch_.empty()) crush_pending_ = true;
}

void Engine::maybe_rebalance() {
  Simulation& s = sim_;
  if (s.comm.size() == 1 || s.step - last_balance_step_ < s.balance.interval) return;
  last_balance_step_ = s.step;
  const double mine = timers_.compute_seconds() - compute_at_last_balance_;
  compute_at_last_balance_ = timers_.compute_seconds();
  const double mx = s.comm.max(mine), mean = s.comm.sum(mine) / s.comm.size();
  if (!(mean > 0.0) || mx / mean <= s.balance.threshold) return;
  // Cost model: a particle costs about as much as eight listed pairs.
  std::vector<std::int64_t> cost(s.particles.n_owned(), 0);
  const auto& list = s.pair_list;
  for (std::size_t k = 0; k < list.order.size(); ++k) {
    const std::uint32_t i = list.order[k];
    for (std::uint32_t e = list.row_start[k]; e < list.row_start[k + 1]; ++e) {
      if (i < s.particles.n_owned()) ++cost[i];
      if (list.partner[e] < s.particles.n_owned()) ++cost[list.partner[e]];
    }
  }
  s.decomp.repartition(s.decomp.block_weights(s.particles, 8, cost));
  ++repartitions_;
}

void Engine::rebuild(bool due) {
  Simulation& s = sim_;
  {
    ScopedPhase ph(timers_, Phase::Neighbor);
    if (!s.pair_list.order.empty()) collect_pair_history(s.particles, s.pair_list, s.pair_records);
    if (!s.surface_lists.empty()) collect_surface_history(s.particles, s.surface_lists, s.surface_records);
    s.pair_list.clear();
  }
  if (due) apply_due_maintenance();
  maybe_rebalance();
  {
    ScopedPhase ph(timers_, Phase::Comm);
    const MigrationStats m = s.decomp.migrate(s.particles, s.pair_records, s.surface_records);
    migrated_ += m.received;
    const std::int64_t count = s.comm.sum(static_cast<std::int64_t>(s.particles.n_owned()));
    if (count != s.n_global)
      throw GuardError("step " + std::to_string(s.step) + ": " + std::to_string(s.n_global - count) +
                       " particle(s) lost between ranks in migration (expected " +
                       std::to_string(s.n_global) + ", found " + std::to_string(count) + ")");
    s.decomp.build_ghosts(s.particles);
  }
  {
    ScopedPhase ph(timers_, Phase::Neighbor);
    build_pair_list(s.particles, s.decomp.grid(), s.skin, s.pair_records, s.pair_list);
    build_surface_lists(s.particles, s.surfaces, list_poses(s), s.skin, s.surface_history_stride(),
                        s.surface_records, s.surface_lists);
    s.pair_records.clear();
    s.surface_records.clear();
  }
  // A list-only rebuild (on resume) changes nothing a run without it would see.
  if (due) ++s.rebuilds;
}

void Engine::compute_forces(bool advance) {
  Simulation& s = sim_;
  auto& p = s.particles;
  {
    ScopedPhase ph(timers_, Phase::Force);
    std::fill(p.f.begin(), p.f.end(), Vec3::Zero());
    std::fill(p.torque.begin(), p.torque.end(), Vec3::Zero());
    BondRun& b = s.bonds;
    BondStep bonds;
    if (b.model.enabled) {
      bonds.model = &b.model;
      // Outside a step (start, after changing particles) nothing has moved: the bonds'
      // loads are applied as they stand, with no increment.
      bonds.dt = advance ? s.dt() : 0.0;
      bonds.max_gap = kBondMaxGapPerSkin * s.skin;
      bonds.step = s.step + (advance ? 1 : 0);
      bonds.time = s.time;
      bonds.events = &b.events;
    }
    dispatch_contact_model(s.model, [&](auto law) {
      using Law = decltype(law);
      pair_stats_ = compute_pair_forces<Law>(p, s.pair_list, s.pairs, s.box, s.dt(), s.contact_history,
                                             b.set_friction, b.model.enabled ? &bonds : nullptr);
    });
    if (b.model.enabled) b.local_bonds = bonds.counts.bonds;
  }
  {
    ScopedPhase ph(timers_, Phase::Walls);
    dispatch_contact_model(s.model, [&](auto law) {
      using Law = decltype(law);
      surface_stats_ = compute_surface_forces<Law>(p, s.surfaces, s.surface_lists, s.pairs, s.dt(),
                                                   s.contact_history, advance);
    });
  }
  if (advance && !s.crushing.empty()) {
    ScopedPhase ph(timers_, Phase::Force);
    mark_crushed_grains();
  }
  last_overlap_ratio_ = std::max(pair_stats_.max_overlap_ratio, surface_stats_.max_overlap_ratio);
  last_step_omega_ = std::max(pair_stats_.step_omega, surface_stats_.step_omega);
  if (s.fluid.mode == FluidMode::Off) return;
  ScopedPhase ph(timers_, Phase::Fluid);
  if (s.fluid.mode == FluidMode::Darcy) {
    add_held_fluid_forces(p);
  } else {
    // Drained: the still water's pressure gradient on each grain is its buoyancy.
    const Vec3 per_volume = -s.fluid.water_density * s.gravity;
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      p.f[i] += (4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i]) * per_volume;
  }
}

void Engine::control_servos() {
  Simulation& s = sim_;
  if (s.servos.empty()) return;
  std::vector<std::byte> bytes;
  {
    ScopedPhase ph(timers_, Phase::Walls);
    std::vector<ServoContact> mine;
    dispatch_contact_model(s.model, [&](auto law) {
      collect_servo_contacts<decltype(law)>(s.particles, s.surfaces, s.surface_lists, s.pairs, s.servos,
                                            s.dt(), s.contact_history, mine);
    });
    bytes.resize(mine.size() * sizeof(ServoContact));
    if (!mine.empty()) std::memcpy(bytes.data(), mine.data(), bytes.size());
  }
  std::vector<std::byte> all;
  {
    ScopedPhase ph(timers_, Phase::Comm);
    all = s.comm.all_gather(bytes);
  }
  ScopedPhase ph(timers_, Phase::Walls);
  std::vector<ServoContact> contacts(all.size() / sizeof(ServoContact));
  if (!contacts.empty()) std::memcpy(contacts.data(), all.data(), contacts.size() * sizeof(ServoContact));
  sum_servo_contacts(std::move(contacts), s.servos);
  const double reach = s.box.length().maxCoeff();
  for (ServoWall& w : s.servos) {
    update_servo_velocity(w, s.surfaces, s.dt(), s.time);
    // The same numbers on every rank: all ranks throw together.
    if (!std::isfinite(w.force) || !(w.offset.norm() <= reach)) {
      std::ostringstream msg;
      msg.precision(6);
      const Surface& surf = *s.surfaces[w.surface];
      msg << "step " << s.step << " (t = " << s.time << " s): servo wall '" << surf.name() << "' ("
          << surf.key_path() << ".servo) has moved " << w.offset.norm() << " m from its deck position (force "
          << w.force << " N, " << w.contacts
          << " contacts): farther than the domain is long, nothing holds it "
          << "(no particles in front of it, or servo.stress too high for the specimen)";
      throw GuardError(msg.str());
    }
  }
}

void Engine::exchange_pore_water() {
  Simulation& s = sim_;
  ScopedPhase ph(timers_, Phase::Fluid);
  const double interval = static_cast<double>(s.fluid.interval) * s.dt();
  const std::vector<ToolShape> tools = tool_shapes(s, s.fluid.interval);
  try {
    s.fluid.coupling->exchange(s.particles, tools, interval);
  } catch (const GuardError& e) {
    std::ostringstream msg;
    msg.precision(6);
    msg << "step " << s.step << " (t = " << s.time << " s): " << e.what();
    throw GuardError(msg.str());
  }
  const std::vector<Vec3> water = s.fluid.coupling->tool_forces(tools);
  std::size_t t = 0;
  for (std::size_t k = 0; k < s.surfaces.size(); ++k)
    s.fluid.surface_water_force[k] = s.surfaces[k]->is_tool() ? water[t++] : Vec3::Zero();
  follow_coupling_limit();
}

void Engine::follow_coupling_limit() {
  FluidState& fl = sim_.fluid;
  const double n = fl.coupling->densest_porosity();
  if (!(n < fl.run_limit.mode.porosity)) return;  // the limit falls only as cells densify
  fl.run_limit = coupling_limit(fl.coupling->mode_at(n), sim_.dt(), sim_.step, fl.limit_share);
  if (fl.past_limit_step >= 0 || fl.interval <= fl.run_limit.advised || fl.forced_unstable) return;
  fl.past_limit_step = sim_.step;
  // A warning, not a stop: the estimate is conservative on unbonded beds (1.3-2x on the
  // test lattice), a bonded bed is held to half of it, and a cell packed under a tool may
  // loosen again; a growing oscillation meets the watch and the guards.
  if (!sim_.comm.root()) return;  // the same values on every rank: said once
  log::warn("step " + std::to_string(sim_.step) + ": the densest cell has packed to porosity " +
            number_text(n, 4) + " (" + number_text(fl.start_limit.mode.porosity, 4) +
            " at the start), where the coupling stability limit is " +
            std::to_string(fl.run_limit.max_interval) + " steps" +
            (fl.run_limit.advised < fl.run_limit.max_interval
                 ? " and kerf advises " + std::to_string(fl.run_limit.advised) + " (in a bonded bed)"
                 : std::string()) +
            ", fewer than fluid.coupling_interval = " + std::to_string(fl.interval) +
            ": the pore-water exchange may grow an oscillation there (doc/pore_water.md); a smaller "
            "interval keeps the run inside it");
}

void Engine::accumulate_surface_sums() {
  const std::size_t n = sim_.surfaces.size();
  sums_.force.resize(n, Vec3::Zero());
  sums_.torque.resize(n, Vec3::Zero());
  for (std::size_t k = 0; k < n; ++k) {
    sums_.force[k] += sim_.surfaces[k]->step_force;
    sums_.torque[k] += sim_.surfaces[k]->step_torque;
  }
  if (sim_.held > 0) {
    const ParticleStore& p = sim_.particles;
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      if (p.flags[i] & kFlagFixed) sums_.held += p.f[i];
  }
  ++sums_.steps;
}

Engine::SurfaceSums Engine::take_surface_sums() {
  SurfaceSums out = std::move(sums_);
  sums_ = SurfaceSums{};
  return out;
}

std::vector<Vec3> Engine::global_step_forces() const {
  std::vector<double> buf;
  for (const auto& s : sim_.surfaces)
    for (int d = 0; d < 3; ++d) buf.push_back(s->step_force[d]);
  sim_.comm.sum_in_place(buf);
  std::vector<Vec3> out;
  for (std::size_t k = 0; k < sim_.surfaces.size(); ++k)
    out.emplace_back(buf[3 * k], buf[3 * k + 1], buf[3 * k + 2]);
  return out;
}

double Engine::particle_imbalance() const {
  const auto owned = static_cast<std::int64_t>(sim_.particles.n_owned());
  const double mean = static_cast<double>(sim_.comm.sum(owned)) / sim_.comm.size();
  return mean > 0.0 ? static_cast<double>(sim_.comm.max(owned)) / mean : 1.0;
}

void Engine::collect_history(HistoryRecords& pairs, HistoryRecords& surfaces) const {
  pairs.stride = sim_.pair_history_stride;
  surfaces.stride = sim_.surface_history_stride();
  collect_pair_history(sim_.particles, sim_.pair_list, pairs);
  collect_surface_history(sim_.particles, sim_.surface_lists, surfaces);
}

}  // namespace kerf
