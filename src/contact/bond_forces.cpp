#include "kerf/contact/bond_forces.hpp"

#include <algorithm>
#include <cmath>

namespace kerf {

namespace {

/// Separation x_i - x_j of a listed pair in the frame of this rank (as the contact loop
/// forms it, so the same bits on every rank).
Vec3 separation(const ParticleStore& p, std::uint32_t i, std::uint32_t j, const Vec3& box_length,
                bool periodic) {
  Vec3 d = p.x[i] - p.x[j];
  if (periodic && p.image[i] != p.image[j])
    for (int a = 0; a < 3; ++a) d[a] += static_cast<double>(p.image[i][a] - p.image[j][a]) * box_length[a];
  return d;
}

ParallelBondState read_state(const double* h) {
  ParallelBondState s;
  s.normal = Vec3(h[BondSlot::kNormal], h[BondSlot::kNormal + 1], h[BondSlot::kNormal + 2]);
  s.normal_force = h[BondSlot::kNormalForce];
  s.shear_force = Vec3(h[BondSlot::kShearForce], h[BondSlot::kShearForce + 1], h[BondSlot::kShearForce + 2]);
  s.twist_moment = h[BondSlot::kTwist];
  s.bend_moment = Vec3(h[BondSlot::kBend], h[BondSlot::kBend + 1], h[BondSlot::kBend + 2]);
  return s;
}

void write_state(const ParallelBondState& s, double* h) {
  for (int a = 0; a < 3; ++a) {
    h[BondSlot::kNormal + a] = s.normal[a];
    h[BondSlot::kShearForce + a] = s.shear_force[a];
    h[BondSlot::kBend + a] = s.bend_moment[a];
  }
  h[BondSlot::kNormalForce] = s.normal_force;
  h[BondSlot::kTwist] = s.twist_moment;
}

template <class F>
void for_each_pair(const PairList& list, F&& f) {
  for (std::size_t k = 0; k < list.order.size(); ++k) {
    const std::uint32_t i = list.order[k];
    for (std::uint32_t e = list.row_start[k]; e < list.row_start[k + 1]; ++e) f(i, list.partner[e], e);
  }
}

}  // namespace

void install_bonds(ParticleStore& p, PairList& list, const BondModel& model, const Box& box, int offset,
                   const std::vector<RegionBox>& regions) {
  const Vec3 box_length = box.length();
  const bool periodic = box.any_periodic();
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  const auto stride = static_cast<std::size_t>(list.stride);
  p.bonds_initial.assign(p.size(), 0);
  for_each_pair(list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t e) {
    if (!model.bondable[static_cast<std::size_t>(p.material[i])] ||
        !model.bondable[static_cast<std::size_t>(p.material[j])])
      return;
    const Vec3 d = separation(p, i, j, box_length, periodic);
    const double rsum = p.radius[i] + p.radius[j];
    const double dist = d.norm();
    if (dist - rsum > model.gap_ratio * rsum) return;
    double* h = list.history.data() + e * stride + static_cast<std::size_t>(offset);
    std::fill(h, h + BondSlot::kSize, 0.0);
    const int set = model.set_of(p.x[i], p.x[i] - d);
    h[BondSlot::kState] = 1.0;
    h[BondSlot::kSet] = static_cast<double>(set);
    model.sample_strengths(set, p.gid[i], p.gid[j], h[BondSlot::kTensile], h[BondSlot::kShear]);
    ParallelBondState s;
    s.normal = d / dist;
    write_state(s, h);
    const Vec3 centre = p.x[i] - 0.5 * d;
    std::uint64_t mask = 0;
    for (std::size_t r = 0; r < regions.size(); ++r)
      if ((centre.array() >= regions[r].lo.array()).all() && (centre.array() <= regions[r].hi.array()).all())
        mask |= std::uint64_t{1} << r;
    h[BondSlot::kRegions] = static_cast<double>(mask);
    if (i < n_owned) ++p.bonds_initial[i];
    if (j < n_owned) ++p.bonds_initial[j];
  });
}

