#pragma once
// Particle-surface contacts: one list per surface of the owned particles within reach
// (built at list time), and the force loop over them, compiled per contact law. The
// lists are walked surface by surface, so each particle adds its surface forces in
// surface order on any rank count.
//
// A wall or the analytic blade has one contact per particle, its history keyed (gid,
// surface). A mesh tool may touch a particle at several features (a concave corner): each
// contact has a slot of its own, its history keyed (gid, surface + kSurfaceKeyStride *
// (feature + 1)). A slot follows its contact from feature to feature while it moves to
// one sharing a vertex with the last (a sphere sliding across a flat mesh keeps its
// tangential spring from triangle to triangle).
#include <memory>
#include <span>
#include <vector>

#include "kerf/contact/contact_batch.hpp"
#include "kerf/contact/contact_kinematics.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/geometry/mesh_wear.hpp"
#include "kerf/geometry/surface.hpp"
#include "kerf/geometry/triangle_mesh.hpp"
#include "kerf/particles/history_records.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

using SurfaceSet = std::vector<std::unique_ptr<Surface>>;

/// Surface record keys: (gid, surface) for walls and the blade; a mesh contact's second
/// key is surface + kSurfaceKeyStride * (feature + 1).
constexpr std::int64_t kSurfaceKeyStride = std::int64_t{1} << 20;
/// Contact slots per particle on a mesh tool (more contacts at once go without history).
constexpr int kMeshSlots = 4;

/// Lists, per surface, the owned particles whose x_list_ref is within radius + skin of
/// the surface at its pose `poses[s]` (with their candidate triangles on a mesh);
/// attaches their history records.
void build_surface_lists(const ParticleStore& p, const SurfaceSet& surfaces, const std::vector<Pose>& poses,
                         double skin, int stride, const HistoryRecords& records,
                         std::vector<SurfaceList>& lists);

void collect_surface_history(const ParticleStore& p, const std::vector<SurfaceList>& lists,
                             HistoryRecords& records);

struct SurfaceForceStats {
  std::size_t contacts = 0;
  double max_overlap_ratio = 0.0;
  std::int64_t worst_gid = -1;
  int worst_surface = -1;
  std::uint32_t worst_i = 0;   ///< owned index of that particle
  double worst_overlap = 0.0;  ///< its overlap [m]
  double step_omega = 0.0;     ///< dt sqrt(k_n / m) of that contact (PairForceStats::step_omega)
};

/// Kinematics of owned particle i touching a surface along `normal` with `overlap`, the
/// surface material there moving at v_surface; `lever` gets the particle's lever arm to
/// the contact point. The rolling part (omega_rel) is the caller's. Shared by the wall,
/// mesh and servo loops, so all three form the contact with the same operations.
inline ContactKinematics surface_kinematics(const ParticleStore& p, std::uint32_t i, const Vec3& normal,
                                            double overlap, const Vec3& v_surface, double& lever) {
  ContactKinematics kin;
  kin.n = normal;
  kin.overlap = overlap;
  kin.r_eff = p.radius[i];
  kin.m_eff = p.mass[i];
  lever = p.radius[i] - 0.5 * overlap;
  kin.v_rel = p.v[i] - (lever * p.omega[i]).cross(normal) - v_surface;
  return kin;
}

/// One particle-mesh contact through the contact law: forces and torques on both (the
/// wall loop below writes the same out in place). With kWear, its Archard wear goes to
/// the triangles of `feature`.
template <class Law, ContactFeatures F, bool kWear>
inline void surface_contact(ParticleStore& p, std::uint32_t i, Surface& surf, const Vec3& ref, bool spin,
                            const Vec3& omega, const PairCoeffs& coeffs, const Vec3& normal,
                            const Vec3& point, double overlap, double dt, double* h, SurfaceForceStats& stats,
                            int s, MeshWear* wear, std::int32_t feature) {
  const double r = p.radius[i];
  double c = 0.0;
  ContactKinematics kin = surface_kinematics(p, i, normal, overlap, surf.velocity_at(point), c);
  // A rotating tool's spin is subtracted from the particle's for rolling resistance.
  if constexpr (F.rolling) kin.omega_rel = spin ? Vec3(p.omega[i] - omega) : p.omega[i];
  const ContactForce cf = Law::template compute<F>(coeffs, kin, dt, h);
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
  // The sliding velocity: the contact point's relative velocity less its normal part.
  if constexpr (kWear) wear->add(feature, cf.normal, kin.v_rel - kin.v_rel.dot(normal) * normal, dt);
  ++stats.contacts;
  const double ratio = kin.overlap / r;
  if (ratio > stats.max_overlap_ratio) {
    stats.max_overlap_ratio = ratio;
    stats.worst_gid = p.gid[i];
    stats.worst_surface = s;
    stats.worst_i = i;
    stats.worst_overlap = kin.overlap;
  }
}

/// Matches this step's contacts of a particle with a mesh (ascending features) to its
/// slots: the same feature first, then a slot whose feature shares a vertex with the new
/// one (it moved on), then a free slot; slots left over are freed. slot[c] = -1: none.
void match_mesh_slots(const TriangleMesh& mesh, std::span<const MeshContact> found, std::int32_t* feature,
                      double* history, int stride, std::vector<int>& slot);

