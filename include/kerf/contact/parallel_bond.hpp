#pragma once
// Parallel bond (Potyondy & Cundall 2004; ../shared/PHYSICS.md section 2): a cemented
// disc of radius R between two grains that carries force and moment incrementally,
//   dF_n = kn A dU_n,  dF_s = -ks A dU_s,  dM_twist = -ks J dtheta_n,  dM_bend = -kn I dtheta_s,
// A = pi R^2, I = pi R^4 / 4, J = pi R^4 / 2, with kn, ks stiffnesses per area [Pa/m].
// It breaks when the peak stress at its rim reaches a strength:
//   sigma_max = F_n / A + |M_bend| R / I >= sigma_c   (tension; F_n positive in tension)
//   tau_max   = |F_s| / A + |M_twist| R / J >= tau_c  (shear)
// so the single-bond failure loads are sigma_c pi R^2 (tension), tau_c pi R^2 (shear),
// sigma_c pi R^3 / 4 (bending) and tau_c pi R^3 / 2 (twist). A pure function of the
// increment of relative motion: it knows nothing of particles, lists or ranks.
#include <cmath>
#include <numbers>

#include "kerf/core/vec3.hpp"

namespace kerf {

struct ParallelBondParams {
  double radius = 0.0;          ///< bond radius R = lambda min(r_a, r_b) [m]
  double normal_stiffness = 0;  ///< kn per unit area [Pa/m]
  double shear_stiffness = 0;   ///< ks per unit area [Pa/m]
  double tensile_strength = 0;  ///< sigma_c [Pa]
  double shear_strength = 0;    ///< tau_c [Pa]
  /// false: a contact bond (force only): no twist or bending moment, and it breaks on
  /// F_n >= sigma_c A or |F_s| >= tau_c A.
  bool moments = true;

  double area() const { return std::numbers::pi * radius * radius; }
  double inertia() const { return 0.25 * std::numbers::pi * radius * radius * radius * radius; }
  double polar() const { return 2.0 * inertia(); }
};

enum class BondFailure { None, Tension, Shear };

/// What a bond carries; created at zero load with the pair's normal.
struct ParallelBondState {
  Vec3 normal = Vec3::UnitZ();  ///< unit normal from b to a at the last update
  double normal_force = 0.0;    ///< F_n, positive in tension [N]
  Vec3 shear_force = Vec3::Zero();
  double twist_moment = 0.0;  ///< about the normal [N m]
  Vec3 bend_moment = Vec3::Zero();
  BondFailure failure = BondFailure::None;
};

/// Peak tensile and shear stress at the bond's rim.
inline double bond_tensile_stress(const ParallelBondParams& p, const ParallelBondState& s) {
  return s.normal_force / p.area() + s.bend_moment.norm() * p.radius / p.inertia();
}
inline double bond_shear_stress(const ParallelBondParams& p, const ParallelBondState& s) {
  return s.shear_force.norm() / p.area() + std::abs(s.twist_moment) * p.radius / p.polar();
}

/// One step: `normal` is the current unit normal from b to a; `du` the increment of the
/// displacement of a relative to b at the bond over the step (positive along the normal
/// = opening); `dtheta` the increment of the rotation of a relative to b. The shear
/// force and bending moment are first turned with the pair (the rotation that takes the
/// old normal to the new one), then incremented. Returns the failure, if the bond broke
/// in this step (a broken bond carries nothing afterwards).
inline BondFailure update_parallel_bond(const ParallelBondParams& p, const Vec3& normal, const Vec3& du,
                                        const Vec3& dtheta, ParallelBondState& s) {
  if (s.failure != BondFailure::None) return BondFailure::None;
  // Turn the tangential vectors with the pair: rotation of s.normal onto normal.
  const Vec3 axis = s.normal.cross(normal);
  const double sin_a = axis.norm(), cos_a = s.normal.dot(normal);
  if (sin_a > 1e-14) {
    const Vec3 k = axis / sin_a;
    auto turn = [&](const Vec3& v) {
      return Vec3(v * cos_a + k.cross(v) * sin_a + k * (k.dot(v)) * (1.0 - cos_a));
    };
    s.shear_force = turn(s.shear_force);
    s.bend_moment = turn(s.bend_moment);
  }
  s.normal = normal;
  const double du_n = du.dot(normal), dth_n = dtheta.dot(normal);
  const Vec3 du_s = du - du_n * normal, dth_s = dtheta - dth_n * normal;
  s.normal_force += p.normal_stiffness * p.area() * du_n;
  s.shear_force -= p.shear_stiffness * p.area() * du_s;
  if (p.moments) {
    s.twist_moment -= p.shear_stiffness * p.polar() * dth_n;
    s.bend_moment -= p.normal_stiffness * p.inertia() * dth_s;
  }
  if (bond_tensile_stress(p, s) >= p.tensile_strength)
    s.failure = BondFailure::Tension;
  else if (bond_shear_stress(p, s) >= p.shear_strength)
    s.failure = BondFailure::Shear;
  return s.failure;
}

}  // namespace kerf
