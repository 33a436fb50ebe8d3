#pragma once
// Stability of the explicit solid-fluid exchange (doc/physics.md "Coupling stability").
//
// The pressure is solved implicitly over the coupling interval T = N dt, but the force it
// gives the particles is held for the N DEM steps that follow; only the drag's
// -c v part acts on the current velocity. Linearise one Fourier mode exp(i k x) of a
// saturated skeleton with porosity n, solid mass rho' = rho_s (1 - n) per unit volume,
// storage S, mobility kappa/mu and momentum exchange C (= beta, drag per unit volume and
// relative velocity; n^2 mu / kappa for the Darcy closure). With the coarse-grained
// solid velocity w equal to the particles' velocity v in the mode, one interval maps
// (p, v) to
//   p' = alpha p + gamma v,          alpha = (S/T) / (S/T + kappa k^2/mu), gamma = -i k / (S/T + kappa
//   k^2/mu) F  = -i k p' + C v                                     (held force per unit volume) v' = a^N v +
//   (1 - a^N) F / C,     a = 1 - C dt / rho'             (N explicit drag steps)
// whose matrix has determinant alpha and a real trace. The coupling is stable while the
// spectral radius stays <= 1 for every resolved wavenumber, k <= 1/h for the grid's
// central differences. Two limits show inside: undrained (S large), the water is a spring
// of modulus 1/S and T < 2 h sqrt(rho' S); drained (S -> 0) every wavenumber gives
// v' = (1 - (1 - a^N) mu / (kappa C)) v, which for the Darcy closure (C = n^2 mu / kappa)
// falls below -1 once a^N < 1 - 2 n^2: the held pressure force over-corrects the grains'
// drag, and loose packings (n above 0.71) are stable at any interval. The per-step drag
// itself needs C dt / rho' < 2.
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace kerf {

struct CouplingMode {
  double h = 1.0;             ///< smallest cell edge [m]
  double rho_solid = 2650.0;  ///< grain density [kg/m^3]
  double porosity = 0.4;
  double storage = 0.0;   ///< S [1/Pa]
  double kappa = 1.0;     ///< [m^2]
  double mu = 1.0e-3;     ///< [Pa s]
  double exchange = 0.0;  ///< C [kg/(m^3 s)]
};

/// Largest spectral radius over the resolved wavenumbers of an interval of n_steps steps.
inline double coupling_amplification(const CouplingMode& m, double dt, long n_steps) {
  if (m.porosity >= 1.0) return 0.0;  // no skeleton: nothing to hold a force against
  const double n = std::max(m.porosity, 1e-6);
  const double rho = m.rho_solid * std::max(1.0 - n, 1e-6);
  const double t = dt * static_cast<double>(n_steps);
  const double a = 1.0 - m.exchange * dt / rho;
  const double decay = m.exchange > 0.0 ? 1.0 - std::pow(a, static_cast<double>(n_steps)) : 0.0;
  const double held = -1.0;  // held force per unit volume per i k p'
  double worst = 0.0;
  constexpr int kSamples = 64;
  for (int s = 1; s <= kSamples; ++s) {
    const double k = static_cast<double>(s) / (kSamples * m.h);
    const double den = m.storage / t + m.kappa * k * k / m.mu;
    const double alpha = m.storage / t / den;
    // v' gains (1 - a^N) D k^2/(den C) v from the pressure the mode itself makes.
    const double m22 = m.exchange > 0.0 ? 1.0 + decay * held * k * k / (den * m.exchange)
                                        : 1.0 + held * k * k / den * t / rho;
    const double trace = alpha + m22;
    const std::complex<double> disc = std::sqrt(std::complex<double>(trace * trace - 4.0 * alpha, 0.0));
    const double r = std::max(std::abs(0.5 * (trace + disc)), std::abs(0.5 * (trace - disc)));
    worst = std::max(worst, r);
  }
  return worst;
}

/// Largest coupling interval (DEM steps of dt, up to `cap`) that keeps the mode stable.
inline long max_coupling_interval(const CouplingMode& m, double dt, long cap = 1000000) {
  auto stable = [&](long steps) { return coupling_amplification(m, dt, steps) <= 1.0 + 1e-12; };
  if (!stable(1)) return 0;
  long lo = 1, hi = 2;
  while (hi <= cap && stable(hi)) {
    lo = hi;
    hi *= 2;
  }
  if (hi > cap) return cap;
  while (hi - lo > 1) {
    const long mid = lo + (hi - lo) / 2;
    (stable(mid) ? lo : hi) = mid;
  }
  return lo;
}

/// A coupling mode with its stability limit at dt, the interval advised there, and the
/// step it was taken at.
struct CouplingLimit {
  CouplingMode mode;
  long max_interval = 0;  ///< max_coupling_interval(mode, dt)
  long advised = 0;       ///< max_interval, or its `share` (at least 1 step) where that was asked
  long step = 0;
};

/// `share` < 1 advises that part of the limit: where the mode's estimate is known to lie
/// above the true limit (bonded beds, doc/pore_water.md "Bonded rock: the limit measured").
inline CouplingLimit coupling_limit(const CouplingMode& m, double dt, long step, double share = 1.0) {
  const long limit = max_coupling_interval(m, dt);
  const long advised =
      share < 1.0 && limit > 1 ? std::max(1L, static_cast<long>(share * static_cast<double>(limit))) : limit;
  return {m, limit, advised, step};
}

/// Whether the pore water acts as a spring (undrained within a cell) over T.
inline bool coupling_undrained(const CouplingMode& m, double interval_seconds) {
  const double k = 1.0 / m.h;
  return m.storage / interval_seconds > m.kappa * k * k / m.mu;
}

}  // namespace kerf
