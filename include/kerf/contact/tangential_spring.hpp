#pragma once
// Tangential spring with Coulomb cap, shared by the contact laws (bench_spec.md section 2,
// the LIGGGHTS `tangential history` form): the spring displacement xi grows with the
// tangential relative velocity, is projected onto the current tangent plane (magnitude
// not kept), and is reset to the cap while sliding. No damping while sliding.
#include "kerf/core/vec3.hpp"

namespace kerf {

/// Updates xi (3 doubles of contact history) and returns the tangential force on a.
inline Vec3 tangential_spring(double* xi, const Vec3& n, const Vec3& v_t, double k_t,
                              double gamma_t, double cap, double dt) {
  Vec3 s(xi[0] + v_t.x() * dt, xi[1] + v_t.y() * dt, xi[2] + v_t.z() * dt);
  s -= s.dot(n) * n;
  Vec3 ft = -k_t * s;
  const double spring2 = ft.squaredNorm();
  if (spring2 > cap * cap) {
    const double spring = std::sqrt(spring2);
    ft *= cap / spring;
    s = ft / (-k_t);
  } else {
    ft -= gamma_t * v_t;
  }
  xi[0] = s.x();
  xi[1] = s.y();
  xi[2] = s.z();
  return ft;
}

}  // namespace kerf
