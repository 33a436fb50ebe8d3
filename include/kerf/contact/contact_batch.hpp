#pragma once
// Contacts in lane (structure-of-arrays) form, so that a contact law evaluates many
// contacts with vector instructions. Every lane performs exactly the floating-point
// operations of a one-lane batch, so a contact's result never depends on its lane, its
// batch or the rank it is computed on (IEEE sqrt and division are exact in vector and
// scalar form; -ffp-contract=off keeps multiply-adds apart).
#include "kerf/contact/pair_coeffs.hpp"

namespace kerf {

inline constexpr int kContactLanes = 16;

template <int W>
struct ContactBatch {
  static constexpr int kWidth = W;
  int n = 0;  ///< lanes in use
  // Kinematics (ContactKinematics, lane by lane).
  alignas(64) double nx[W], ny[W], nz[W];  ///< unit normal from b to a
  alignas(64) double overlap[W], r_eff[W], m_eff[W];
  alignas(64) double vx[W], vy[W], vz[W];  ///< surface velocity of a relative to b
  // Coefficients of each lane's material pair (the fields the laws read).
  alignas(64) double e_star[W], g_star[W], damp_hertz[W], sqrt_st_over_sn[W];
  alignas(64) double kn[W], kt[W], zeta[W], friction[W];
  // Tangential spring history, read and updated.
  alignas(64) double hx[W], hy[W], hz[W];
  // Result: normal force magnitude and tangential force on a.
  alignas(64) double fn[W], tx[W], ty[W], tz[W];

  void set_coeffs(int l, const PairCoeffs& c) {
    e_star[l] = c.e_star;
    g_star[l] = c.g_star;
    damp_hertz[l] = c.damp_hertz;
    sqrt_st_over_sn[l] = c.sqrt_st_over_sn;
    kn[l] = c.kn;
    kt[l] = c.kt;
    zeta[l] = c.zeta;
    friction[l] = c.friction;
  }
};

}  // namespace kerf
