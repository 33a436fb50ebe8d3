#pragma once
// Linear spring-dashpot in normal and tangential direction with Coulomb friction.
// F_n = k_n delta - c_n v_n with c_n = 2 zeta sqrt(m* k_n), zeta from the restitution,
// not clipped at zero, so the restitution is exactly
// e = exp(-pi zeta / sqrt(1 - zeta^2)) and the contact time pi / (omega sqrt(1 - zeta^2)).
#include <cmath>

#include "kerf/contact/contact_features.hpp"
#include "kerf/contact/contact_kinematics.hpp"
#include "kerf/contact/material.hpp"
#include "kerf/contact/one_contact.hpp"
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

  /// history: kHistorySize doubles, then kRollingHistory more with F.rolling.
  template <ContactFeatures F = ContactFeatures{}>
  static ContactForce compute(const PairCoeffs& c, const ContactKinematics& k, double dt, double* history) {
    return compute_one_contact<LinearSpring, F>(c, k, dt, history);
  }

  /// Lanes 0..n-1 of b: normal force fn, tangential force and updated history, plus
  /// the optional parts F (contact_features.hpp).
  template <ContactFeatures F = ContactFeatures{}, int W>
  static void compute_batch(ContactBatch<W>& b, double dt) {
    for (int l = 0, n = b.n; l < n; ++l) {
      const double two_zeta_sqrt_m = 2.0 * b.zeta[l] * std::sqrt(b.m_eff[l]);
      const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
      const double v_n = b.vx[l] * nx + b.vy[l] * ny + b.vz[l] * nz;
      const double fn = b.kn[l] * b.overlap[l] - two_zeta_sqrt_m * std::sqrt(b.kn[l]) * v_n;
      tangential_spring_lane(b, l, b.vx[l] - v_n * nx, b.vy[l] - v_n * ny, b.vz[l] - v_n * nz, b.kt[l],
                             two_zeta_sqrt_m * std::sqrt(b.kt[l]), b.friction[l] * std::abs(fn), dt);
      apply_contact_features<F>(b, l, fn, b.kn[l], dt);
    }
  }

  static double reference_time(const Material& /*m*/, double /*radius*/, double mass, double max_kn) {
    return std::sqrt(mass / max_kn);
  }

  /// Normal stiffness k_n (servo wall gains).
  static double normal_stiffness(const PairCoeffs& c, double /*r_eff*/, double /*overlap*/) { return c.kn; }

  /// Normal damping coefficient 2 zeta sqrt(m* k_n) (as in compute_batch).
  static double normal_damping(const PairCoeffs& c, double /*r_eff*/, double m_eff, double /*overlap*/) {
    return 2.0 * c.zeta * std::sqrt(m_eff) * std::sqrt(c.kn);
  }

  /// Elastic normal force k_n overlap, without damping or cohesion.
  static double elastic_normal_force(const PairCoeffs& c, double /*r_eff*/, double overlap) {
    return c.kn * overlap;
  }

  static double normal_energy(const PairCoeffs& c, double /*r_eff*/, double overlap) {
    return 0.5 * c.kn * overlap * overlap;
  }
};

}  // namespace kerf
