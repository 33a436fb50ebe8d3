#pragma once
// Permeability of a granular skeleton from its porosity (../shared/PHYSICS.md "Pore
// water"): Kozeny-Carman with sphericity,
//   kappa(n) = (psi d)^2 n^3 / (180 (1 - n)^2),
// capped at kappa_max so that a cell of open water (n -> 1, kappa -> infinity) stays
// well conditioned: the cap only needs to make open water far more permeable than any
// packing, not infinitely so.
#include <algorithm>

namespace kerf {

struct KozenyCarman {
  double diameter = 2.0e-3;   ///< grain diameter d [m]
  double sphericity = 1.0;    ///< psi, 1 for spheres
  double kappa_max = 1.0e-6;  ///< open-water cap [m^2]
  double fixed = 0.0;         ///< > 0: this permeability in every cell instead (tests, measured soils)

  double operator()(double porosity) const {
    if (fixed > 0.0) return fixed;
    const double n = std::clamp(porosity, 0.0, 1.0);
    if (n >= 1.0) return kappa_max;
    const double pd = sphericity * diameter;
    const double kappa = pd * pd * n * n * n / (180.0 * (1.0 - n) * (1.0 - n));
    return std::min(kappa, kappa_max);
  }
};

}  // namespace kerf
