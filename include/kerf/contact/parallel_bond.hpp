#pragma once
// Parallel bond (Potyondy & Cundall 2004; ../shared/PHYSICS.md section 2): a cemented
// disc of radius R between two grains that carries force and moment incrementally,
//   dF_n = kn A dU_n,  dF_s = -ks A dU_s,  dM_twist = -ks J dtheta_n,  dM_bend = -kn I dtheta_s,
// A = pi R^2, I = pi R^4 / 4, J = pi R^4 / 2, with kn, ks stiffnesses per area [Pa/m].
// It breaks when the peak stress at its rim reaches a strength:
//   sigma_max = F_n / A + |M_bend| R / I >= sigma_c   (tension; F_n positive in tension)
//   tau_max   = |F_s| / A + |M_twist| R / J >= tau_c - (F_n / A) tan(phi)  (shear;
//               Mohr-Coulomb: compression strengthens it, phi = 0 by default)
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
  double shear_strength = 0;    ///< tau_c [Pa]: the cohesion c of the Mohr-Coulomb limit
  double friction_tangent = 0;  ///< tan(phi) of that limit (0: tau_c alone)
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

/// Bonds in lane (structure-of-arrays) form, so the bond pass evaluates many bonds with
/// vector instructions. Every lane does exactly the operations of a one-lane batch, so a
/// bond's result never depends on its lane, its batch or its rank (as ContactBatch).
template <int W>
struct BondBatch {
  int n = 0;
  // Step input: current unit normal (b to a), increments of displacement and rotation.
  alignas(64) double nx[W], ny[W], nz[W], dux[W], duy[W], duz[W], dtx[W], dty[W], dtz[W];
  // Parameters: bond radius, kn, ks [Pa/m], strengths [Pa], 1 with moments / 0 without.
  alignas(64) double radius[W], kn[W], ks[W], sigma_c[W], tau_c[W], tan_phi[W], moments[W];
  // State, read and updated: normal of the last update, F_n, F_s, M_twist, M_bend.
  alignas(64) double onx[W], ony[W], onz[W], fn[W], fsx[W], fsy[W], fsz[W], mt[W], mbx[W], mby[W], mbz[W];
  int fail[W];  ///< result: 0 intact, 1 tension, 2 shear
};

/// One step of lanes 0..n-1. The shear force and bending moment are first turned with
/// the pair (the rotation of the old normal onto the new one), then incremented; then the
/// rim stresses are compared with the strengths. Branch-free: both outcomes are formed
/// and one selected, so the loop vectorises.
template <int W>
inline void parallel_bond_lanes(BondBatch<W>& b) {
  constexpr double kPi = std::numbers::pi;
  for (int l = 0; l < b.n; ++l) {
    const double nx = b.nx[l], ny = b.ny[l], nz = b.nz[l];
    // Rodrigues' formula with the unnormalised axis a = n_old x n (|a| = sin):
    // v' = v cos + a x v + a (a . v) / (1 + cos), no square root (turns are tiny).
    const double ax = b.ony[l] * nz - b.onz[l] * ny, ay = b.onz[l] * nx - b.onx[l] * nz,
                 az = b.onx[l] * ny - b.ony[l] * nx;
    const bool turn = ax * ax + ay * ay + az * az > 1e-28;
    const double c = b.onx[l] * nx + b.ony[l] * ny + b.onz[l] * nz, w = 1.0 / (1.0 + c);
    auto rotate = [&](double& vx, double& vy, double& vz) {
      const double ad = (ax * vx + ay * vy + az * vz) * w;
      const double rx = vx * c + (ay * vz - az * vy) + ax * ad;
      const double ry = vy * c + (az * vx - ax * vz) + ay * ad;
      const double rz = vz * c + (ax * vy - ay * vx) + az * ad;
      vx = turn ? rx : vx;
      vy = turn ? ry : vy;
      vz = turn ? rz : vz;
    };
    double fsx = b.fsx[l], fsy = b.fsy[l], fsz = b.fsz[l], mbx = b.mbx[l], mby = b.mby[l], mbz = b.mbz[l];
    rotate(fsx, fsy, fsz);
    rotate(mbx, mby, mbz);
    const double du_n = b.dux[l] * nx + b.duy[l] * ny + b.duz[l] * nz;
    const double dth_n = b.dtx[l] * nx + b.dty[l] * ny + b.dtz[l] * nz;
    const double r = b.radius[l];
    const double area = kPi * r * r, inertia = 0.25 * kPi * r * r * r * r, polar = 2.0 * inertia;
    const double kn_a = b.kn[l] * area, ks_a = b.ks[l] * area;
    const double fn = b.fn[l] + kn_a * du_n;
    fsx -= ks_a * (b.dux[l] - du_n * nx);
    fsy -= ks_a * (b.duy[l] - du_n * ny);
    fsz -= ks_a * (b.duz[l] - du_n * nz);
    const double m = b.moments[l];  // 0 or 1
    const double ks_j = m * b.ks[l] * polar, kn_i = m * b.kn[l] * inertia;
    const double mt = b.mt[l] - ks_j * dth_n;
    mbx -= kn_i * (b.dtx[l] - dth_n * nx);
    mby -= kn_i * (b.dty[l] - dth_n * ny);
    mbz -= kn_i * (b.dtz[l] - dth_n * nz);
    // sigma_max >= sigma_c and tau_max >= tau_c multiplied by A (A R / I = 4 / R,
    // A R / J = 2 / R) and squared where a norm would be taken: no root, one division.
    const double t_left = b.sigma_c[l] * area - fn;
    const bool tension =
        t_left <= 0.0 || 16.0 * (mbx * mbx + mby * mby + mbz * mbz) >= t_left * t_left * r * r;
    // (tau_c - (F_n / A) tan phi) A: F_n < 0 (compression) raises the shear strength.
    const double s_left = b.tau_c[l] * area - fn * b.tan_phi[l] - 2.0 * std::abs(mt) / r;
    const bool shear = s_left <= 0.0 || fsx * fsx + fsy * fsy + fsz * fsz >= s_left * s_left;
    b.fail[l] = tension ? 1 : (shear ? 2 : 0);
    b.onx[l] = nx;
    b.ony[l] = ny;
    b.onz[l] = nz;
    b.fn[l] = fn;
    b.fsx[l] = fsx;
    b.fsy[l] = fsy;
    b.fsz[l] = fsz;
    b.mt[l] = mt;
    b.mbx[l] = mbx;
    b.mby[l] = mby;
    b.mbz[l] = mbz;
  }
}

