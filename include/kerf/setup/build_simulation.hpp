#pragma once
// Deck -> Simulation. Everything a deck can get wrong is checked here, before any
// compute and before anything is written, with the key path in the message.
#include <cstdint>

#include "kerf/core/deck.hpp"
#include "kerf/parallel/comm.hpp"
#include "kerf/setup/simulation.hpp"

namespace kerf {

/// Materials, contact law, box, walls, tools and controls. No particles yet.
void configure_simulation(const Deck& deck, const Comm& comm, Simulation& sim);

/// Initial particles from particles.file (CSV or HDF5 bed). CSV is read on rank 0 and
/// given global ids in spatial order (locality); the step loop distributes them.
void load_particles_from_file(const Deck& deck, Simulation& sim);

/// Mass and inverse inertia from radius and material density (after loading/restart).
void derive_particle_masses(Simulation& sim);

/// Largest radius, time step choice and guard limits that depend on the particles.
/// Throws InputError if the deck's dt is above the stable fraction (unless allowed).
void finalize_particle_dependent(const Deck& deck, Simulation& sim);

/// InputError if a wall or tool overlaps a particle by more than guards.initial_overlap.
void check_initial_overlaps(Simulation& sim);

/// Number of steps the deck asks for (steps, or duration / dt rounded up).
std::int64_t requested_steps(const Deck& deck, double dt);

}  // namespace kerf