/// The contacts of the particles listed near mesh tool s; with kWear, their wear goes to
/// surf.wear() (a compile-time choice, so a tool without wear pays nothing for it).
template <class Law, ContactFeatures F, bool kWear>
SurfaceForceStats compute_mesh_forces(ParticleStore& p, Surface& surf, SurfaceList& list,
                                      const PairTable& table, double dt, int s) {
  SurfaceForceStats stats;
  MeshWear* const wear = kWear ? surf.wear() : nullptr;
  const TriangleMesh& mesh = *surf.mesh();
  const Pose pose = surf.pose();
  const Vec3 ref = surf.reference_point();
  const bool spin = surf.kinematics().rotating();
  const Vec3 omega = surf.kinematics().omega();
  const int smat = surf.material();
  const int slots = list.slots;
  thread_local MeshScratch scratch;
  thread_local std::vector<MeshContact> found;
  thread_local std::vector<int> slot;
  thread_local std::vector<double> spare;
  for (std::size_t k = 0; k < list.particle.size(); ++k) {
    const std::uint32_t i = list.particle[k];
    const std::span<const std::uint32_t> cand(list.cand.data() + list.cand_start[k],
                                              list.cand_start[k + 1] - list.cand_start[k]);
    mesh.contacts(pose.to_rest(p.x[i]), p.radius[i], cand, scratch, found);
    std::int32_t* feature = list.feature.data() + k * static_cast<std::size_t>(slots);
    double* history = list.slot_hist(k, 0);
    match_mesh_slots(mesh, found, feature, history, list.stride, slot);
    const PairCoeffs& coeffs = table.surface(p.material[i], smat);
    for (std::size_t c = 0; c < found.size(); ++c) {
      double* h = history;
      if (slot[c] >= 0) {
        h += static_cast<std::ptrdiff_t>(slot[c]) * list.stride;
      } else {
        spare.assign(static_cast<std::size_t>(list.stride), 0.0);
        h = spare.data();
      }
      const MeshContact& m = found[c];
      surface_contact<Law, F, kWear>(p, i, surf, ref, spin, omega, coeffs, pose.turn(m.normal),
                                     pose.apply(m.point), p.radius[i] - m.distance, dt, h, stats, s, wear,
                                     m.feature);
    }
  }
  return stats;
}

/// compute_surface_forces with the optional contact parts F compiled in.
template <class Law, ContactFeatures F>
SurfaceForceStats compute_surface_forces_with(ParticleStore& p, SurfaceSet& surfaces,
                                              std::vector<SurfaceList>& lists, const PairTable& table,
                                              double dt, bool count_wear) {
  SurfaceForceStats stats;
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    Surface& surf = *surfaces[s];
    SurfaceList& list = lists[s];
    surf.step_force.setZero();
    surf.step_torque.setZero();
    if (surf.mesh() != nullptr) {
      // Its own stats: `stats` must not escape, or the wall loop below would store and
      // reload it around every virtual call.
      const int si = static_cast<int>(s);
      const SurfaceForceStats m = count_wear && surf.wear() != nullptr
                                      ? compute_mesh_forces<Law, F, true>(p, surf, list, table, dt, si)
                                      : compute_mesh_forces<Law, F, false>(p, surf, list, table, dt, si);
      stats.contacts += m.contacts;
      if (m.max_overlap_ratio > stats.max_overlap_ratio) {
        stats.max_overlap_ratio = m.max_overlap_ratio;
        stats.worst_gid = m.worst_gid;
        stats.worst_surface = m.worst_surface;
        stats.worst_i = m.worst_i;
        stats.worst_overlap = m.worst_overlap;
      }
      continue;
    }
    // Written out rather than through surface_contact(): the wall loop is hot, and
    // this way it compiles as tight as it did before mesh tools and rotation.
    const Vec3 ref = surf.reference_point();
    const Kinematics& motion = surf.kinematics();
    const bool spin = motion.rotating();
    const Vec3 omega = motion.omega();
    const Vec3 offset = surf.offset(), velocity = motion.velocity;
    const int smat = surf.material();
    for (std::size_t k = 0; k < list.particle.size(); ++k) {
      const std::uint32_t i = list.particle[k];
      double* h = list.hist(k);
      Vec3 normal, point;
      const double d = spin ? surf.signed_distance(p.x[i], normal, point)
                            : surf.signed_distance(p.x[i], offset, normal, point);
      const double r = p.radius[i];
      if (d >= r) {
        std::fill(h, h + list.stride, 0.0);
        continue;
      }
      double c = 0.0;
      ContactKinematics kin =
          surface_kinematics(p, i, normal, r - d, spin ? surf.velocity_at(point) : velocity, c);
      if constexpr (F.rolling) kin.omega_rel = spin ? Vec3(p.omega[i] - omega) : p.omega[i];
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
        stats.worst_i = i;
        stats.worst_overlap = kin.overlap;
      }
    }
  }
  if (stats.worst_surface >= 0) {
    const std::uint32_t i = stats.worst_i;
    const PairCoeffs& c =
        table.surface(p.material[i], surfaces[static_cast<std::size_t>(stats.worst_surface)]->material());
    stats.step_omega = dt * std::sqrt(Law::normal_stiffness(c, p.radius[i], stats.worst_overlap) / p.mass[i]);
  }
  return stats;
}

/// Forces of the particle-surface contacts (PairTable::surface coefficients).
/// contact_history (= each list's stride) says whether rolling resistance is carried.
/// count_wear: the contacts wear the tools that have wear (false for a force evaluation
/// outside a step, which advances no time).
template <class Law>
SurfaceForceStats compute_surface_forces(ParticleStore& p, SurfaceSet& surfaces,
                                         std::vector<SurfaceList>& lists, const PairTable& table, double dt,
                                         int contact_history, bool count_wear = true) {
  const ContactFeatures features{table.cohesive(), contact_history > Law::kHistorySize};
  return dispatch_features(features, [&](auto tag) {
    return compute_surface_forces_with<Law, decltype(tag)::value>(p, surfaces, lists, table, dt, count_wear);
  });
}

}  // namespace kerf
