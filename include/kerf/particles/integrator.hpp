#pragma once
// Velocity Verlet for translation and rotation of spheres (LAMMPS nve/sphere):
//   half kick:  v += dt/2 (f/m + g),  omega += dt/2 torque/I
//   drift:      x += dt v
// Gravity enters here so that f holds contact forces only. Clump members are moved by
// clump_motion.hpp instead.
#include "kerf/particles/particle_store.hpp"

namespace kerf {

/// First half step of the owned particles: kick then drift. Returns the largest squared
/// displacement since x_list_ref (the neighbor-rebuild criterion).
double verlet_first_half(ParticleStore& p, double dt, const Vec3& gravity);
/// Second half step: kick with the new forces.
void verlet_second_half(ParticleStore& p, double dt, const Vec3& gravity);

/// Cundall local damping (PFC, Yade NewtonIntegrator.damping): each component of the
/// unbalanced force f + m g and of the torque loses alpha times its magnitude against
/// the sign of the matching (half-step) velocity component. Owned, non-fixed particles.
void apply_local_damping(ParticleStore& p, double alpha, const Vec3& gravity);

/// Kinetic energy (translational + rotational) of the owned particles, clumps as bodies.
double kinetic_energy(const ParticleStore& p);

}  // namespace kerf
