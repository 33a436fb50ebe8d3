#pragma once
// particles.hold: boxes whose grains are held in place for the whole run, as a clamp holds
// a rock sample in a cutting rig. Held grains bond and touch like the others, but never
// move, so the bonds to them anchor the bed against the tool's push and lift.
#include <cstdint>
#include <vector>

#include "kerf/core/box.hpp"
#include "kerf/core/deck.hpp"
#include "kerf/parallel/comm.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

struct HoldBox {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};

/// particles.hold[]: InputError naming the item's key when hi does not exceed lo.
std::vector<HoldBox> read_hold_boxes(const Deck& deck);

/// Flags every owned particle whose centre lies in a box kFlagFixed and stops it (v and
/// omega 0). Collective; returns the particles now fixed over all ranks, each once.
/// InputError naming the box (particles.hold[k]) when one holds no particle on any rank:
/// the deck meant to clamp something.
std::int64_t hold_particles(const std::vector<HoldBox>& boxes, ParticleStore& p, const Comm& comm);

/// Particles flagged kFlagFixed, over all ranks (collective).
std::int64_t count_held(const ParticleStore& p, const Comm& comm);

}  // namespace kerf
