#pragma once
// A material's grain crushing strength (doc/physics.md "Grain crushing"): one sigma_c for
// every grain, or with a Weibull modulus m each grain's own, from McDowell and Bolton's
// survival probability P_s = exp(-(d/d0)^3 (sigma/sigma_c)^m): larger grains are weaker,
// and the grains of one size scatter. A grain's deviate is a hash of its gid and the seed,
// so it is the same on any rank count, after a restart and whichever contact asks.
#include <cmath>
#include <cstdint>

#include "kerf/core/hash.hpp"

namespace kerf {

struct CrushingLaw {
  double strength = 0.0;            ///< sigma_c [Pa]; 0: the material never crushes
  double weibull_modulus = 0.0;     ///< m; 0: every grain has sigma_c
  double reference_diameter = 0.0;  ///< d0 [m] at which sigma_c is the characteristic strength
  std::uint64_t seed = 1;

  bool crushes() const { return strength > 0.0; }

  /// The strength of grain `gid` of diameter d: sigma_c, or with m > 0
  /// sigma_c (d/d0)^(-3/m) (-ln U)^(1/m), U in (0, 1] from the gid.
  double grain_strength(std::int64_t gid, double d) const {
    if (!(weibull_modulus > 0.0)) return strength;
    const double u = unit_open(splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(gid))));
    // -ln U >= 0; U = 1 (a 2^-53 chance) gives a grain that never crushes.
    return strength * std::pow(d / reference_diameter, -3.0 / weibull_modulus) *
           std::pow(-std::log(u), 1.0 / weibull_modulus);
  }
};

}  // namespace kerf
