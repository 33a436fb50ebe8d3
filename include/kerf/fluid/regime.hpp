#pragma once
// Drained or undrained? The pore-Peclet number of a cut (../shared/PHYSICS.md "Pore
// water"; van Kesteren, Chen et al. eq. 1) compares the time the water needs to flow
// into the dilating zone with the time the tool takes to pass it:
//   D  = kappa / (mu (n beta_f + C_s))   consolidation coefficient [m^2/s]
//   xi = v_c h_i / D                      cutting speed x cut depth / D
// Drained below 1 (no pore-pressure solve needed), undrained above 10.
#include <string_view>

namespace kerf {

enum class DrainageRegime { Drained, Transitional, Undrained };

struct PoreRegime {
  double consolidation = 0.0;  ///< D [m^2/s]
  double peclet = 0.0;         ///< xi [-]
  DrainageRegime regime = DrainageRegime::Drained;
};

/// kappa [m^2], mu [Pa s], porosity n, beta_f [1/Pa], skeleton compressibility C_s [1/Pa],
/// cutting speed v_c [m/s], cut depth h_i [m].
inline PoreRegime pore_regime(double kappa, double mu, double porosity, double beta_f, double c_skeleton,
                              double speed, double depth) {
  PoreRegime r;
  r.consolidation = kappa / (mu * (porosity * beta_f + c_skeleton));
  r.peclet = speed * depth / r.consolidation;
  r.regime = r.peclet < 1.0    ? DrainageRegime::Drained
             : r.peclet > 10.0 ? DrainageRegime::Undrained
                               : DrainageRegime::Transitional;
  return r;
}

inline std::string_view regime_name(DrainageRegime r) {
  switch (r) {
    case DrainageRegime::Drained:
      return "drained";
    case DrainageRegime::Transitional:
      return "transitional";
    case DrainageRegime::Undrained:
      return "undrained";
  }
  return "?";
}

}  // namespace kerf
