#pragma once
// The particle-particle force loop, compiled once per contact law.
//
// Rows are walked in PairList order and each pair force is added to both particles, so
// every particle sums its pair forces in partner-gid order on any rank count. A pair is
// always evaluated with a = lower gid, separation (x_a - x_b) + (image_a - image_b) L:
// the same floating-point operations on every rank that holds the pair.
#include <algorithm>
#include <cmath>
#include <span>

#include "kerf/contact/bond_forces.hpp"
#include "kerf/contact/bond_model.hpp"
#include "kerf/contact/contact_batch.hpp"
#include "kerf/contact/contact_kinematics.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/contact/pair_lanes.hpp"
#include "kerf/core/box.hpp"
#include "kerf/particles/history_records.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

struct PairForceStats {
  /// Contacts with an owned particle; a pair shared with another rank counts 1/2 here, so
  /// the sum over ranks is the number of contacts.
  double contacts = 0.0;
  double max_overlap_ratio = 0.0;           ///< overlap / smaller radius
  std::int64_t worst_a = -1, worst_b = -1;  ///< gids of the pair with that ratio
  /// dt sqrt(k_n / m*) of that contact, k_n the law's tangent stiffness at its overlap:
  /// the step against the contact's own period (guards.max_contact_step).
  double step_omega = 0.0;
};

namespace detail {

/// Contact kinematics of lanes 0..n-1 from their separations and velocities.
template <int W>
inline void pair_kinematics(PairLanes<W>& q, ContactBatch<W>& b) {
  for (int l = 0; l < b.n; ++l) {
    const double dist = std::sqrt(q.dist2[l]);
    const double inv_dist = 1.0 / dist;
    const double nx = q.dx[l] * inv_dist, ny = q.dy[l] * inv_dist, nz = q.dz[l] * inv_dist;
    const double rsum = q.ri[l] + q.rj[l];
    const double overlap = rsum - dist;
    // R* = ri rj / (ri + rj) and m* = mi mj / (mi + mj) with one division.
    const double msum = q.mi[l] + q.mj[l];
    const double inv = 1.0 / (rsum * msum);
    b.r_eff[l] = q.ri[l] * q.rj[l] * msum * inv;
    b.m_eff[l] = q.mi[l] * q.mj[l] * rsum * inv;
    const double ci = q.ri[l] - 0.5 * overlap, cj = q.rj[l] - 0.5 * overlap;
    // v_rel = v_i - v_j - (ci w_i + cj w_j) x n
    const double sx = ci * q.wix[l] + cj * q.wjx[l];
    const double sy = ci * q.wiy[l] + cj * q.wjy[l];
    const double sz = ci * q.wiz[l] + cj * q.wjz[l];
    b.vx[l] = q.dvx[l] - (sy * nz - sz * ny);
    b.vy[l] = q.dvy[l] - (sz * nx - sx * nz);
    b.vz[l] = q.dvz[l] - (sx * ny - sy * nx);
    b.nx[l] = nx;
    b.ny[l] = ny;
    b.nz[l] = nz;
    b.overlap[l] = overlap;
    q.ci[l] = ci;
    q.cj[l] = cj;
  }
}

}  // namespace detail

