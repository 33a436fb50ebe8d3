#pragma once
// Stress-controlled (servo) plane walls, PFC style: each step the wall moves along its
// normal at v = G (F_target - F), clamped to max_speed, where F is the normal force the
// particles exert on it, F_target = stress * area and G = relaxation / (K dt + C) with K
// the summed normal tangent stiffness and C the summed normal damping coefficient of its
// contacts: a wall speed v changes F by (K dt + C) v within a step, so a step closes
// `relaxation` of the force error if the particles held still. (PFC's gain has K dt
// only; the damping term keeps the loop stable where the contact dashpots are stiff
// against K dt, as on a few light grains.) A wall that must keep moving (a specimen
// that bulges) would lag by the error that drives that speed; an integral term, the
// wall's speed bias, takes it over in about kServoIntegralSteps steps, so the stress is
// held without offset (doc/physics.md "Servo walls").
//
// The wall's pose is state, integrated explicitly (offset += velocity dt), so it is
// checkpointed. Its force is measured contact by contact and summed in (wall, gid) order
// over all ranks, so the control, and with it the run, is the same on any rank count.
// The contact loop itself is untouched: the reading re-evaluates the normal force of the
// wall's contacts with the same law and inputs (it does not depend on contact history).
#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "kerf/contact/contact_features.hpp"
#include "kerf/contact/one_contact.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/geometry/surface.hpp"
#include "kerf/geometry/surface_contacts.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

/// The deck's walls[i].servo block, resolved.
struct ServoSpec {
  double stress = 0.0;  ///< compressive normal stress held [Pa] (> 0)
  double area = 0.0;    ///< fixed loaded area [m^2]; 0 when area_from is used
  /// Surfaces (plane walls) whose gaps give the area: gap(a0, a1) * gap(a2, a3); -1: none.
  std::array<int, 4> area_from{-1, -1, -1, -1};
  double relaxation = 0.5;       ///< alpha of the gain alpha / (K dt), in (0, 1]
  double max_speed = 0.0;        ///< largest wall speed [m/s] (> 0)
  double until = 0.0;            ///< servo until this time [s], then the wall moves at `velocity`; 0: always
  Vec3 velocity = Vec3::Zero();  ///< wall velocity after `until` [m/s]
};

/// Integral time of the servo, in steps: the speed bias gains G e / kServoIntegralSteps
/// per step.
constexpr double kServoIntegralSteps = 200.0;

struct ServoWall {
  std::size_t surface = 0;      ///< index in Simulation::surfaces
  Vec3 normal = Vec3::UnitZ();  ///< the plane's unit normal (towards the particles)
  ServoSpec spec;
  // State, checkpointed (kStateSize doubles): pose, velocity, pose at the last list build,
  // the integral speed bias along the normal.
  Vec3 offset = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 list_offset = Vec3::Zero();
  double speed_bias = 0.0;
  static constexpr std::size_t kStateSize = 10;
  // The last reading (a function of the state and the particles, not state itself).
  double force = 0.0;      ///< normal force of the particles on the wall [N] (compressive > 0)
  double stiffness = 0.0;  ///< summed normal tangent stiffness of its contacts [N/m]
  double damping = 0.0;    ///< summed normal damping coefficient of its contacts [N s/m]
  double area = 0.0;       ///< loaded area [m^2]
  std::int64_t contacts = 0;

  bool active(double time) const { return spec.until <= 0.0 || time < spec.until; }
  double target_force() const { return spec.stress * area; }
};

/// One contact of a servo wall (this rank's share, gathered from all ranks).
struct ServoContact {
  std::int64_t wall = 0;  ///< index in the servo list
  std::int64_t gid = 0;
  double force = 0.0;      ///< normal force on the wall [N]
  double stiffness = 0.0;  ///< normal tangent stiffness [N/m]
  double damping = 0.0;    ///< normal damping coefficient [N s/m]
};

/// Appends the contacts of every servo wall with this rank's owned particles: the normal
/// force exactly as compute_surface_forces_with evaluates it (same kinematics, same law;
/// the normal force needs no contact history, so a scratch one is used).
template <class Law, ContactFeatures F>
void collect_servo_contacts_with(const ParticleStore& p, const SurfaceSet& surfaces,
                                 const std::vector<SurfaceList>& lists, const PairTable& table,
                                 const std::vector<ServoWall>& servos, double dt,
                                 std::vector<ServoContact>& out) {
  std::vector<double> scratch;
  for (std::size_t w = 0; w < servos.size(); ++w) {
    const Surface& surf = *surfaces[servos[w].surface];
    const SurfaceList& list = lists[servos[w].surface];
    scratch.assign(static_cast<std::size_t>(list.stride), 0.0);
    for (const std::uint32_t i : list.particle) {
      Vec3 normal, point;
      const double d = surf.signed_distance(p.x[i], normal, point);
      const double r = p.radius[i];
      if (d >= r) continue;
      double c = 0.0;
      ContactKinematics kin = surface_kinematics(p, i, normal, r - d, surf.velocity_at(point), c);
      if constexpr (F.rolling) kin.omega_rel = p.omega[i];
      std::fill(scratch.begin(), scratch.end(), 0.0);
      const PairCoeffs& coeffs = table.surface(p.material[i], surf.material());
      const ContactForce cf = Law::template compute<F>(coeffs, kin, dt, scratch.data());
      out.push_back({static_cast<std::int64_t>(w), p.gid[i], cf.normal,
                     Law::normal_stiffness(coeffs, kin.r_eff, kin.overlap),
                     Law::normal_damping(coeffs, kin.r_eff, kin.m_eff, kin.overlap)});
    }
  }
}

template <class Law>
void collect_servo_contacts(const ParticleStore& p, const SurfaceSet& surfaces,
                            const std::vector<SurfaceList>& lists, const PairTable& table,
                            const std::vector<ServoWall>& servos, double dt, int contact_history,
                            std::vector<ServoContact>& out) {
  const ContactFeatures features{table.cohesive(), contact_history > Law::kHistorySize};
  dispatch_features(features, [&](auto tag) {
    collect_servo_contacts_with<Law, decltype(tag)::value>(p, surfaces, lists, table, servos, dt, out);
  });
}

/// Sums the contacts of all ranks per wall in (wall, gid) order (the same bits on any
/// rank count) into each wall's force, stiffness, damping and contact count.
void sum_servo_contacts(std::vector<ServoContact> all, std::vector<ServoWall>& servos);

/// Gap between two plane walls at their current poses, along the first one's normal [m].
double plane_gap(const Surface& a, const Surface& b);
/// The wall's loaded area now: the fixed area or the product of the area_from gaps (>= 0).
double servo_area(const ServoWall& w, const SurfaceSet& surfaces);

/// The velocity for the next step from the last reading, at time `time` (after `until`:
/// the spec's velocity). Sets w.area too.
void update_servo_velocity(ServoWall& w, const SurfaceSet& surfaces, double dt, double time);

/// Moves the wall by one step at its velocity and sets the surface's pose.
void advance_servo_wall(ServoWall& w, Surface& surface, double dt);

/// The state of all servo walls as kStateSize doubles each, and back (checkpoints).
std::vector<double> servo_state(const std::vector<ServoWall>& servos);
void restore_servo_state(const std::vector<double>& state, std::vector<ServoWall>& servos,
                         SurfaceSet& surfaces);

}  // namespace kerf
