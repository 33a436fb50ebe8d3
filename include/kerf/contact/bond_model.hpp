#pragma once
// The bonded-particle model of a run (rock; ../shared/PHYSICS.md section 2): which
// particle materials bond, the bond properties of the intact rock and of each joint set,
// and where a bond's state sits in its pair's history line.
//
// Bonds are made once, at installation, between listed pairs whose gap is at most
// gap_ratio (r_a + r_b). Each bond then lives in its pair's history, after the contact
// law's part, so it travels with the pair through list rebuilds, migration and
// checkpoints like any contact history, and is evaluated by every rank that holds the
// pair with the same operations (rank-count-independent bits). A broken bond's state is
// cleared: the pair is an ordinary frictional contact from then on.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "kerf/contact/parallel_bond.hpp"
#include "kerf/core/vec3.hpp"

namespace kerf {

enum class BondType { Parallel, Contact };

/// What the bond pass reads per bond set, derived once from its properties: lambda,
/// Ebar_c, ks/kn, 1 with moments (0 for contact bonds), tan(phi).
struct BondSetConstants {
  double lambda = 1.0, modulus = 0.0, shear_fraction = 1.0, moments = 1.0, tan_phi = 0.0;
};

/// Properties of one set of bonds (the intact rock, or the bonds crossing a joint set).
struct BondProperties {
  double radius_multiplier = 1.0;               ///< lambda: bond radius = lambda min(r_a, r_b)
  double modulus = 0.0;                         ///< Ebar_c [Pa]: kn = Ebar_c / (r_a + r_b)
  double stiffness_ratio = 1.0;                 ///< kn / ks
  double tensile_mean = 0.0, tensile_sd = 0.0;  ///< sigma_c [Pa]
  double shear_mean = 0.0, shear_sd = 0.0;      ///< tau_c [Pa]
  double friction_angle = 0.0;                  ///< phi [deg] of the shear limit tau_c - sigma tan(phi)
};

/// Parallel planes n . (x - origin) = k spacing, k = 0 .. count-1.
struct JointSet {
  std::string name;
  Vec3 normal = Vec3::UnitZ();  ///< unit
  Vec3 origin = Vec3::Zero();
  double spacing = 0.0;
  int count = 1;
  BondProperties properties;
  /// Friction coefficient of contacts across the joint, bonded or broken; < 0: the
  /// materials' (the pair then forgets the joint when its bond breaks).
  double friction = -1.0;
};

/// Offsets of the bond state inside a pair's history line (after the contact law's part).
struct BondSlot {
  /// 1: intact bond; 0: none (never made, or broken); -1 (kJointMark): broken, but the
  /// pair keeps its joint set (kSet) for the joint's friction.
  static constexpr int kState = 0;
  static constexpr int kSet = 1;                  ///< 0: intact rock; k >= 1: joint set k-1
  static constexpr int kTensile = 2, kShear = 3;  ///< this bond's sampled strengths [Pa]
  static constexpr int kNormal = 4;               ///< 3: unit normal from b to a
  static constexpr int kNormalForce = 7;          ///< F_n, positive in tension
  static constexpr int kShearForce = 8;           ///< 3
  static constexpr int kTwist = 11;
  static constexpr int kBend = 12;     ///< 3
  static constexpr int kRegions = 15;  ///< bit k: the centre was in damage region k when made
  static constexpr int kSize = 16;
  static constexpr int kMaxRegions = 52;  ///< bits a double holds exactly
  static constexpr double kIntact = 1.0, kJointMark = -1.0;
};

struct BondModel {
  bool enabled = false;
  BondType type = BondType::Parallel;
  double gap_ratio = 0.0;
  std::vector<std::uint8_t> bondable;  ///< per material id
  BondProperties intact;
  std::vector<JointSet> joints;
  std::uint64_t seed = 1;
  /// zeta: each bond's dashpot, 2 zeta sqrt(m* kn Abar) on the normal and 2 zeta
  /// sqrt(m* ks Abar) on the shear part of the relative velocity at the bond (0: none).
  double damping = 0.0;
  std::vector<BondSetConstants> constants;  ///< per set: 0 intact rock, k joint set k-1

  const BondProperties& properties(int set) const {
    return set == 0 ? intact : joints[static_cast<std::size_t>(set - 1)].properties;
  }
  /// 0, or 1 + the first joint set one of whose planes separates the two centres.
  int set_of(const Vec3& xa, const Vec3& xb) const;
  /// Strengths of the bond between gids a < b: normal deviates from a hash of (seed, a,
  /// b), so a bond gets the same strength on any rank count and in any order of making.
  /// Truncated at 3 standard deviations and floored at 1e-3 of the mean.
  void sample_strengths(int set, std::int64_t a, std::int64_t b, double& tensile, double& shear) const;
  /// The law's parameters of a bond of set `set` between radii ra, rb (strengths apart),
  /// from the derived constants, as the bond pass forms them.
  ParallelBondParams params(int set, double ra, double rb) const {
    const BondSetConstants& c = constants[static_cast<std::size_t>(set)];
    ParallelBondParams out;
    out.radius = c.lambda * std::min(ra, rb);
    out.normal_stiffness = c.modulus / (ra + rb);
    out.shear_stiffness = out.normal_stiffness * c.shear_fraction;
    out.moments = c.moments != 0.0;
    out.friction_tangent = c.tan_phi;
    return out;
  }
  /// Per set (0 intact rock, k joint set k-1): the friction of contacts across it, or -1
  /// for the materials'. Empty when no joint set has a friction of its own.
  std::vector<double> set_friction() const;
  /// Fills `constants` from the properties (after the sets and the type are known).
  void derive_constants();
  /// Largest normal stiffness kn Abar of a bond between two particles of radius r (for
  /// the critical time step).
  double max_axial_stiffness(double r) const;
};

}  // namespace kerf
