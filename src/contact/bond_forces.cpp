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

/// Normal, lever arms, increments and bond parameters of lanes 0..n-1 (vectorised).
/// Out of line with __restrict: GCC 12 cannot vectorise the lane loop otherwise (too
/// many arrays to check for overlap at run time).
template <int W>
[[gnu::noinline]] void bond_kinematics(const PairLanes<W>& __restrict g, BondLanes<W>& __restrict q, int n,
                                       double dt) {
  BondBatch<W>& b = q.law;
  for (int l = 0; l < n; ++l) {
    const double dist = std::sqrt(g.dx[l] * g.dx[l] + g.dy[l] * g.dy[l] + g.dz[l] * g.dz[l]);
    const double inv = 1.0 / dist;
    const double nx = g.dx[l] * inv, ny = g.dy[l] * inv, nz = g.dz[l] * inv;
    const double gap = dist - g.ri[l] - g.rj[l];
    // Lever arms to the bond centre, halfway across the gap (or the overlap).
    const double ci = g.ri[l] + 0.5 * gap, cj = g.rj[l] + 0.5 * gap;
    const double sx = ci * g.wix[l] + cj * g.wjx[l], sy = ci * g.wiy[l] + cj * g.wjy[l],
                 sz = ci * g.wiz[l] + cj * g.wjz[l];
    // v_rel = v_i - v_j - (ci w_i + cj w_j) x n; the half-step velocities times dt are the
    // displacement of the step.
    q.vrx[l] = g.dvx[l] - (sy * nz - sz * ny);
    q.vry[l] = g.dvy[l] - (sz * nx - sx * nz);
    q.vrz[l] = g.dvz[l] - (sx * ny - sy * nx);
    b.dux[l] = q.vrx[l] * dt;
    b.duy[l] = q.vry[l] * dt;
    b.duz[l] = q.vrz[l] * dt;
    b.dtx[l] = (g.wix[l] - g.wjx[l]) * dt;
    b.dty[l] = (g.wiy[l] - g.wjy[l]) * dt;
    b.dtz[l] = (g.wiz[l] - g.wjz[l]) * dt;
    b.nx[l] = nx;
    b.ny[l] = ny;
    b.nz[l] = nz;
    b.radius[l] = q.lambda[l] * std::min(g.ri[l], g.rj[l]);
    b.kn[l] = q.modulus[l] / (g.ri[l] + g.rj[l]);
    b.ks[l] = b.kn[l] * q.shear_fraction[l];
    q.ci[l] = ci;
    q.cj[l] = cj;
    q.gap[l] = gap;
  }
}

/// Force and torques of lanes 0..n-1 from the law's result (vectorised; lanes without a
/// bond form values that are not used). F_n > 0 is tension: it pulls i towards j. Out
/// of line with __restrict, as bond_kinematics.
template <int W>
[[gnu::noinline]] void bond_loads(BondLanes<W>& __restrict q, int n) {
  const BondBatch<W>& b = q.law;
  for (int l = 0; l < n; ++l) {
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

/// The bonds' dashpot (BondModel::damping) on lanes 0..n-1 that hold: -c_n v_n on the
/// normal and -c_s v_t on the shear part of the relative velocity at the bond centre
/// (bond_kinematics'), c = 2 zeta sqrt(m* k Abar), and the torque of the shear part. It
/// damps the stress waves a breaking bond sends through an undamped bonded bed. From the
/// velocities alone, as a contact's damping, so a re-evaluation outside a step forms it too.
template <int W>
void add_bond_damping(const PairLanes<W>& g, BondLanes<W>& q, int n, double zeta) {
  const BondBatch<W>& b = q.law;
  for (int l = 0; l < n; ++l) {
    if (!q.on[l]) continue;
    const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
    const double ci = q.ci[l], cj = q.cj[l];
    const double vx = q.vrx[l], vy = q.vry[l], vz = q.vrz[l];
    const double vn = vx * nx + vy * ny + vz * nz;
    const double m = g.mi[l] * g.mj[l] / (g.mi[l] + g.mj[l]);
    const double area = std::numbers::pi * b.radius[l] * b.radius[l];
    const double cn = 2.0 * zeta * std::sqrt(m * b.kn[l] * area),
                 cs = 2.0 * zeta * std::sqrt(m * b.ks[l] * area);
    const double fsx = -cs * (vx - vn * nx), fsy = -cs * (vy - vn * ny), fsz = -cs * (vz - vn * nz);
    q.fx[l] += -cn * vn * nx + fsx;
    q.fy[l] += -cn * vn * ny + fsy;
    q.fz[l] += -cn * vn * nz + fsz;
    const double qx = -(ny * fsz - nz * fsy), qy = -(nz * fsx - nx * fsz), qz = -(nx * fsy - ny * fsx);
    q.tix[l] += ci * qx;
    q.tiy[l] += ci * qy;
    q.tiz[l] += ci * qz;
    q.tjx[l] += cj * qx;
    q.tjy[l] += cj * qy;
    q.tjz[l] += cj * qz;
  }
}

}  // namespace

void step_bond_lanes(const PairLanes<kBondLanes>& g, BondLanes<kBondLanes>& q, int n, const ParticleStore& p,
                     PairList& list, BondStep& s) {
  BondBatch<kBondLanes>& b = q.law;
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  b.n = n;
  bond_kinematics(g, q, n, s.dt);
  parallel_bond_lanes(b);
  bool any_fail = false;
  for (int l = 0; l < n; ++l) {
    if (!q.on[l]) continue;
    if (b.fail[l] == 0 && q.gap[l] > s.max_gap) b.fail[l] = 1;  // the list would lose it
    any_fail |= b.fail[l] != 0;
  }
  if (any_fail) {
    for (int l = 0; l < n; ++l) {
      if (!q.on[l] || b.fail[l] == 0) continue;
      q.on[l] = false;
      const std::uint32_t i = g.i[l], j = g.j[l];
      double* h = list.bond(q.slot[l]);
      if (i < n_owned) {
        CrackEvent ev;
        ev.step = s.step;
        ev.time = s.time;
        ev.x = p.x[i] - q.ci[l] * Vec3(b.nx[l], b.ny[l], b.nz[l]);
        ev.mode = b.fail[l] == 1 ? BondFailure::Tension : BondFailure::Shear;
        ev.a = p.gid[i];
        ev.b = p.gid[j];
        ev.set = q.set[l];
        ev.regions = static_cast<std::uint64_t>(h[BondSlot::kRegions]);
        s.events->push_back(ev);
        ++s.counts.broken;
      }
      std::fill(h, h + BondSlot::kSize, 0.0);
      if (q.set[l] > 0 && s.model->joints[static_cast<std::size_t>(q.set[l] - 1)].friction >= 0.0) {
        h[BondSlot::kState] = BondSlot::kJointMark;  // the crack is the joint: keep its friction
        h[BondSlot::kSet] = static_cast<double>(q.set[l]);
      }
    }
  }
  bond_loads(q, n);
  if (s.model->damping > 0.0) add_bond_damping(g, q, n, s.model->damping);
  for (int l = 0; l < n; ++l) {
    if (!q.on[l]) continue;
    double* h = list.bond(q.slot[l]);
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
    s.counts.bonds += (g.i[l] < n_owned && g.j[l] < n_owned) ? 1.0 : 0.5;
  }
}

void count_particle_bonds(ParticleStore& p, const PairList& list) {
  p.bonds.assign(p.size(), 0);
  for_each_bond(list, [&](std::uint32_t i, std::uint32_t j, const double*) {
    ++p.bonds[i];
    ++p.bonds[j];
  });
}

}  // namespace kerf
