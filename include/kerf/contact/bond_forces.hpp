#pragma once
// Making bonds and the per-step bond pass over the pair list (model: bond_model.hpp).
//
// The pass walks the rows in list order, as the contact loop does, so every particle
// adds its bond forces in partner-gid order on any rank count; a pair shared by two
// ranks is evaluated by both with the same operations and breaks on both in the same
// step. Each break is recorded once, by the rank that owns the pair's lower-gid particle.
#include <cstdint>
#include <vector>

#include "kerf/contact/bond_model.hpp"
#include "kerf/core/box.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

inline constexpr int kBondLanes = 16;

/// A bond whose gap grows past this fraction of the list skin breaks in tension: between
/// two list builds partners part by at most one skin and the next build keeps pairs
/// closer than one skin, so an intact bond is never dropped; 0.9 leaves a step's motion.
inline constexpr double kBondMaxGapPerSkin = 0.9;

struct CrackEvent {
  std::int64_t step = 0;
  double time = 0.0;
  Vec3 x = Vec3::Zero();  ///< bond centre when it broke
  BondFailure mode = BondFailure::None;
  std::int64_t a = -1, b = -1;  ///< gids, a < b
  int set = 0;                  ///< 0 intact rock, k joint set k-1
};

struct BondCounts {
  /// Bonds with an owned particle; a bond shared with another rank counts 1/2, so the
  /// sum over ranks is the number of bonds.
  double bonds = 0.0;
  std::int64_t broken = 0;  ///< breaks recorded on this rank this call
};

/// An axis-aligned box of bond centres whose damage is reported.
struct RegionBox {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};

/// Makes a bond for every listed pair of bondable materials whose gap is at most
/// gap_ratio (r_a + r_b), at zero load with the pair's current normal, and marks the
/// regions (at most BondSlot::kMaxRegions) its centre lies in. Sets bonds_initial of the
/// owned particles. The bonds go to the list's bond table (bond_stride must be set).
void install_bonds(ParticleStore& p, PairList& list, const BondModel& model, const Box& box,
                   const std::vector<RegionBox>& regions);

/// Intact bonds: [0] all, [1 + k] those made in region k (shared ones counted 1/2, so
/// the sums over ranks are bond counts).
std::vector<double> count_bonds(const ParticleStore& p, const PairList& list, std::size_t regions);

/// One step of every intact bond: increments from the relative motion over dt (the
/// velocities are the half-step ones, so v dt is the displacement of the step), forces
/// and moments added to both particles, breaks recorded in `events`. A bond whose gap
/// exceeds `max_gap` breaks in tension (the list would lose it at the next build).
BondCounts compute_bond_forces(ParticleStore& p, PairList& list, const BondModel& model, const Box& box,
                               double dt, double max_gap, std::int64_t step, double time,
                               std::vector<CrackEvent>& events);

/// Intact bonds of each local particle into p.bonds (for output).
void count_particle_bonds(ParticleStore& p, const PairList& list);

}  // namespace kerf
