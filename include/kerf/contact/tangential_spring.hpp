#pragma once
// Tangential spring with Coulomb cap, shared by the contact laws (bench_spec.md section 2,
// the LIGGGHTS `tangential history` form): the spring displacement xi grows with the
// tangential relative velocity, is projected onto the current tangent plane (magnitude
// not kept), and is reset to the cap while sliding. No damping while sliding.
#include <cmath>

#include "kerf/contact/contact_batch.hpp"
#include "kerf/core/vec3.hpp"

namespace kerf {

/// Lane l of a batch: updates the history (hx, hy, hz) and writes the tangential force
/// (tx, ty, tz). v_t is the tangential relative velocity, k_t the spring stiffness,
/// gamma_t the damping coefficient, cap the Coulomb limit mu |F_n|. Branch-free so that
/// the lane loop vectorises: both outcomes are formed and one is selected. Always
/// inlined: a call left in the laws' lane loops stops their vectorisation.
template <int W>
[[gnu::always_inline]] inline void tangential_spring_lane(ContactBatch<W>& b, int l, double vtx, double vty,
                                                          double vtz, double k_t, double gamma_t, double cap,
                                                          double dt) {
  const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
  double sx = b.hx[l] + vtx * dt, sy = b.hy[l] + vty * dt, sz = b.hz[l] + vtz * dt;
  const double sn = sx * nx + sy * ny + sz * nz;
  sx -= sn * nx;
  sy -= sn * ny;
  sz -= sn * nz;
  const double fx = -k_t * sx, fy = -k_t * sy, fz = -k_t * sz;
  const double spring2 = fx * fx + fy * fy + fz * fz;
  const bool slide = spring2 > cap * cap;
  // Only read where slide holds (spring2 > 0 there); other lanes may hold inf/NaN.
  const double scale = cap / std::sqrt(spring2);
  const double gx = fx * scale, gy = fy * scale, gz = fz * scale;
  const double hx = gx / -k_t, hy = gy / -k_t, hz = gz / -k_t;
  const double dx = fx - gamma_t * vtx, dy = fy - gamma_t * vty, dz = fz - gamma_t * vtz;
  b.hx[l] = slide ? hx : sx;
  b.hy[l] = slide ? hy : sy;
  b.hz[l] = slide ? hz : sz;
  b.tx[l] = slide ? gx : dx;
  b.ty[l] = slide ? gy : dy;
  b.tz[l] = slide ? gz : dz;
}

}  // namespace kerf

namespace kerf {

/// The same for one contact: updates xi (3 doubles) and returns the tangential force.
inline Vec3 tangential_spring(double* xi, const Vec3& n, const Vec3& v_t, double k_t, double gamma_t,
                              double cap, double dt) {
  ContactBatch<1> b = one_lane(n, xi);
  tangential_spring_lane(b, 0, v_t.x(), v_t.y(), v_t.z(), k_t, gamma_t, cap, dt);
  store_history(b, xi);
  return Vec3(b.tx[0], b.ty[0], b.tz[0]);
}

}  // namespace kerf
