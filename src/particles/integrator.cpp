#include "kerf/particles/integrator.hpp"

#include <algorithm>
#include <cmath>

#include "kerf/particles/clump_motion.hpp"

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
    if (p.flags[i] & (kFlagFixed | kFlagClump)) continue;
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
    if (p.flags[i] & (kFlagFixed | kFlagClump)) continue;
    kick(p, i, half_dt, gravity);
  }
}

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read as plain doubles");

void apply_local_damping(ParticleStore& p, double alpha, const Vec3& gravity) {
  // Branch-free sign (0 at rest) so the loop vectorises; held particles are left alone.
  auto sign = [](double v) { return static_cast<double>(v > 0.0) - static_cast<double>(v < 0.0); };
  const std::size_t n = p.n_owned();
  double* const f = p.f.data()->data();
  double* const t = p.torque.data()->data();
  const double* const v = p.v.data()->data();
  const double* const w = p.omega.data()->data();
  for (std::size_t i = 0; i < n; ++i) {
    const double keep = (p.flags[i] & (kFlagFixed | kFlagClump)) ? 0.0 : alpha;
    for (std::size_t a = 0; a < 3; ++a) {
      const std::size_t k = 3 * i + a;
      f[k] -= keep * std::abs(f[k] + p.mass[i] * gravity[static_cast<int>(a)]) * sign(v[k]);
      t[k] -= keep * std::abs(t[k]) * sign(w[k]);
    }
  }
}

double kinetic_energy(const ParticleStore& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    if (!p.is_member(i))
      e += 0.5 * p.mass[i] * p.v[i].squaredNorm() + 0.5 / p.inv_inertia[i] * p.omega[i].squaredNorm();
  return p.has_clumps() ? e + clump_kinetic_energy(p) : e;
}

}  // namespace kerf
