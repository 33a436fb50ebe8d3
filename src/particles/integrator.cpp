#include "kerf/particles/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace kerf {

namespace {
inline void kick(ParticleStore& p, std::size_t i, double half_dt, const Vec3& g) {
  p.v[i] += half_dt * (p.f[i] * p.inv_mass[i] + g);
  if (!(p.flags[i] & kFlagNoRotate)) p.omega[i] += (half_dt * p.inv_inertia[i]) * p.torque[i];
}
}  // namespace

double verlet_first_half(ParticleStore& p, double dt, const Vec3& gravity) {
  const double half_dt = 0.5 * dt;
  const std::size_t n = p.n_owned();
  double max_d2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.flags[i] & kFlagFixed) continue;
    kick(p, i, half_dt, gravity);
    p.x[i] += dt * p.v[i];
    max_d2 = std::max(max_d2, (p.x[i] - p.x_list_ref[i]).squaredNorm());
  }
  return max_d2;
}

void verlet_second_half(ParticleStore& p, double dt, const Vec3& gravity) {
  const double half_dt = 0.5 * dt;
  const std::size_t n = p.n_owned();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.flags[i] & kFlagFixed) continue;
    kick(p, i, half_dt, gravity);
  }
}

void apply_local_damping(ParticleStore& p, double alpha, const Vec3& gravity) {
  auto sign = [](double v) { return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0); };
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    if (p.flags[i] & kFlagFixed) continue;
    const Vec3 total = p.f[i] + p.mass[i] * gravity;
    for (int a = 0; a < 3; ++a) {
      p.f[i][a] -= alpha * std::abs(total[a]) * sign(p.v[i][a]);
      p.torque[i][a] -= alpha * std::abs(p.torque[i][a]) * sign(p.omega[i][a]);
    }
  }
}

double kinetic_energy(const ParticleStore& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    e += 0.5 * p.mass[i] * p.v[i].squaredNorm() + 0.5 / p.inv_inertia[i] * p.omega[i].squaredNorm();
  return e;
}

}  // namespace kerf
