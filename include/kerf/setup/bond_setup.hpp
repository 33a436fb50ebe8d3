#pragma once
// Deck -> bonds of a run (doc/physics.md "Bonds", doc/deck.md "bonds"). Every input error
// is raised here, before anything is computed or written.
#include "kerf/core/deck.hpp"
#include "kerf/setup/simulation.hpp"

namespace kerf {

/// Reads bonds.* into sim.bonds and sets the pair history stride (after the materials and
/// the contact law are known). Checks strengths, scatter, joint planes.
void configure_bonds(const Deck& deck, Simulation& sim);

/// Checks that need the particles: the gap tolerance must fit in the list skin.
void finalize_bonds(const Deck& deck, Simulation& sim);

/// Critical time of the stiffest bond, sqrt(m / (kn Abar)) of the smallest bondable
/// particle (infinite without bonds).
double bond_reference_time(const Simulation& sim);

}  // namespace kerf
