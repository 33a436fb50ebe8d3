#pragma once
// One contact through a law's batch form: the reference entry point for walls, tools
// and tests (ContactKinematics in, ContactForce out). Identical bits to the same
// contact evaluated in any lane of a larger batch.
#include "kerf/contact/contact_batch.hpp"
#include "kerf/contact/contact_kinematics.hpp"

namespace kerf {

/// history: Law::kHistorySize doubles, then kRollingHistory with F.rolling.
template <class Law, ContactFeatures F = ContactFeatures{}>
ContactForce compute_one_contact(const PairCoeffs& c, const ContactKinematics& k, double dt,
                                 double* history) {
  ContactBatch<1> b = one_lane(k.n, history);
  b.overlap[0] = k.overlap;
  b.r_eff[0] = k.r_eff;
  b.m_eff[0] = k.m_eff;
  b.vx[0] = k.v_rel.x();
  b.vy[0] = k.v_rel.y();
  b.vz[0] = k.v_rel.z();
  b.set_coeffs(0, c);
  double* roll = history + Law::kHistorySize;
  b.template set_features<F>(0, c, roll);
  if constexpr (F.rolling) {
    b.wx[0] = k.omega_rel.x();
    b.wy[0] = k.omega_rel.y();
    b.wz[0] = k.omega_rel.z();
  }
  Law::template compute_batch<F>(b, dt);
  store_history(b, history);
  ContactForce out;
  out.normal = b.fn[0];
  out.tangential = Vec3(b.tx[0], b.ty[0], b.tz[0]);
  if constexpr (F.rolling) {
    roll[0] = b.rx[0];
    roll[1] = b.ry[0];
    roll[2] = b.rz[0];
    out.rolling = Vec3(b.rx[0], b.ry[0], b.rz[0]);
  }
  return out;
}

}  // namespace kerf
