#pragma once
// The per-lane pair geometry that the pair pass gathers (pair_forces.hpp) and that both
// the contact laws' kinematics and the bond step (bond_forces.hpp) read.
#include <cstdint>

namespace kerf {

/// Who each lane's pair is and the geometry from which its kinematics are formed.
template <int W>
struct PairLanes {
  alignas(64) double dx[W], dy[W], dz[W], dist2[W], ri[W], rj[W], mi[W], mj[W];
  alignas(64) double dvx[W], dvy[W], dvz[W], wix[W], wiy[W], wiz[W], wjx[W], wjy[W], wjz[W];
  alignas(64) double ci[W], cj[W];  ///< lever arms to the contact point
  std::uint32_t i[W], j[W], e[W];
  /// The grains touch (in a bonded pass a lane may carry a bond of a pair that does not).
  bool touch[W];
};

}  // namespace kerf
