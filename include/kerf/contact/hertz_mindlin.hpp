#pragma once
// Hertz-Mindlin with tangential history, restitution-based damping and Coulomb friction:
// the LIGGGHTS `gran model hertz tangential history` law (../shared/bench/bench_spec.md
// section 2, doc/physics.md). The damped normal force is not clipped at zero, so it can
// turn slightly attractive just before separation (as in LIGGGHTS).
#include <cmath>
#include <limits>
#include <numbers>

#include "kerf/contact/contact_features.hpp"
#include "kerf/contact/contact_kinematics.hpp"
#include "kerf/contact/material.hpp"
#include "kerf/contact/one_contact.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/contact/tangential_spring.hpp"

namespace kerf {

struct HertzMindlin {
  static constexpr const char* kName = "hertz_mindlin";
  static constexpr int kHistorySize = 3;  ///< tangential spring xi
  /// Stable time step as a fraction of the Rayleigh time of the smallest particle.
  static constexpr double kDefaultDtFraction = 0.2;
  static constexpr double kMaxDtFraction = 0.3;
  static constexpr const char* kReferenceTimeName = "Rayleigh time";
  /// A DMT pull-off presses grains into each other far deeper than any load of a cohesionless
  /// bed: the Hertz stiffness there, not the Rayleigh time, limits the step. The packing's
  /// deepest contacts carry about this many pull-offs (doc/physics.md "Critical time step"; the
  /// settled clay layer of `lab.py shear` under 5 kPa: 5.2, overlap 0.085 r).
  static constexpr double kCohesiveLoadFactor = 5.0;
  /// Fractions of the cohesive contact time, as the linear law's of its sqrt(m/k): the clay
  /// layer rested at 0.16 and 0.19 of it and never came to rest at 0.25.
  static constexpr double kCohesiveDefaultDtFraction = 0.15;
  static constexpr double kCohesiveMaxDtFraction = 0.2;

  /// history: kHistorySize doubles, then kRollingHistory more with F.rolling.
  template <ContactFeatures F = ContactFeatures{}>
  static ContactForce compute(const PairCoeffs& c, const ContactKinematics& k, double dt, double* history) {
    return compute_one_contact<HertzMindlin, F>(c, k, dt, history);
  }

  /// Lanes 0..n-1 of b: normal force fn, tangential force and updated history, plus
  /// the optional parts F (contact_features.hpp).
  template <ContactFeatures F = ContactFeatures{}, int W>
  static void compute_batch(ContactBatch<W>& b, double dt) {
    for (int l = 0, n = b.n; l < n; ++l) {
      const double overlap = b.overlap[l];
      const double a = std::sqrt(b.r_eff[l] * overlap);
      const double s_n = 2.0 * b.e_star[l] * a;
      const double damp_n = b.damp_hertz[l] * std::sqrt(s_n * b.m_eff[l]);
      const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
      const double v_n = b.vx[l] * nx + b.vy[l] * ny + b.vz[l] * nz;
      const double fn = (4.0 / 3.0) * b.e_star[l] * a * overlap - damp_n * v_n;
      const double k_t = 8.0 * b.g_star[l] * a;
      const double damp_t = damp_n * b.sqrt_st_over_sn[l];
      tangential_spring_lane(b, l, b.vx[l] - v_n * nx, b.vy[l] - v_n * ny, b.vz[l] - v_n * nz, k_t, damp_t,
                             b.friction[l] * std::abs(fn), dt);
      apply_contact_features<F>(b, l, fn, s_n, dt);
    }
  }

  /// Rayleigh time pi r sqrt(rho/G) / (0.1631 nu + 0.8766) of a particle of this material.
  static double reference_time(const Material& m, double radius, double /*mass*/, double /*max_kn*/) {
    return std::numbers::pi * radius * std::sqrt(m.density / m.shear_modulus()) /
           (0.1631 * m.poisson_ratio + 0.8766);
  }

  /// Cohesive contact time sqrt(m / k_n(delta_c)): k_n at the overlap delta_c where the Hertz
  /// force is kCohesiveLoadFactor pull-offs 2 pi Gamma R*; infinite without a pull-off.
  static double cohesive_reference_time(const PairCoeffs& c, double r_eff, double mass) {
    if (!(c.pull_off_2pi > 0.0) || !(c.e_star > 0.0)) return std::numeric_limits<double>::infinity();
    const double force = kCohesiveLoadFactor * c.pull_off_2pi * r_eff;
    const double overlap = std::cbrt(std::pow(force / ((4.0 / 3.0) * c.e_star * std::sqrt(r_eff)), 2.0));
    return std::sqrt(mass / normal_stiffness(c, r_eff, overlap));
  }

  /// Tangent normal stiffness dF_n/d(overlap) = 2 E* sqrt(R* overlap) (servo wall gains).
  static double normal_stiffness(const PairCoeffs& c, double r_eff, double overlap) {
    return 2.0 * c.e_star * std::sqrt(r_eff * overlap);
  }

  /// Normal damping coefficient dF_n/dv_n at this overlap (as in compute_batch).
  static double normal_damping(const PairCoeffs& c, double r_eff, double m_eff, double overlap) {
    return c.damp_hertz * std::sqrt(normal_stiffness(c, r_eff, overlap) * m_eff);
  }

  /// Elastic normal force (4/3) E* sqrt(R*) overlap^(3/2), without damping or cohesion.
  static double elastic_normal_force(const PairCoeffs& c, double r_eff, double overlap) {
    return (4.0 / 3.0) * c.e_star * std::sqrt(r_eff * overlap) * overlap;
  }

  /// Elastic energy stored in a contact: (8/15) E* sqrt(R*) overlap^(5/2).
  static double normal_energy(const PairCoeffs& c, double r_eff, double overlap) {
    return (8.0 / 15.0) * c.e_star * std::sqrt(r_eff) * std::pow(overlap, 2.5);
  }
};

}  // namespace kerf