/// compute_pair_forces with the optional contact parts F compiled in, and with
/// Bonded the bonds stepped in the same pass (bonds non-null).
template <class Law, ContactFeatures F, bool Bonded = false>
PairForceStats compute_pair_forces_with(ParticleStore& p, PairList& list, const PairTable& table,
                                        const Box& box, double dt, std::span<const double> set_friction = {},
                                        BondStep* bonds = nullptr) {
  static_assert(kBondLanes == kContactLanes, "a bond rides in its pair's lane");
  // The contact law's part of a pair's history line: the tangential spring, then the
  // rolling torque with F.rolling. Anything after it (a bond) is not the law's.
  constexpr int kContactPart = Law::kHistorySize + (F.rolling ? kRollingHistory : 0);
  const Vec3 box_length = box.length();
  constexpr int W = kContactLanes;
  PairForceStats stats;
  const std::size_t rows = list.order.size();
  const auto stride = static_cast<std::size_t>(list.stride);
  Vec3* const f = p.f.data();
  Vec3* const t = p.torque.data();
  const Vec3* const x = p.x.data();
  const Vec3* const v = p.v.data();
  const Vec3* const w = p.omega.data();
  const double* const rad = p.radius.data();
  const double* const mass = p.mass.data();
  const std::int32_t* const mat = p.material.data();
  const Int3* const img = p.image.data();
  const std::uint32_t* const partner = list.partner.data();
  double* const history = list.history.data();
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  std::int64_t contacts_local = 0, contacts_shared = 0;
  double worst = 0.0;
  std::uint32_t worst_i = 0, worst_j = 0;
  // That contact's lane values, for its step against its own period after the loop.
  double worst_overlap = 0.0, worst_r_eff = 0.0, worst_m_eff = 1.0;

  // Images differ only across periodic boundaries: elsewhere they are not even loaded.
  const bool periodic = box.any_periodic();
  ContactBatch<W> b;
  PairLanes<W> q;
  b.n = 0;
  // The row particle whose own pair forces are being summed (flushed when its row ends).
  std::uint32_t row_i = 0;
  bool row_open = false;
  Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
  // With bonds or joint friction: the next bond slot (bond_entry ascends with the pair
  // index).
  std::size_t slot = 0;
  const std::size_t n_slots = list.n_bonds();
  [[maybe_unused]] BondLanes<W> bq{};

  auto scatter = [&]() {
    detail::pair_kinematics(q, b);
    Law::template compute_batch<F>(b, dt);
    if constexpr (Bonded) step_bond_lanes(q, bq, b.n, p, list, *bonds);
    for (int l = 0; l < b.n; ++l) {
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
      if constexpr (Bonded) {
        if (bq.on[l]) {
          const Vec3 force(bq.fx[l], bq.fy[l], bq.fz[l]);
          fi += force;
          ti += Vec3(bq.tix[l], bq.tiy[l], bq.tiz[l]);
          f[j] -= force;
          t[j] += Vec3(bq.tjx[l], bq.tjy[l], bq.tjz[l]);
        }
        if (!q.touch[l]) continue;  // a bond across a gap: no contact
      }
      const Vec3 n(b.nx[l], b.ny[l], b.nz[l]);
      const Vec3 ft(b.tx[l], b.ty[l], b.tz[l]);
      const Vec3 force = b.fn[l] * n + ft;
      const Vec3 qt = (-n).cross(ft);
      fi += force;
      ti += q.ci[l] * qt;
      f[j] -= force;
      t[j] += q.cj[l] * qt;
      double* h = history + static_cast<std::size_t>(q.e[l]) * stride;
      h[0] = b.hx[l];
      h[1] = b.hy[l];
      h[2] = b.hz[l];
      if constexpr (F.rolling) {
        const Vec3 mr(b.rx[l], b.ry[l], b.rz[l]);
        ti += mr;
        t[j] -= mr;
        double* r = h + Law::kHistorySize;
        r[0] = b.rx[l];
        r[1] = b.ry[l];
        r[2] = b.rz[l];
      }
      if (i < n_owned && j < n_owned)
        ++contacts_local;
      else
        ++contacts_shared;
      // overlap / r_min > worst without a division per contact.
      const double r_min = std::min(q.ri[l], q.rj[l]);
      if (b.overlap[l] > worst * r_min) {
        worst = b.overlap[l] / r_min;
        worst_i = i;
        worst_j = j;
        worst_overlap = b.overlap[l];
        worst_r_eff = b.r_eff[l];
        worst_m_eff = b.m_eff[l];
      }
    }
    b.n = 0;
  };

  for (std::size_t k = 0; k < rows; ++k) {
    const std::uint32_t beg = list.row_start[k], end = list.row_start[k + 1];
    if (beg == end) continue;
    const std::uint32_t i = list.order[k];
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = rad[i], mi = mass[i];
    const Int3 oi = img[i];
    const int mi_id = mat[i];
    for (std::uint32_t e = beg; e < end; ++e) {
      const std::uint32_t j = partner[e];
      Vec3 d = xi - x[j];
      if (periodic) {
        const Int3& oj = img[j];
        if (oi != oj)
          for (int a = 0; a < 3; ++a) d[a] += static_cast<double>(oi[a] - oj[a]) * box_length[a];
      }
      const double rj = rad[j];
      const double rsum = ri + rj;
      const double dist2 = d.squaredNorm();
      double* h = history + static_cast<std::size_t>(e) * stride;
      const bool touch = dist2 < rsum * rsum;
      [[maybe_unused]] bool has_slot = false, bonded = false;
      if constexpr (Bonded || F.joint_friction) {
        while (slot < n_slots && list.bond_entry[slot] < e) ++slot;
        has_slot = slot < n_slots && list.bond_entry[slot] == e;
        if constexpr (Bonded) bonded = has_slot && list.bond(slot)[BondSlot::kState] == BondSlot::kIntact;
      }
      if (!touch) {
        // Most separated pairs were separated last step too: leave their (zero)
        // history lines clean rather than write them again. Only the contact law's
        // part: a bond (after it in the line) outlives the touching.
        if (!is_zero_history(h, kContactPart)) std::fill(h, h + kContactPart, 0.0);
        if (!bonded) continue;
      }
      const int l = b.n++;
      q.dx[l] = d.x();
      q.dy[l] = d.y();
      q.dz[l] = d.z();
      q.dist2[l] = dist2;
      q.ri[l] = ri;
      q.rj[l] = rj;
      q.mi[l] = mi;
      q.mj[l] = mass[j];
      const Vec3 dv = vi - v[j];
      q.dvx[l] = dv.x();
      q.dvy[l] = dv.y();
      q.dvz[l] = dv.z();
      q.wix[l] = wi.x();
      q.wiy[l] = wi.y();
      q.wiz[l] = wi.z();
      q.wjx[l] = w[j].x();
      q.wjy[l] = w[j].y();
      q.wjz[l] = w[j].z();
      q.i[l] = i;
      q.j[l] = j;
      q.e[l] = e;
      const PairCoeffs& c = table(mi_id, mat[j]);
      b.set_coeffs(l, c);
      if constexpr (F.joint_friction) {
        if (has_slot) {
          const double mu = set_friction[static_cast<std::size_t>(list.bond(slot)[BondSlot::kSet])];
          if (mu >= 0.0) b.friction[l] = mu;
        }
      }
      if constexpr (Bonded) {
        q.touch[l] = touch;
        bq.on[l] = bonded;
        if (bonded) load_bond_lane(bq, l, list.bond(slot), static_cast<std::uint32_t>(slot), *bonds->model);
      }
      b.template set_features<F>(l, c, h + Law::kHistorySize);
      if constexpr (F.rolling) {
        b.wx[l] = wi.x() - w[j].x();
        b.wy[l] = wi.y() - w[j].y();
        b.wz[l] = wi.z() - w[j].z();
      }
      b.hx[l] = h[0];
      b.hy[l] = h[1];
      b.hz[l] = h[2];
      if (b.n == W) scatter();
    }
  }
  if (b.n > 0) scatter();
  if (row_open) {
    f[row_i] += fi;
    t[row_i] += ti;
  }
  stats.contacts = static_cast<double>(contacts_local) + 0.5 * static_cast<double>(contacts_shared);
  stats.max_overlap_ratio = worst;
  if (worst > 0.0) {
    stats.worst_a = p.gid[worst_i];
    stats.worst_b = p.gid[worst_j];
    const double k_n = Law::normal_stiffness(table(mat[worst_i], mat[worst_j]), worst_r_eff, worst_overlap);
    stats.step_omega = dt * std::sqrt(k_n / worst_m_eff);
  }
  return stats;
}

