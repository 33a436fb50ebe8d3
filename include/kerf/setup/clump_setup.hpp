#pragma once
// Clumps of a run from the deck's particles.clump section.
#include "kerf/core/deck.hpp"
#include "kerf/setup/simulation.hpp"

namespace kerf {

/// Whether the deck asks for clumps.
bool clumps_requested(const Deck& deck);

/// Fresh run: replaces every owned sphere (gid g, radius R) by the members 4g..4g+3 of a
/// clump inscribed in it (bounding radius R, same centre and velocity), at an
/// orientation drawn from (seed, g) so it does not depend on the rank count. Call after
/// the initial particles and the bond set-up (clumps cannot be bonded).
void make_clumps(const Deck& deck, Simulation& sim);

}  // namespace kerf
