#include "kerf/particles/integrator.hpp"

#include <algorithm>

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

double kinetic_energy(const ParticleStore& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    e += 0.5 * p.mass[i] * p.v[i].squaredNorm() + 0.5 / p.inv_inertia[i] * p.omega[i].squaredNorm();
  return e;
}

}  // namespace kerf
