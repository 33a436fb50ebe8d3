#pragma once
// Rigid-body motion of clumps. The members of a clump are particles that carry their
// body's state (ParticleStore clump fields); the owned members of one body are
// consecutive in the owned range (members get consecutive ids, owned particles are in id
// order, and the members of a body are binned together by its centre).
//
// Velocity Verlet for the body, with the angular momentum as the rotational variable:
//   half kick:  V += dt/2 (F/M + g),  L += dt/2 T
//   drift:      X += dt V,  q <- exp(dt omega) q  with omega = R I^-1 R^T L taken at
//               the half-turned orientation (a fixed-point iteration)
//   half kick with the new forces.
// omega is recomputed from L in the rotated frame, so a free body keeps L exactly.
#include <cstddef>
#include <vector>

#include "kerf/particles/particle_store.hpp"

namespace kerf {

/// [first, end) of the owned members of each body, in owned order.
struct BodyRange {
  std::size_t first, end;
};
std::vector<BodyRange> owned_bodies(const ParticleStore& p);

/// First half step of every owned clump; moves its members with it. Returns the largest
/// squared member displacement since x_list_ref.
double clump_first_half(ParticleStore& p, double dt, const Vec3& gravity);
/// Second half step with the new forces; `local_damping` applies Cundall damping to the
/// body's force and torque (the members are left out of the per-particle damping).
void clump_second_half(ParticleStore& p, double dt, const Vec3& gravity, double local_damping);

/// Places a body's members from its state: x = X + R offset, v = V + omega x (R offset).
void place_members(ParticleStore& p, const BodyRange& b, const Vec3& omega);

/// Kinetic energy of the owned clumps: 1/2 M V^2 + 1/2 omega . L.
double clump_kinetic_energy(const ParticleStore& p);
/// Linear momentum of the owned clumps.
Vec3 clump_momentum(const ParticleStore& p);

inline Quat body_rotation(const ParticleStore& p, std::size_t i) {
  const Vec4& q = p.body_q[i];
  return Quat(q[0], q[1], q[2], q[3]);
}

}  // namespace kerf
