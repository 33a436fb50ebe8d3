#pragma once
// Particle-surface contacts: one list per surface of the owned particles within reach
// (built at list time), and the force loop over them, compiled per contact law. The
// lists are walked surface by surface, so each particle adds its surface forces in
// surface order on any rank count.
#include <memory>
#include <vector>

#include "kerf/contact/contact_batch.hpp"
#include "kerf/contact/contact_kinematics.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/geometry/surface.hpp"
#include "kerf/particles/history_records.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

using SurfaceSet = std::vector<std::unique_ptr<Surface>>;

/// Lists, per surface, the owned particles whose x_list_ref is within radius + skin of
/// the surface at its pose `offsets[s]`; attaches history records keyed (gid, surface).
void build_surface_lists(const ParticleStore& p, const SurfaceSet& surfaces, const std::vector<Vec3>& offsets,
                         double skin, int stride, const HistoryRecords& records,
                         std::vector<SurfaceList>& lists);

void collect_surface_history(const ParticleStore& p, const std::vector<SurfaceList>& lists,
                             HistoryRecords& records);

struct SurfaceForceStats {
  std::size_t contacts = 0;
  double max_overlap_ratio = 0.0;
  std::int64_t worst_gid = -1;
  int worst_surface = -1;
};

/// compute_surface_forces with the optional contact parts F compiled in.
template <class Law, ContactFeatures F>
SurfaceForceStats compute_surface_forces_with(ParticleStore& p, SurfaceSet& surfaces,
                                              std::vector<SurfaceList>& lists, const PairTable& table,
                                              double dt) {
  SurfaceForceStats stats;
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    Surface& surf = *surfaces[s];
    SurfaceList& list = lists[s];
    const Vec3 ref = surf.reference_point();
    const int smat = surf.material();
    surf.step_force.setZero();
    surf.step_torque.setZero();
    for (std::size_t k = 0; k < list.particle.size(); ++k) {
      const std::uint32_t i = list.particle[k];
      double* h = list.hist(k);
      Vec3 normal, point;
      const double d = surf.signed_distance(p.x[i], normal, point);
      const double r = p.radius[i];
      if (d >= r) {
        std::fill(h, h + list.stride, 0.0);
        continue;
      }
      ContactKinematics kin;
      kin.n = normal;
      kin.overlap = r - d;
      kin.r_eff = r;
      kin.m_eff = p.mass[i];
      const double c = r - 0.5 * kin.overlap;
      kin.v_rel = p.v[i] - (c * p.omega[i]).cross(normal) - surf.velocity_at(point);
      // Walls and tools do not rotate.
      if constexpr (F.rolling) kin.omega_rel = p.omega[i];
      const ContactForce cf = Law::template compute<F>(table.surface(p.material[i], smat), kin, dt, h);
      const Vec3 force = cf.normal * normal + cf.tangential;
      p.f[i] += force;
      surf.step_force -= force;
      if constexpr (F.rolling) {
        p.torque[i] += c * (-normal).cross(cf.tangential) + cf.rolling;
        surf.step_torque -= (point - ref).cross(force) + cf.rolling;
      } else {
        p.torque[i] += c * (-normal).cross(cf.tangential);
        surf.step_torque -= (point - ref).cross(force);
      }
      ++stats.contacts;
      const double ratio = kin.overlap / r;
      if (ratio > stats.max_overlap_ratio) {
        stats.max_overlap_ratio = ratio;
        stats.worst_gid = p.gid[i];
        stats.worst_surface = static_cast<int>(s);
      }
    }
  }
  return stats;
}

/// Forces of the particle-surface contacts (PairTable::surface coefficients).
/// contact_history (= each list's stride) says whether rolling resistance is carried.
template <class Law>
SurfaceForceStats compute_surface_forces(ParticleStore& p, SurfaceSet& surfaces,
                                         std::vector<SurfaceList>& lists, const PairTable& table, double dt,
                                         int contact_history) {
  const ContactFeatures features{table.cohesive(), contact_history > Law::kHistorySize};
  return dispatch_features(features, [&](auto tag) {
    return compute_surface_forces_with<Law, decltype(tag)::value>(p, surfaces, lists, table, dt);
  });
}

}  // namespace kerf