/// Adds contact forces and torques to f and torque of all local particles (ghost
/// entries receive partial sums that are discarded). Zeroes the contact law's history,
/// the first contact_history doubles of a line, of listed pairs that are not in contact.
/// contact_history says whether the run carries rolling resistance (Simulation's
/// contact_history); cohesion is compiled in only where some pair is cohesive.
/// set_friction (BondModel::set_friction, empty: none) gives the pairs with a bond slot
/// of a joint set, intact or a joint mark, that joint's friction.
///
/// With bonds (non-null) the same pass steps every intact bond (bond_forces.hpp): its
/// loads are added to both particles, its breaks recorded, its counts returned in
/// bonds->counts.
///
/// Pairs in contact, and bonded pairs, are gathered into batches of kContactLanes,
/// evaluated lane-wise (vectorised), then scattered in list order: each particle still
/// sums its pair forces in partner-gid order, whatever the batch boundaries (which
/// differ between ranks). A bonded pair's particles are loaded once for both its
/// contact and its bond.
template <class Law>
PairForceStats compute_pair_forces(ParticleStore& p, PairList& list, const PairTable& table, const Box& box,
                                   double dt, int contact_history, std::span<const double> set_friction = {},
                                   BondStep* bonds = nullptr) {
  const ContactFeatures features{table.cohesive(), contact_history > Law::kHistorySize};
  return dispatch_features(features, [&](auto tag) {
    constexpr ContactFeatures F = decltype(tag)::value;
    constexpr ContactFeatures joints{F.cohesion, F.rolling, true};
    if (bonds != nullptr) {
      if (!set_friction.empty())
        return compute_pair_forces_with<Law, joints, true>(p, list, table, box, dt, set_friction, bonds);
      return compute_pair_forces_with<Law, F, true>(p, list, table, box, dt, {}, bonds);
    }
    if (!set_friction.empty())
      return compute_pair_forces_with<Law, joints>(p, list, table, box, dt, set_friction);
    return compute_pair_forces_with<Law, F>(p, list, table, box, dt);
  });
}

/// Elastic energy stored in the normal springs (less the cohesive potential) of the listed contacts with at
/// least one owned particle; each pair counted once per rank that holds it as owned-owned.
template <class Law>
double pair_normal_energy(const ParticleStore& p, const PairList& list, const PairTable& table,
                          const Vec3& box_length) {
  double e = 0.0;
  for (std::size_t k = 0; k < list.order.size(); ++k) {
    const std::uint32_t i = list.order[k];
    for (std::uint32_t s = list.row_start[k]; s < list.row_start[k + 1]; ++s) {
      const std::uint32_t j = list.partner[s];
      const Vec3 d = pair_separation(p, i, j, box_length, true);
      const double overlap = p.radius[i] + p.radius[j] - d.norm();
      if (overlap <= 0.0) continue;
      // Owned-ghost pairs are shared by two ranks: count half on each.
      const double share = (i < p.n_owned() && j < p.n_owned()) ? 1.0 : 0.5;
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      const PairCoeffs& c = table(p.material[i], p.material[j]);
      // The cohesive force -(cohesion_pi delta + pull_off_2pi) R* has the potential
      // -(cohesion_pi delta^2 / 2 + pull_off_2pi delta) R*.
      e += share * (Law::normal_energy(c, r_eff, overlap) -
                    (0.5 * c.cohesion_pi * overlap + c.pull_off_2pi) * r_eff * overlap);
    }
  }
  return e;
}

}  // namespace kerf
