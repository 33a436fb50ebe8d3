#include "kerf/geometry/servo_wall.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace kerf {

void sum_servo_contacts(std::vector<ServoContact> all, std::vector<ServoWall>& servos) {
  std::sort(all.begin(), all.end(), [](const ServoContact& a, const ServoContact& b) {
    return std::tie(a.wall, a.gid) < std::tie(b.wall, b.gid);
  });
  for (ServoWall& w : servos) {
    w.force = 0.0;
    w.stiffness = 0.0;
    w.damping = 0.0;
    w.contacts = 0;
  }
  for (const ServoContact& c : all) {
    ServoWall& w = servos[static_cast<std::size_t>(c.wall)];
    w.force += c.force;
    w.stiffness += c.stiffness;
    w.damping += c.damping;
    ++w.contacts;
  }
}

double plane_gap(const Surface& a, const Surface& b) {
  const auto& pa = dynamic_cast<const PlaneWall&>(a);
  const auto& pb = dynamic_cast<const PlaneWall&>(b);
  return (pb.point() + pb.offset() - pa.point() - pa.offset()).dot(pa.normal());
}

double servo_area(const ServoWall& w, const SurfaceSet& surfaces) {
  const auto& f = w.spec.area_from;
  if (f[0] < 0) return w.spec.area;
  auto gap = [&](int a, int b) {
    return std::max(
        0.0, plane_gap(*surfaces[static_cast<std::size_t>(a)], *surfaces[static_cast<std::size_t>(b)]));
  };
  return gap(f[0], f[1]) * gap(f[2], f[3]);
}

void update_servo_velocity(ServoWall& w, const SurfaceSet& surfaces, double dt, double time) {
  w.area = servo_area(w, surfaces);
  if (!w.active(time)) {
    w.velocity = w.spec.velocity;
    return;
  }
  // Positive error: too little force, move towards the particles (along the normal).
  const double error = w.target_force() - w.force;
  const double vmax = w.spec.max_speed;
  const double response = w.stiffness * dt + w.damping;  // dF per unit wall speed within a step
  double v = 0.0;
  if (response > 0.0) {
    const double proportional = w.spec.relaxation * error / response;
    // The bias only builds while the wall touches, and no faster than it may move.
    w.speed_bias = std::clamp(w.speed_bias + proportional / kServoIntegralSteps, -vmax, vmax);
    v = std::clamp(proportional + w.speed_bias, -vmax, vmax);
  } else {
    w.speed_bias = 0.0;
    v = error > 0.0 ? vmax : (error < 0.0 ? -vmax : 0.0);  // not touching: approach at full speed
  }
  w.velocity = v * w.normal;
}

void advance_servo_wall(ServoWall& w, Surface& surface, double dt) {
  w.offset += w.velocity * dt;
  surface.set_pose(w.offset, w.velocity);
}

std::vector<double> servo_state(const std::vector<ServoWall>& servos) {
  std::vector<double> out;
  out.reserve(servos.size() * ServoWall::kStateSize);
  for (const ServoWall& w : servos) {
    for (const Vec3* v : {&w.offset, &w.velocity, &w.list_offset})
      for (int d = 0; d < 3; ++d) out.push_back((*v)[d]);
    out.push_back(w.speed_bias);
  }
  return out;
}

void restore_servo_state(const std::vector<double>& state, std::vector<ServoWall>& servos,
                         SurfaceSet& surfaces) {
  std::size_t k = 0;
  for (ServoWall& w : servos) {
    for (Vec3* v : {&w.offset, &w.velocity, &w.list_offset})
      for (int d = 0; d < 3; ++d) (*v)[d] = state[k++];
    w.speed_bias = state[k++];
    surfaces[w.surface]->set_pose(w.offset, w.velocity);
  }
}

}  // namespace kerf
