#pragma once
// Prescribed rigid motion of walls and tools: translation at a constant velocity plus a
// rotation at a constant rate about an axis through a centre that moves with the
// translation. The pose at time t is formed from t directly (never incrementally), and
// the angle is reduced to [0, 2 pi) with fmod before the rotation matrix is built, so
// neither position nor angle drifts over any number of revolutions.
#include <cmath>

#include "kerf/core/vec3.hpp"

namespace kerf {

/// A rigid transform from the rest frame (the shape as given at t = 0) to time t:
/// x = R (x_rest - centre0) + centre, with centre = centre0 + offset. Without rotation
/// only `offset` is used (x = x_rest + offset), so translating shapes compute exactly
/// what they computed before rotation existed.
struct Pose {
  Vec3 offset = Vec3::Zero();  ///< translation since t = 0
  bool rotating = false;
  double angle = 0.0;  ///< rotation angle in [0, 2 pi) [rad]
  Mat3 rotation = Mat3::Identity();
  Vec3 centre0 = Vec3::Zero();  ///< rotation centre at t = 0
  Vec3 centre = Vec3::Zero();   ///< rotation centre now

  Vec3 apply(const Vec3& rest) const {
    return rotating ? Vec3(rotation * (rest - centre0) + centre) : Vec3(rest + offset);
  }
  Vec3 to_rest(const Vec3& x) const {
    return rotating ? Vec3(rotation.transpose() * (x - centre) + centre0) : Vec3(x - offset);
  }
  /// A direction (normal) from the rest frame to now.
  Vec3 turn(const Vec3& rest_dir) const { return rotating ? Vec3(rotation * rest_dir) : rest_dir; }
};

struct Kinematics {
  Vec3 velocity = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();   ///< unit rotation axis (used when rate != 0)
  Vec3 centre = Vec3::Zero();  ///< a point on the axis at t = 0 [m]
  double rate = 0.0;           ///< angular rate about `axis` [rad/s], right-handed

  bool rotating() const { return rate != 0.0; }
  Vec3 offset(double t) const { return velocity * t; }
  Vec3 omega() const { return rotating() ? Vec3(rate * axis) : Vec3::Zero(); }
  /// Rotation angle at t reduced to [0, 2 pi): rate * t once, then fmod.
  double angle(double t) const {
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    double a = std::fmod(rate * t, kTwoPi);
    if (a < 0.0) a += kTwoPi;
    return a;
  }
  Pose pose(double t) const {
    Pose p;
    p.offset = offset(t);
    if (!rotating()) return p;
    p.rotating = true;
    p.angle = angle(t);
    p.rotation = Eigen::AngleAxisd(p.angle, axis).toRotationMatrix();
    p.centre0 = centre;
    p.centre = centre + p.offset;
    return p;
  }
  /// Velocity of the rigid body at point x when the rotation centre is at `centre_now`.
  Vec3 velocity_at(const Vec3& x, const Vec3& centre_now) const {
    if (!rotating()) return velocity;
    return velocity + (rate * axis).cross(x - centre_now);
  }
};

}  // namespace kerf
