#pragma once
// Fluid-particle drag closures (../shared/PHYSICS.md "Forces on a particle").
//
// Each closure gives the drag coefficient c [kg/s] of one particle, F_d = c (v_f - w_p),
// from the local porosity n, permeability kappa, the grain diameter D and the relative
// speed |u| = |v_f - w_p|:
//   Darcy (Kozeny-Carman consistent): beta = n^2 mu / kappa, c = beta V_p / (1 - n); then
//     the pressure-gradient and drag forces sum to -V_p grad p / (1 - n), the mixture
//     balance of Darcy's law;
//   Ergun: beta = 150 (1-n)^2 mu / (n D^2) + 1.75 (1-n) rho |u| / D, c = beta V_p / (1 - n);
//   Di Felice (dilute and dense): c = 0.5 C_d rho (pi D^2 / 4) n^(2 - chi) |u|,
//     C_d = (0.63 + 4.8 / sqrt(Re))^2, Re = n rho |u| D / mu,
//     chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2).
// Kozeny-Carman (180) and Ergun (150) differ by 20% at low Reynolds number: the closure
// is always named in the deck and in run.json.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

namespace kerf {

enum class DragClosure { Darcy, Ergun, DiFelice };

inline std::string_view closure_name(DragClosure c) {
  switch (c) {
    case DragClosure::Darcy:
      return "darcy";
    case DragClosure::Ergun:
      return "ergun";
    case DragClosure::DiFelice:
      return "di_felice";
  }
  return "?";
}

struct DragInput {
  double porosity = 0.4;      ///< n, in (0, 1]
  double permeability = 0.0;  ///< kappa [m^2] (Darcy only)
  double diameter = 0.0;      ///< grain diameter D [m]
  double volume = 0.0;        ///< particle volume V_p [m^3]
  double speed = 0.0;         ///< |v_f - w_p| [m/s]
  double viscosity = 1.0e-3;  ///< mu [Pa s]
  double density = 1000.0;    ///< rho_w [kg/m^3]
};

/// Drag coefficient c [kg/s] of one particle: F_d = c (v_f - w_p).
inline double drag_coefficient(DragClosure closure, const DragInput& in) {
  const double n = std::clamp(in.porosity, 1.0e-3, 1.0);
  const double solid = std::max(1.0 - n, 1.0e-6);
  switch (closure) {
    case DragClosure::Darcy:
      return in.permeability > 0.0 ? n * n * in.viscosity / in.permeability * in.volume / solid : 0.0;
    case DragClosure::Ergun: {
      const double d = in.diameter;
      const double beta =
          150.0 * solid * solid * in.viscosity / (n * d * d) + 1.75 * solid * in.density * in.speed / d;
      return beta * in.volume / solid;
    }
    case DragClosure::DiFelice: {
      const double d = in.diameter;
      // |u| C_d written so that it stays finite as |u| -> 0 (the Stokes limit).
      const double stokes = in.viscosity / (n * in.density * d);  // |u| / Re
      const double root = 0.63 * std::sqrt(in.speed) + 4.8 * std::sqrt(stokes);
      const double re = std::max(in.speed / stokes, 1.0e-12);
      const double lg = 1.5 - std::log10(re);
      const double chi = 3.7 - 0.65 * std::exp(-0.5 * lg * lg);
      return 0.5 * in.density * 0.25 * std::numbers::pi * d * d * std::pow(n, 2.0 - chi) * root * root;
    }
  }
  return 0.0;
}

}  // namespace kerf
