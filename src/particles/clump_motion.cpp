#include "kerf/particles/clump_motion.hpp"

#include <algorithm>
#include <cmath>

namespace kerf {

namespace {

struct BodyLoad {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();  ///< about the centre of mass
};

BodyLoad body_load(const ParticleStore& p, const BodyRange& b) {
  BodyLoad l;
  const Vec3& c = p.body_x[b.first];
  for (std::size_t i = b.first; i < b.end; ++i) {
    l.force += p.f[i];
    l.torque += (p.x[i] - c).cross(p.f[i]) + p.torque[i];
  }
  return l;
}

/// omega = R I^-1 R^T L and L = R I R^T omega for principal moments I.
Vec3 omega_of(const Mat3& R, const Vec3& inertia, const Vec3& L) {
  return R * (R.transpose() * L).cwiseQuotient(inertia);
}
Vec3 momentum_of(const Mat3& R, const Vec3& inertia, const Vec3& omega) {
  return R * (R.transpose() * omega).cwiseProduct(inertia);
}

constexpr int kMidpointPasses = 2;

/// q turned by the rotation vector w t (world frame).
Quat rotated(const Quat& q, const Vec3& w, double t) {
  const double angle = w.norm() * t;
  if (!(angle > 0.0)) return q;
  return (Quat(Eigen::AngleAxisd(angle, w / w.norm())) * q).normalized();
}

double sign(double v) { return static_cast<double>(v > 0.0) - static_cast<double>(v < 0.0); }

/// Writes the body state (already in body_*[first]) to every member.
void spread_state(ParticleStore& p, const BodyRange& b) {
  for (std::size_t i = b.first + 1; i < b.end; ++i) {
    p.body_x[i] = p.body_x[b.first];
    p.body_v[i] = p.body_v[b.first];
    p.body_q[i] = p.body_q[b.first];
  }
}

}  // namespace

std::vector<BodyRange> owned_bodies(const ParticleStore& p) {
  std::vector<BodyRange> out;
  const std::size_t n = p.n_owned();
  for (std::size_t i = 0; i < n;) {
    if (!p.is_member(i)) {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < n && p.is_member(j) && p.body[j] == p.body[i]) ++j;
    out.push_back({i, j});
    i = j;
  }
  return out;
}

void place_members(ParticleStore& p, const BodyRange& b, const Vec3& omega) {
  const Mat3 R = body_rotation(p, b.first).toRotationMatrix();
  const Vec3& c = p.body_x[b.first];
  const Vec3& v = p.body_v[b.first];
  for (std::size_t i = b.first; i < b.end; ++i) {
    const Vec3 arm = R * p.body_offset[i];
    p.x[i] = c + arm;
    p.v[i] = v + omega.cross(arm);
    p.omega[i] = omega;
  }
}

double clump_first_half(ParticleStore& p, double dt, const Vec3& gravity) {
  const double h = 0.5 * dt;
  double max_d2 = 0.0;
  for (const BodyRange& b : owned_bodies(p)) {
    const std::size_t k = b.first;
    if (p.flags[k] & kFlagFixed) continue;
    const BodyLoad l = body_load(p, b);
    const double m = p.body_mass[k];
    const Vec3& inertia = p.body_inertia[k];
    p.body_v[k] += h * (l.force / m + gravity);
    p.body_x[k] += dt * p.body_v[k];
    Quat q = body_rotation(p, k);
    const Mat3 R = q.toRotationMatrix();
    const Vec3 L = momentum_of(R, inertia, p.omega[k]) + h * l.torque;
    // The rotation over the step uses omega at the half-turned orientation (two
    // fixed-point passes), which makes the free-body energy error second order.
    Vec3 w = omega_of(R, inertia, L);
    for (int pass = 0; pass < kMidpointPasses; ++pass)
      w = omega_of(rotated(q, w, 0.5 * dt).toRotationMatrix(), inertia, L);
    q = rotated(q, w, dt);
    p.body_q[k] = Vec4(q.w(), q.x(), q.y(), q.z());
    spread_state(p, b);
    place_members(p, b, omega_of(q.toRotationMatrix(), inertia, L));
    for (std::size_t i = b.first; i < b.end; ++i)
      max_d2 = std::max(max_d2, (p.x[i] - p.x_list_ref[i]).squaredNorm());
  }
  return max_d2;
}

void clump_second_half(ParticleStore& p, double dt, const Vec3& gravity, double local_damping) {
  const double h = 0.5 * dt;
  for (const BodyRange& b : owned_bodies(p)) {
    const std::size_t k = b.first;
    if (p.flags[k] & kFlagFixed) continue;
    BodyLoad l = body_load(p, b);
    const double m = p.body_mass[k];
    if (local_damping > 0.0)
      for (int a = 0; a < 3; ++a) {
        l.force[a] -= local_damping * std::abs(l.force[a] + m * gravity[a]) * sign(p.body_v[k][a]);
        l.torque[a] -= local_damping * std::abs(l.torque[a]) * sign(p.omega[k][a]);
      }
    const Vec3& inertia = p.body_inertia[k];
    p.body_v[k] += h * (l.force / m + gravity);
    const Mat3 R = body_rotation(p, k).toRotationMatrix();
    const Vec3 L = momentum_of(R, inertia, p.omega[k]) + h * l.torque;
    spread_state(p, b);
    place_members(p, b, omega_of(R, inertia, L));
  }
}

double clump_kinetic_energy(const ParticleStore& p) {
  double e = 0.0;
  for (const BodyRange& b : owned_bodies(p)) {
    const std::size_t k = b.first;
    const Mat3 R = body_rotation(p, k).toRotationMatrix();
    const Vec3& w = p.omega[k];
    e += 0.5 * p.body_mass[k] * p.body_v[k].squaredNorm() + 0.5 * w.dot(momentum_of(R, p.body_inertia[k], w));
  }
  return e;
}

Vec3 clump_momentum(const ParticleStore& p) {
  Vec3 m = Vec3::Zero();
  for (const BodyRange& b : owned_bodies(p)) m += p.body_mass[b.first] * p.body_v[b.first];
  return m;
}

}  // namespace kerf
