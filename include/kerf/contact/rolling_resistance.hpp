#pragma once
// Elastic-plastic rolling resistance (Ai et al. 2011, model type C without its viscous
// part): a rolling torque spring that grows with the relative rotation of the two
// bodies in the tangent plane and is capped at full mobilisation. It stands in for the
// shape of real grains, which round spheres lack.
#include <cmath>

#include "kerf/contact/contact_batch.hpp"

namespace kerf {

/// Lane l: updates the rolling torque on a, (rx, ry, rz), from the relative angular
/// velocity (wx, wy, wz). k_n is the contact's normal tangent stiffness (Hertz S_n,
/// linear k_n), fn_abs the law's |F_n|. Branch-free like the tangential spring.
///   k_r = 2.25 mu_r^2 R*^2 k_n,  M = M_old - k_r w dt,  M projected on the tangent plane
///   (drops the twist part and turns the old torque with the contact),
///   |M| <= mu_r R* |F_n| (reset to the cap while rolling on).
template <int W>
[[gnu::always_inline]] inline void rolling_resistance_lane(ContactBatch<W>& b, int l, double k_n,
                                                           double fn_abs, double dt) {
  const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
  const double r = b.r_eff[l];
  const double k_r = b.rolling_stiffness[l] * k_n * (r * r);
  const double k_r_dt = k_r * dt;
  double mx = b.rx[l] - k_r_dt * b.wx[l], my = b.ry[l] - k_r_dt * b.wy[l], mz = b.rz[l] - k_r_dt * b.wz[l];
  const double mn = mx * nx + my * ny + mz * nz;
  mx -= mn * nx;
  my -= mn * ny;
  mz -= mn * nz;
  const double cap = b.rolling_friction[l] * r * fn_abs;
  const double m2 = mx * mx + my * my + mz * mz;
  const bool full = m2 > cap * cap;
  // Only read where full holds (m2 > 0 there).
  const double scale = cap / std::sqrt(m2);
  b.rx[l] = full ? mx * scale : mx;
  b.ry[l] = full ? my * scale : my;
  b.rz[l] = full ? mz * scale : mz;
}

}  // namespace kerf
