#pragma once
// Linear spring-dashpot in normal and tangential direction with Coulomb friction.
// F_n = k_n delta - c_n v_n with c_n = 2 zeta sqrt(m* k_n), zeta from the restitution,
// not clipped at zero, so the restitution is exactly
// e = exp(-pi zeta / sqrt(1 - zeta^2)) and the contact time pi / (omega sqrt(1 - zeta^2)).
#include <cmath>

#include "kerf/contact/contact_kinematics.hpp"
#include "kerf/contact/material.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/contact/tangential_spring.hpp"

namespace kerf {

struct LinearSpring {
  static constexpr const char* kName = "linear";
  static constexpr int kHistorySize = 3;  ///< tangential spring xi
  /// Fractions of sqrt(m_min / k_n,max): a packing is stable at about 0.1-0.2 of it.
  static constexpr double kDefaultDtFraction = 0.1;
  static constexpr double kMaxDtFraction = 0.2;
  static constexpr const char* kReferenceTimeName = "sqrt(m/k_n)";

  static ContactForce compute(const PairCoeffs& c, const ContactKinematics& k, double dt,
                              double* history) {
    const double two_zeta_sqrt_m = 2.0 * c.zeta * std::sqrt(k.m_eff);
    const double v_n = k.v_rel.dot(k.n);
    ContactForce out;
    out.normal = c.kn * k.overlap - two_zeta_sqrt_m * std::sqrt(c.kn) * v_n;
    const Vec3 v_t = k.v_rel - v_n * k.n;
    out.tangential = tangential_spring(history, k.n, v_t, c.kt, two_zeta_sqrt_m * std::sqrt(c.kt),
                                       c.friction * std::abs(out.normal), dt);
    return out;
  }

  static double reference_time(const Material& /*m*/, double /*radius*/, double mass,
                               double max_kn) {
    return std::sqrt(mass / max_kn);
  }

  static double normal_energy(const PairCoeffs& c, double /*r_eff*/, double overlap) {
    return 0.5 * c.kn * overlap * overlap;
  }
};

}  // namespace kerf