/// One bond through the lane code: `normal` is the current unit normal from b to a; `du`
/// the increment of the displacement of a relative to b at the bond over the step
/// (positive along the normal = opening); `dtheta` the increment of the rotation of a
/// relative to b. Returns the failure, if the bond broke in this step (a broken bond
/// carries nothing afterwards).
inline BondFailure update_parallel_bond(const ParallelBondParams& p, const Vec3& normal, const Vec3& du,
                                        const Vec3& dtheta, ParallelBondState& s) {
  if (s.failure != BondFailure::None) return BondFailure::None;
  BondBatch<1> b;
  b.n = 1;
  b.nx[0] = normal.x(), b.ny[0] = normal.y(), b.nz[0] = normal.z();
  b.dux[0] = du.x(), b.duy[0] = du.y(), b.duz[0] = du.z();
  b.dtx[0] = dtheta.x(), b.dty[0] = dtheta.y(), b.dtz[0] = dtheta.z();
  b.radius[0] = p.radius, b.kn[0] = p.normal_stiffness, b.ks[0] = p.shear_stiffness;
  b.sigma_c[0] = p.tensile_strength, b.tau_c[0] = p.shear_strength, b.moments[0] = p.moments ? 1.0 : 0.0;
  b.tan_phi[0] = p.friction_tangent;
  b.onx[0] = s.normal.x(), b.ony[0] = s.normal.y(), b.onz[0] = s.normal.z();
  b.fn[0] = s.normal_force;
  b.fsx[0] = s.shear_force.x(), b.fsy[0] = s.shear_force.y(), b.fsz[0] = s.shear_force.z();
  b.mt[0] = s.twist_moment;
  b.mbx[0] = s.bend_moment.x(), b.mby[0] = s.bend_moment.y(), b.mbz[0] = s.bend_moment.z();
  parallel_bond_lanes(b);
  s.normal = Vec3(b.onx[0], b.ony[0], b.onz[0]);
  s.normal_force = b.fn[0];
  s.shear_force = Vec3(b.fsx[0], b.fsy[0], b.fsz[0]);
  s.twist_moment = b.mt[0];
  s.bend_moment = Vec3(b.mbx[0], b.mby[0], b.mbz[0]);
  s.failure =
      b.fail[0] == 1 ? BondFailure::Tension : (b.fail[0] == 2 ? BondFailure::Shear : BondFailure::None);
  return s.failure;
}

}  // namespace kerf
