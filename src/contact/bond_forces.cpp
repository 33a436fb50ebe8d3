#include "kerf/contact/bond_forces.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace kerf {

namespace {

void write_state(const ParallelBondState& s, double* h) {
  for (int a = 0; a < 3; ++a) {
    h[BondSlot::kNormal + a] = s.normal[a];
    h[BondSlot::kShearForce + a] = s.shear_force[a];
    h[BondSlot::kBend + a] = s.bend_moment[a];
  }
  h[BondSlot::kNormalForce] = s.normal_force;
  h[BondSlot::kTwist] = s.twist_moment;
}

/// f(row particle, partner, bond state) for every intact bond, in list order.
template <class F>
void for_each_bond(const PairList& list, F&& f) {
  for (std::size_t k = 0; k < list.n_bonds(); ++k) {
    const double* h = list.bond(k);
    if (h[BondSlot::kState] == BondSlot::kIntact) f(list.bond_row[k], list.partner[list.bond_entry[k]], h);
  }
}

template <class F>
void for_each_pair(const PairList& list, F&& f) {
  for (std::size_t k = 0; k < list.order.size(); ++k) {
    const std::uint32_t i = list.order[k];
    for (std::uint32_t e = list.row_start[k]; e < list.row_start[k + 1]; ++e) f(i, list.partner[e], e);
  }
}

}  // namespace

