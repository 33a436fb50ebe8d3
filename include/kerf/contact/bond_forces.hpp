#pragma once
// Making bonds, and the bond half of the pair pass (model: bond_model.hpp).
//
// The bonds are stepped inside the pair pass (pair_forces.hpp): its gather, which loads
// each listed pair's particles once, gives a bonded pair's lane its bond too, and its
// scatter adds the bond's loads with the contact's. So every particle adds its bond
// forces in partner-gid order on any rank count; a pair shared by two ranks is evaluated
// by both with the same operations and breaks on both in the same step. Each break is
// recorded once, by the rank that owns the pair's lower-gid particle.
#include <cstdint>
#include <vector>

#include "kerf/contact/bond_model.hpp"
#include "kerf/contact/pair_lanes.hpp"
#include "kerf/contact/parallel_bond.hpp"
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
  std::uint64_t regions = 0;    ///< bit k: the bond was made in damage region k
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

/// What a step of the bonds needs besides the pair list, and what it counts.
struct BondStep {
  const BondModel* model = nullptr;
  /// The step: increments from the relative motion over dt (the velocities are the
  /// half-step ones, so v dt is the displacement of the step). 0 outside a step: the
  /// loads are applied as they stand.
  double dt = 0.0;
  double max_gap = 0.0;  ///< a bond whose gap exceeds it breaks in tension (the list would lose it)
  std::int64_t step = 0;
  double time = 0.0;
  std::vector<CrackEvent>* events = nullptr;  ///< breaks are appended
  BondCounts counts;                          ///< out
};

/// The bond half of a pair batch: the bond set's constants and the bond's state per
/// lane, and what the step adds to the pair's particles.
template <int W>
struct BondLanes {
  BondBatch<W> law;
  alignas(64) double lambda[W], modulus[W], shear_fraction[W], ci[W], cj[W], gap[W];
  alignas(64) double vrx[W], vry[W], vrz[W];  ///< relative velocity at the bond centre (for its dashpot)
  // The force on i (-force on j) and the torques on i and on j.
  alignas(64) double fx[W], fy[W], fz[W], tix[W], tiy[W], tiz[W], tjx[W], tjy[W], tjz[W];
  std::uint32_t slot[W];
  int set[W];
  bool on[W];  ///< the lane carries an intact bond (after the step: one that held)
};

/// Lane l carries the intact bond in slot k, state h (BondSlot layout).
template <int W>
inline void load_bond_lane(BondLanes<W>& q, int l, const double* h, std::uint32_t k, const BondModel& model) {
  const auto set = static_cast<std::size_t>(h[BondSlot::kSet]);
  const BondSetConstants& c = model.constants[set];
  BondBatch<W>& b = q.law;
  q.lambda[l] = c.lambda;
  q.modulus[l] = c.modulus;
  q.shear_fraction[l] = c.shear_fraction;
  b.moments[l] = c.moments;
  b.tan_phi[l] = c.tan_phi;
  q.slot[l] = k;
  q.set[l] = static_cast<int>(set);
  q.on[l] = true;
  b.sigma_c[l] = h[BondSlot::kTensile];
  b.tau_c[l] = h[BondSlot::kShear];
  b.onx[l] = h[BondSlot::kNormal];
  b.ony[l] = h[BondSlot::kNormal + 1];
  b.onz[l] = h[BondSlot::kNormal + 2];
  b.fn[l] = h[BondSlot::kNormalForce];
  b.fsx[l] = h[BondSlot::kShearForce];
  b.fsy[l] = h[BondSlot::kShearForce + 1];
  b.fsz[l] = h[BondSlot::kShearForce + 2];
  b.mt[l] = h[BondSlot::kTwist];
  b.mbx[l] = h[BondSlot::kBend];
  b.mby[l] = h[BondSlot::kBend + 1];
  b.mbz[l] = h[BondSlot::kBend + 2];
}

/// One step of the bonds in lanes 0..n-1 whose `on` is set, from the lanes' pair
/// geometry g: state updated in the list's bond table, breaks recorded (and their lanes'
/// `on` cleared), the loads of the others formed in q. Counts into s.counts.
void step_bond_lanes(const PairLanes<kBondLanes>& g, BondLanes<kBondLanes>& q, int n, const ParticleStore& p,
                     PairList& list, BondStep& s);

/// Intact bonds of each local particle into p.bonds (for output).
void count_particle_bonds(ParticleStore& p, const PairList& list);

}  // namespace kerf