std::vector<double> count_bonds(const ParticleStore& p, const PairList& list, int offset,
                                std::size_t regions) {
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  const auto stride = static_cast<std::size_t>(list.stride);
  std::vector<double> out(1 + regions, 0.0);
  for_each_pair(list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t e) {
    const double* h = list.history.data() + e * stride + static_cast<std::size_t>(offset);
    if (h[BondSlot::kState] == 0.0) return;
    const double share = (i < n_owned && j < n_owned) ? 1.0 : 0.5;
    out[0] += share;
    const auto mask = static_cast<std::uint64_t>(h[BondSlot::kRegions]);
    for (std::size_t r = 0; r < regions; ++r)
      if (mask & (std::uint64_t{1} << r)) out[1 + r] += share;
  });
  return out;
}

BondCounts compute_bond_forces(ParticleStore& p, PairList& list, const BondModel& model, const Box& box,
                               int offset, double dt, double max_gap, std::int64_t step, double time,
                               std::vector<CrackEvent>& events) {
  const Vec3 box_length = box.length();
  const bool periodic = box.any_periodic();
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  const auto stride = static_cast<std::size_t>(list.stride);
  BondCounts counts;
  for_each_pair(list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t e) {
    double* h = list.history.data() + e * stride + static_cast<std::size_t>(offset);
    if (h[BondSlot::kState] == 0.0) return;
    const Vec3 d = separation(p, i, j, box_length, periodic);
    const double dist = d.norm();
    const Vec3 n = d / dist;
    const double ri = p.radius[i], rj = p.radius[j];
    const double gap = dist - ri - rj;
    // Lever arms to the bond centre, halfway across the gap (or the overlap).
    const double ci = ri + 0.5 * gap, cj = rj + 0.5 * gap;
    const Vec3 v_rel = p.v[i] - p.v[j] - (ci * p.omega[i] + cj * p.omega[j]).cross(n);
    const Vec3 dtheta = (p.omega[i] - p.omega[j]) * dt;
    const int set = static_cast<int>(h[BondSlot::kSet]);
    ParallelBondParams pb = model.params(set, ri, rj);
    pb.tensile_strength = h[BondSlot::kTensile];
    pb.shear_strength = h[BondSlot::kShear];
    ParallelBondState s = read_state(h);
    BondFailure failure = update_parallel_bond(pb, n, v_rel * dt, dtheta, s);
    if (failure == BondFailure::None && gap > max_gap) failure = BondFailure::Tension;
    const bool own_i = i < n_owned, own_j = j < n_owned;
    if (failure != BondFailure::None) {
      if (own_i) {
        CrackEvent ev;
        ev.step = step;
        ev.time = time;
        ev.x = p.x[i] - ci * n;
        ev.mode = failure;
        ev.a = p.gid[i];
        ev.b = p.gid[j];
        ev.set = set;
        events.push_back(ev);
        ++counts.broken;
      }
      std::fill(h, h + BondSlot::kSize, 0.0);
      return;
    }
    write_state(s, h);
    counts.bonds += (own_i && own_j) ? 1.0 : 0.5;
    // F_n > 0 is tension: it pulls a towards b.
    const Vec3 force = -s.normal_force * n + s.shear_force;
    const Vec3 moment = s.twist_moment * n + s.bend_moment;
    const Vec3 qt = (-n).cross(s.shear_force);
    p.f[i] += force;
    p.f[j] -= force;
    p.torque[i] += ci * qt + moment;
    p.torque[j] += cj * qt - moment;
  });
  return counts;
}

void count_particle_bonds(const ParticleStore& p, const PairList& list, int offset,
                          std::vector<double>& out) {
  out.assign(p.size(), 0.0);
  const auto stride = static_cast<std::size_t>(list.stride);
  for_each_pair(list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t e) {
    if (list.history[e * stride + static_cast<std::size_t>(offset + BondSlot::kState)] == 0.0) return;
    out[i] += 1.0;
    out[j] += 1.0;
  });
}

}  // namespace kerf