void install_bonds(ParticleStore& p, PairList& list, const BondModel& model, const Box& box,
                   const std::vector<RegionBox>& regions) {
  const Vec3 box_length = box.length();
  const bool periodic = box.any_periodic();
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  list.bond_entry.clear();
  list.bond_row.clear();
  list.bond_state.clear();
  p.bonds_initial.assign(p.size(), 0);
  for_each_pair(list, [&](std::uint32_t i, std::uint32_t j, std::uint32_t e) {
    if (!model.bondable[static_cast<std::size_t>(p.material[i])] ||
        !model.bondable[static_cast<std::size_t>(p.material[j])])
      return;
    const Vec3 d = pair_separation(p, i, j, box_length, periodic);
    const double rsum = p.radius[i] + p.radius[j];
    const double dist = d.norm();
    if (dist - rsum > model.gap_ratio * rsum) return;
    double* h = list.add_bond(e, i);
    const int set = model.set_of(p.x[i], p.x[i] - d);
    h[BondSlot::kState] = BondSlot::kIntact;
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

std::vector<double> count_bonds(const ParticleStore& p, const PairList& list, std::size_t regions) {
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  std::vector<double> out(1 + regions, 0.0);
  for_each_bond(list, [&](std::uint32_t i, std::uint32_t j, const double* h) {
    const double share = (i < n_owned && j < n_owned) ? 1.0 : 0.5;
    out[0] += share;
    const auto mask = static_cast<std::uint64_t>(h[BondSlot::kRegions]);
    for (std::size_t r = 0; r < regions; ++r)
      if (mask & (std::uint64_t{1} << r)) out[1 + r] += share;
  });
  return out;
}

namespace {

constexpr std::uint32_t kBondPrefetch = 16;

/// Per-lane data of a bond batch that the law does not see: who the pair is and the
/// geometry the increments are formed from.
template <int W>
struct BondLanes {
  alignas(64) double dx[W], dy[W], dz[W], ri[W], rj[W], dvx[W], dvy[W], dvz[W];
  alignas(64) double wix[W], wiy[W], wiz[W], wjx[W], wjy[W], wjz[W];
  alignas(64) double lambda[W], modulus[W], shear_fraction[W], ci[W], cj[W], gap[W];
  // What the bond adds: the force on i (-force on j) and the torques on i and on j.
  alignas(64) double fx[W], fy[W], fz[W], tix[W], tiy[W], tiz[W], tjx[W], tjy[W], tjz[W];
  std::uint32_t i[W], j[W], e[W];
  int set[W];
};

/// Normal, lever arms, increments and bond parameters of lanes 0..n-1 (vectorised).
/// Out of line with __restrict: GCC 12 cannot vectorise the lane loops of the two
/// batches otherwise (too many arrays to check for overlap at run time).
template <int W>
[[gnu::noinline]] void bond_kinematics(BondLanes<W>& __restrict q, BondBatch<W>& __restrict b, double dt) {
  for (int l = 0; l < b.n; ++l) {
    const double dist = std::sqrt(q.dx[l] * q.dx[l] + q.dy[l] * q.dy[l] + q.dz[l] * q.dz[l]);
    const double inv = 1.0 / dist;
    const double nx = q.dx[l] * inv, ny = q.dy[l] * inv, nz = q.dz[l] * inv;
    const double gap = dist - q.ri[l] - q.rj[l];
    // Lever arms to the bond centre, halfway across the gap (or the overlap).
    const double ci = q.ri[l] + 0.5 * gap, cj = q.rj[l] + 0.5 * gap;
    const double sx = ci * q.wix[l] + cj * q.wjx[l], sy = ci * q.wiy[l] + cj * q.wjy[l],
                 sz = ci * q.wiz[l] + cj * q.wjz[l];
    // v_rel = v_i - v_j - (ci w_i + cj w_j) x n; the half-step velocities times dt are the
    // displacement of the step.
    b.dux[l] = (q.dvx[l] - (sy * nz - sz * ny)) * dt;
    b.duy[l] = (q.dvy[l] - (sz * nx - sx * nz)) * dt;
    b.duz[l] = (q.dvz[l] - (sx * ny - sy * nx)) * dt;
    b.dtx[l] = (q.wix[l] - q.wjx[l]) * dt;
    b.dty[l] = (q.wiy[l] - q.wjy[l]) * dt;
    b.dtz[l] = (q.wiz[l] - q.wjz[l]) * dt;
    b.nx[l] = nx;
    b.ny[l] = ny;
    b.nz[l] = nz;
    b.radius[l] = q.lambda[l] * std::min(q.ri[l], q.rj[l]);
    b.kn[l] = q.modulus[l] / (q.ri[l] + q.rj[l]);
    b.ks[l] = b.kn[l] * q.shear_fraction[l];
    q.ci[l] = ci;
    q.cj[l] = cj;
    q.gap[l] = gap;
  }
}

/// Force and torques of lanes 0..n-1 from the law's result (vectorised; a failed lane's
/// values are formed but not used). F_n > 0 is tension: it pulls i towards j. Out of
/// line with __restrict, as bond_kinematics.
template <int W>
[[gnu::noinline]] void bond_loads(BondLanes<W>& __restrict q, const BondBatch<W>& __restrict b) {
  for (int l = 0; l < b.n; ++l) {
    const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
    const double sx = b.fsx[l], sy = b.fsy[l], sz = b.fsz[l];
    q.fx[l] = -b.fn[l] * nx + sx;
    q.fy[l] = -b.fn[l] * ny + sy;
    q.fz[l] = -b.fn[l] * nz + sz;
    // (-n) x F_s, the torque per lever arm; then the twisting and bending moments.
    const double qx = -(ny * sz - nz * sy), qy = -(nz * sx - nx * sz), qz = -(nx * sy - ny * sx);
    const double mx = b.mt[l] * nx + b.mbx[l], my = b.mt[l] * ny + b.mby[l], mz = b.mt[l] * nz + b.mbz[l];
    q.tix[l] = q.ci[l] * qx + mx;
    q.tiy[l] = q.ci[l] * qy + my;
    q.tiz[l] = q.ci[l] * qz + mz;
    q.tjx[l] = q.cj[l] * qx - mx;
    q.tjy[l] = q.cj[l] * qy - my;
    q.tjz[l] = q.cj[l] * qz - mz;
  }
}

}  // namespace

BondCounts compute_bond_forces(ParticleStore& p, PairList& list, const BondModel& model, const Box& box,
                               double dt, double max_gap, std::int64_t step, double time,
                               std::vector<CrackEvent>& events) {
  constexpr int W = kBondLanes;
  const Vec3 box_length = box.length();
  const bool periodic = box.any_periodic();
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  BondCounts counts;
  BondBatch<W> b;
  BondLanes<W> q;
  b.n = 0;

  Vec3* const f = p.f.data();
  Vec3* const t = p.torque.data();
  // The row particle whose bond loads are being summed (added when its row ends, as in
  // the contact loop): each particle still sums them in partner-gid order.
  std::uint32_t row_i = 0;
  bool row_open = false;
  Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();

  auto flush = [&]() {
    bond_kinematics(q, b, dt);
    parallel_bond_lanes(b);
    bool any_fail = false;
    for (int l = 0; l < b.n; ++l) {
      if (b.fail[l] == 0 && q.gap[l] > max_gap) b.fail[l] = 1;  // the list would lose it
      any_fail |= b.fail[l] != 0;
    }
    if (any_fail) {
      for (int l = 0; l < b.n; ++l) {
        if (b.fail[l] == 0) continue;
        const std::uint32_t i = q.i[l], j = q.j[l];
        double* h = list.bond(q.e[l]);
        if (i < n_owned) {
          CrackEvent ev;
          ev.step = step;
          ev.time = time;
          ev.x = p.x[i] - q.ci[l] * Vec3(b.nx[l], b.ny[l], b.nz[l]);
          ev.mode = b.fail[l] == 1 ? BondFailure::Tension : BondFailure::Shear;
          ev.a = p.gid[i];
          ev.b = p.gid[j];
          ev.set = q.set[l];
          events.push_back(ev);
          ++counts.broken;
        }
        std::fill(h, h + BondSlot::kSize, 0.0);
        if (q.set[l] > 0 && model.joints[static_cast<std::size_t>(q.set[l] - 1)].friction >= 0.0) {
          h[BondSlot::kState] = BondSlot::kJointMark;  // the crack is the joint: keep its friction
          h[BondSlot::kSet] = static_cast<double>(q.set[l]);
        }
      }
    }
    bond_loads(q, b);
    for (int l = 0; l < b.n; ++l) {
      if (b.fail[l] != 0) continue;
      double* h = list.bond(q.e[l]);
      h[BondSlot::kNormal] = b.onx[l];
      h[BondSlot::kNormal + 1] = b.ony[l];
      h[BondSlot::kNormal + 2] = b.onz[l];
      h[BondSlot::kNormalForce] = b.fn[l];
      h[BondSlot::kShearForce] = b.fsx[l];
      h[BondSlot::kShearForce + 1] = b.fsy[l];
      h[BondSlot::kShearForce + 2] = b.fsz[l];
      h[BondSlot::kTwist] = b.mt[l];
      h[BondSlot::kBend] = b.mbx[l];
      h[BondSlot::kBend + 1] = b.mby[l];
      h[BondSlot::kBend + 2] = b.mbz[l];
    }
    for (int l = 0; l < b.n; ++l) {
      if (b.fail[l] != 0) continue;
      const std::uint32_t i = q.i[l], j = q.j[l];
      if (!row_open || i != row_i) {
        if (row_open) {
          f[row_i] += fi;
          t[row_i] += ti;
        }
        row_i = i;
        row_open = true;
        fi.setZero();
        ti.setZero();
      }
      const Vec3 force(q.fx[l], q.fy[l], q.fz[l]);
      fi += force;
      ti += Vec3(q.tix[l], q.tiy[l], q.tiz[l]);
      f[j] -= force;
      t[j] += Vec3(q.tjx[l], q.tjy[l], q.tjz[l]);
      counts.bonds += (i < n_owned && j < n_owned) ? 1.0 : 0.5;
    }
    b.n = 0;
  };

  const std::size_t n_bonds = list.n_bonds();
  for (std::uint32_t k = 0; k < n_bonds; ++k) {
    // The partners come in gid order, not memory order: fetch them a batch ahead.
    if (k + kBondPrefetch < n_bonds) {
      const std::uint32_t ahead = list.partner[list.bond_entry[k + kBondPrefetch]];
      __builtin_prefetch(&p.x[ahead]);
      __builtin_prefetch(&p.v[ahead]);
      __builtin_prefetch(&p.omega[ahead]);
    }
    const double* h = list.bond(k);
    if (h[BondSlot::kState] != BondSlot::kIntact) continue;  // broken (since the list was built)
    const std::uint32_t i = list.bond_row[k], j = list.partner[list.bond_entry[k]];
    const int l = b.n++;
    const Vec3 d = pair_separation(p, i, j, box_length, periodic);
    q.dx[l] = d.x();
    q.dy[l] = d.y();
    q.dz[l] = d.z();
    q.ri[l] = p.radius[i];
    q.rj[l] = p.radius[j];
    const Vec3 dv = p.v[i] - p.v[j];
    q.dvx[l] = dv.x();
    q.dvy[l] = dv.y();
    q.dvz[l] = dv.z();
    q.wix[l] = p.omega[i].x();
    q.wiy[l] = p.omega[i].y();
    q.wiz[l] = p.omega[i].z();
    q.wjx[l] = p.omega[j].x();
    q.wjy[l] = p.omega[j].y();
    q.wjz[l] = p.omega[j].z();
    const auto set = static_cast<std::size_t>(h[BondSlot::kSet]);
    const BondSetConstants& c = model.constants[set];
    q.lambda[l] = c.lambda;
    q.modulus[l] = c.modulus;
    q.shear_fraction[l] = c.shear_fraction;
    b.moments[l] = c.moments;
    b.tan_phi[l] = c.tan_phi;
    q.i[l] = i;
    q.j[l] = j;
    q.e[l] = k;
    q.set[l] = static_cast<int>(set);
    b.sigma_c[l] = h[BondSlot::kTensile];
    b.tau_c[l] = h[BondSlot::kShear];
    b.onx[l] = h[BondSlot::kNormal];
    b.ony[l] = h[BondSlot::kNormal + 1];
    b.onz[l] = h[BondSlot::kNormal + 2];
    b.fn[l] = h[BondSlot::kNormalForce];
    b.fsx[l] = h[BondSlot::kShearForce];
    b.fsy[l] = h[BondSlot::kShearForce + 1];
    b.fsz[l] = h[BondSlot::kShearForce + 2];
    b.mt[l] = h[BondSlot::kTwist];
    b.mbx[l] = h[BondSlot::kBend];
    b.mby[l] = h[BondSlot::kBend + 1];
    b.mbz[l] = h[BondSlot::kBend + 2];
    if (b.n == W) flush();
  }
  if (b.n > 0) flush();
  if (row_open) {
    f[row_i] += fi;
    t[row_i] += ti;
  }
  return counts;
}

void count_particle_bonds(ParticleStore& p, const PairList& list) {
  p.bonds.assign(p.size(), 0);
  for_each_bond(list, [&](std::uint32_t i, std::uint32_t j, const double*) {
    ++p.bonds[i];
    ++p.bonds[j];
  });
}

}  // namespace kerf
