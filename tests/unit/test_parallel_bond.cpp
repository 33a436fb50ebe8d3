// Parallel bond law alone (include/kerf/contact/parallel_bond.hpp): a single bond under
// pure tension, shear, bending and twist carries the beam-theory force or moment of its
// cross-section and breaks, in the right mode, at the step its rim stress reaches the
// strength; turning the pair turns its shear force and bending moment with it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kerf/contact/parallel_bond.hpp"

namespace kerf {
namespace {

ParallelBondParams rock_bond() {
  ParallelBondParams p;
  p.radius = 0.5e-3;
  p.normal_stiffness = 4.0e13;  // Ebar_c 40 GPa over a 1 mm gap
  p.shear_stiffness = 1.6e13;   // kn/ks = 2.5
  p.tensile_strength = 20.0e6;
  p.shear_strength = 30.0e6;
  return p;
}

struct Loading {
  Vec3 du = Vec3::Zero(), dtheta = Vec3::Zero();
};

/// Applies the same increment until the bond breaks; returns the step it broke at and
/// the load just before (the state of the step that broke is what the bond carried).
struct Outcome {
  int step = 0;
  BondFailure mode = BondFailure::None;
  ParallelBondState last;
};
Outcome load_to_failure(const ParallelBondParams& p, const Loading& l, int max_steps) {
  ParallelBondState s;
  s.normal = Vec3::UnitZ();
  Outcome out;
  for (int k = 1; k <= max_steps; ++k) {
    const BondFailure f = update_parallel_bond(p, Vec3::UnitZ(), l.du, l.dtheta, s);
    if (f != BondFailure::None) {
      out.step = k;
      out.mode = f;
      out.last = s;
      return out;
    }
  }
  return out;
}

constexpr int kSteps = 2000;  // increments to failure: the load is resolved to 0.05%

TEST(ParallelBond, PureTensionCarriesKnAUAndBreaksAtSigmaCArea) {
  const ParallelBondParams p = rock_bond();
  const double failure_load = p.tensile_strength * std::numbers::pi * p.radius * p.radius;
  const double du = failure_load / (p.normal_stiffness * p.area()) / kSteps;
  ParallelBondState s;
  update_parallel_bond(p, Vec3::UnitZ(), Vec3(0, 0, 100 * du), Vec3::Zero(), s);
  EXPECT_NEAR(s.normal_force, p.normal_stiffness * p.area() * 100 * du, 1e-12 * failure_load);
  const Outcome o = load_to_failure(p, Loading{Vec3(0, 0, du), Vec3::Zero()}, 2 * kSteps);
  EXPECT_EQ(o.mode, BondFailure::Tension);
  EXPECT_NEAR(o.step, kSteps, 1);
  EXPECT_NEAR(o.last.normal_force / failure_load, 1.0, 1e-3);
}

TEST(ParallelBond, PureShearCarriesKsAUAndBreaksAtTauCArea) {
  const ParallelBondParams p = rock_bond();
  const double failure_load = p.shear_strength * std::numbers::pi * p.radius * p.radius;
  const double du = failure_load / (p.shear_stiffness * p.area()) / kSteps;
  const Outcome o = load_to_failure(p, Loading{Vec3(du, 0, 0), Vec3::Zero()}, 2 * kSteps);
  EXPECT_EQ(o.mode, BondFailure::Shear);
  EXPECT_NEAR(o.step, kSteps, 1);
  EXPECT_NEAR(o.last.shear_force.norm() / failure_load, 1.0, 1e-3);
  EXPECT_LT(o.last.shear_force[0], 0.0);  // resists the motion
  EXPECT_EQ(o.last.normal_force, 0.0);
}

TEST(ParallelBond, PureBendingBreaksInTensionAtSigmaCPiR3Over4) {
  const ParallelBondParams p = rock_bond();
  const double failure_moment = p.tensile_strength * std::numbers::pi * std::pow(p.radius, 3) / 4.0;
  const double dth = failure_moment / (p.normal_stiffness * p.inertia()) / kSteps;
  const Outcome o = load_to_failure(p, Loading{Vec3::Zero(), Vec3(0, dth, 0)}, 2 * kSteps);
  EXPECT_EQ(o.mode, BondFailure::Tension);
  EXPECT_NEAR(o.step, kSteps, 1);
  EXPECT_NEAR(o.last.bend_moment.norm() / failure_moment, 1.0, 1e-3);
  EXPECT_EQ(o.last.twist_moment, 0.0);
}

TEST(ParallelBond, PureTwistBreaksInShearAtTauCPiR3Over2) {
  const ParallelBondParams p = rock_bond();
  const double failure_moment = p.shear_strength * std::numbers::pi * std::pow(p.radius, 3) / 2.0;
  const double dth = failure_moment / (p.shear_stiffness * p.polar()) / kSteps;
  const Outcome o = load_to_failure(p, Loading{Vec3::Zero(), Vec3(0, 0, dth)}, 2 * kSteps);
  EXPECT_EQ(o.mode, BondFailure::Shear);
  EXPECT_NEAR(o.step, kSteps, 1);
  EXPECT_NEAR(std::abs(o.last.twist_moment) / failure_moment, 1.0, 1e-3);
  EXPECT_EQ(o.last.bend_moment.norm(), 0.0);
}

TEST(ParallelBond, CompressionDoesNotBreakIt) {
  const ParallelBondParams p = rock_bond();
  const double du = p.tensile_strength / p.normal_stiffness / kSteps;
  const Outcome o = load_to_failure(p, Loading{Vec3(0, 0, -du), Vec3::Zero()}, 10 * kSteps);
  EXPECT_EQ(o.mode, BondFailure::None);
}

TEST(ParallelBond, TurningThePairTurnsShearAndBending) {
  const ParallelBondParams p = rock_bond();
  ParallelBondState s;
  update_parallel_bond(p, Vec3::UnitZ(), Vec3(1e-9, 0, 0), Vec3(0, 1e-7, 0), s);
  const double fs = s.shear_force.norm(), mb = s.bend_moment.norm();
  // A rigid turn of the pair by 30 degrees about y, in 30 steps, with no relative motion.
  Vec3 n = Vec3::UnitZ();
  for (int k = 1; k <= 30; ++k) {
    const double a = k * std::numbers::pi / 180.0;
    n = Vec3(std::sin(a), 0.0, std::cos(a));
    update_parallel_bond(p, n, Vec3::Zero(), Vec3::Zero(), s);
  }
  EXPECT_NEAR(s.shear_force.norm(), fs, 1e-12 * fs);
  EXPECT_NEAR(s.bend_moment.norm(), mb, 1e-12 * mb);
  EXPECT_NEAR(s.shear_force.dot(n), 0.0, 1e-12 * fs);
  EXPECT_NEAR(s.bend_moment.dot(n), 0.0, 1e-12 * mb);
  // The shear force turned with the pair: it was along -x, it is now along -(cos, 0, -sin).
  const double a = 30.0 * std::numbers::pi / 180.0;
  EXPECT_NEAR(s.shear_force.normalized().dot(Vec3(-std::cos(a), 0.0, std::sin(a))), 1.0, 1e-12);
}

// Mohr-Coulomb shear limit: a bond held in compression F0 breaks in shear only at
// |F_s| = tau_c A + F0 tan(phi), against tau_c A without friction.
TEST(ParallelBond, CompressionRaisesTheShearStrengthByTanPhi) {
  ParallelBondParams p = rock_bond();
  p.friction_tangent = std::tan(30.0 * std::numbers::pi / 180.0);
  const double area = p.area();
  const double f0 = 0.5 * p.tensile_strength * area;              // compression, below any crushing limit
  const double ds = 1e-4 * p.shear_strength / p.shear_stiffness;  // shear increment per step
  auto shear_at_break = [&](double tan_phi) {
    ParallelBondParams q = p;
    q.friction_tangent = tan_phi;
    ParallelBondState s;
    update_parallel_bond(q, Vec3::UnitZ(), Vec3(0, 0, -f0 / (q.normal_stiffness * area)), Vec3::Zero(), s);
    double last = 0.0;
    for (int k = 0; k < 100000; ++k) {
      last = s.shear_force.norm();
      if (update_parallel_bond(q, Vec3::UnitZ(), Vec3(ds, 0, 0), Vec3::Zero(), s) != BondFailure::None) {
        EXPECT_EQ(s.failure, BondFailure::Shear);
        return last;
      }
    }
    return -1.0;
  };
  const double step = p.shear_stiffness * area * ds;
  EXPECT_NEAR(shear_at_break(0.0), p.shear_strength * area, step);
  EXPECT_NEAR(shear_at_break(p.friction_tangent), p.shear_strength * area + f0 * p.friction_tangent, step);
}

TEST(ParallelBond, BrokenBondStaysBroken) {
  const ParallelBondParams p = rock_bond();
  ParallelBondState s;
  const double du = 2.0 * p.tensile_strength / p.normal_stiffness;  // far past the strength
  EXPECT_EQ(update_parallel_bond(p, Vec3::UnitZ(), Vec3(0, 0, du), Vec3::Zero(), s), BondFailure::Tension);
  EXPECT_EQ(update_parallel_bond(p, Vec3::UnitZ(), Vec3(0, 0, du), Vec3::Zero(), s), BondFailure::None);
  EXPECT_EQ(s.failure, BondFailure::Tension);
}

}  // namespace
}  // namespace kerf
