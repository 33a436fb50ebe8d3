#pragma once
// The particle-particle force loop, compiled once per contact law.
//
// Rows are walked in PairList order and each pair force is added to both particles, so
// every particle sums its pair forces in partner-gid order on any rank count. A pair is
// always evaluated with a = lower gid, separation (x_a - x_b) + (image_a - image_b) L:
// the same floating-point operations on every rank that holds the pair.
#include <algorithm>
#include <cmath>

#include "kerf/contact/contact_kinematics.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

struct PairForceStats {
  /// Contacts with an owned particle; a pair shared with another rank counts 1/2 here, so
  /// the sum over ranks is the number of contacts.
  double contacts = 0.0;
  double max_overlap_ratio = 0.0;  ///< overlap / smaller radius
  std::int64_t worst_a = -1, worst_b = -1;  ///< gids of the pair with that ratio
};

/// Adds contact forces and torques to f and torque of all local particles (ghost
/// entries receive partial sums that are discarded). Zeroes the history of listed pairs
/// that are not in contact.
template <class Law>
PairForceStats compute_pair_forces(ParticleStore& p, PairList& list, const PairTable& table,
                                   const Vec3& box_length, double dt) {
  PairForceStats stats;
  const std::size_t rows = list.order.size();
  const int stride = list.stride;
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
  const auto n_owned = static_cast<std::uint32_t>(p.n_owned());
  double worst = 0.0;
  std::uint32_t worst_i = 0, worst_j = 0;

  for (std::size_t k = 0; k < rows; ++k) {
    const std::uint32_t beg = list.row_start[k], end = list.row_start[k + 1];
    if (beg == end) continue;
    const std::uint32_t i = list.order[k];
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = rad[i], mi = mass[i];
    const Int3 oi = img[i];
    const int mi_id = mat[i];
    Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
    for (std::uint32_t e = beg; e < end; ++e) {
      const std::uint32_t j = partner[e];
      Vec3 d = xi - x[j];
      const Int3& oj = img[j];
      if (oi != oj)
        for (int a = 0; a < 3; ++a) d[a] += static_cast<double>(oi[a] - oj[a]) * box_length[a];
      const double rj = rad[j];
      const double rsum = ri + rj;
      const double dist2 = d.squaredNorm();
      double* h = list.history.data() + static_cast<std::size_t>(e) * static_cast<std::size_t>(stride);
      if (dist2 >= rsum * rsum) {
        std::fill(h, h + stride, 0.0);
        continue;
      }
      const double dist = std::sqrt(dist2);
      ContactKinematics kin;
      kin.n = d / dist;
      kin.overlap = rsum - dist;
      kin.r_eff = ri * rj / rsum;
      const double mj = mass[j];
      kin.m_eff = mi * mj / (mi + mj);
      const double ci = ri - 0.5 * kin.overlap, cj = rj - 0.5 * kin.overlap;
      kin.v_rel = vi - v[j] - (ci * wi + cj * w[j]).cross(kin.n);
      const ContactForce cf = Law::compute(table(mi_id, mat[j]), kin, dt, h);
      const Vec3 force = cf.normal * kin.n + cf.tangential;
      const Vec3 q = (-kin.n).cross(cf.tangential);
      fi += force;
      ti += ci * q;
      f[j] -= force;
      t[j] += cj * q;
      stats.contacts += (i < n_owned && j < n_owned) ? 1.0 : 0.5;
      const double ratio = kin.overlap / std::min(ri, rj);
      if (ratio > worst) {
        worst = ratio;
        worst_i = i;
        worst_j = j;
      }
    }
    f[i] += fi;
    t[i] += ti;
  }
  stats.max_overlap_ratio = worst;
  if (worst > 0.0) {
    stats.worst_a = p.gid[worst_i];
    stats.worst_b = p.gid[worst_j];
  }
  return stats;
}

/// Elastic energy stored in the normal springs of the listed contacts with at least one
/// owned particle; each pair counted once per rank that holds it as owned-owned.
template <class Law>
double pair_normal_energy(const ParticleStore& p, const PairList& list, const PairTable& table,
                          const Vec3& box_length) {
  double e = 0.0;
  for (std::size_t k = 0; k < list.order.size(); ++k) {
    const std::uint32_t i = list.order[k];
    for (std::uint32_t s = list.row_start[k]; s < list.row_start[k + 1]; ++s) {
      const std::uint32_t j = list.partner[s];
      Vec3 d = p.x[i] - p.x[j];
      for (int a = 0; a < 3; ++a) d[a] += static_cast<double>(p.image[i][a] - p.image[j][a]) * box_length[a];
      const double overlap = p.radius[i] + p.radius[j] - d.norm();
      if (overlap <= 0.0) continue;
      // Owned-ghost pairs are shared by two ranks: count half on each.
      const double share = (i < p.n_owned() && j < p.n_owned()) ? 1.0 : 0.5;
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      e += share * Law::normal_energy(table(p.material[i], p.material[j]), r_eff, overlap);
    }
  }
  return e;
}

}  // namespace kerf
