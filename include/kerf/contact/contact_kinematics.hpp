#pragma once
// What a contact law sees of one contact: pure data, no particles, ranks or decks.
#include "kerf/core/vec3.hpp"

namespace kerf {

struct ContactKinematics {
  Vec3 n;                         ///< unit normal from body b to body a
  double overlap;                 ///< > 0 in contact [m]
  double r_eff;                   ///< R* = r_a r_b / (r_a + r_b); r_a against a rigid surface [m]
  double m_eff;                   ///< m* = m_a m_b / (m_a + m_b); m_a against a rigid surface [kg]
  Vec3 v_rel;                     ///< velocity of a's surface relative to b's at the contact point [m/s]
  Vec3 omega_rel = Vec3::Zero();  ///< angular velocity of a minus that of b [1/s] (rolling)
};

/// Force on body a (the opposite acts on b), split so the caller can form torques:
/// total = normal * n + tangential; torque on a = lever_a * (-n) x tangential + rolling,
/// on b: lever_b * (-n) x tangential - rolling.
struct ContactForce {
  double normal = 0.0;
  Vec3 tangential = Vec3::Zero();
  Vec3 rolling = Vec3::Zero();  ///< rolling resistance torque on a
};

}  // namespace kerf
