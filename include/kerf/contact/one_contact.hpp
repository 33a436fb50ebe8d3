#pragma once
// One contact through a law's batch form: the reference entry point for walls, tools
// and tests (ContactKinematics in, ContactForce out). Identical bits to the same
// contact evaluated in any lane of a larger batch.
#include "kerf/contact/contact_batch.hpp"
#include "kerf/contact/contact_kinematics.hpp"

namespace kerf {

template <class Law>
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
  Law::compute_batch(b, dt);
  store_history(b, history);
  ContactForce out;
  out.normal = b.fn[0];
  out.tangential = Vec3(b.tx[0], b.ty[0], b.tz[0]);
  return out;
}

}  // namespace kerf
