// Bonds through the real step loop (doc/verification.md "Bonds"): two spheres with a
// prescribed relative motion carry the force or moment of the bond's cross-section,
// break at the step the rim stress reaches the strength, in the right mode, and are an
// ordinary frictional contact afterwards; bonds are made only within the gap tolerance;
// joints and strength scatter give each bond its properties.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "kerf/contact/bond_forces.hpp"
#include "kerf/contact/bond_model.hpp"
#include "scene.hpp"

namespace kerf::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kR = 1e-3;
constexpr double kModulus = 1e9, kRatio = 2.5, kTensile = 1e6, kShear = 2e6;

std::string deck(const std::string& model = "parallel", const std::string& extra = "") {
  std::ostringstream s;
  s.precision(17);
  s << "domain: {lo: [-0.01, -0.01, -0.01], hi: [0.01, 0.01, 0.01]}\n"
    << "gravity: [0, 0, 0]\n"
    << "time: {steps: 1, dt: 1.0e-7}\n"
    << "materials:\n  rock: {density: 2600, youngs_modulus: 1.0e8, poisson_ratio: 0.25, restitution: 0.5, "
       "friction: 0.5}\n"
    << "particles: {material: rock}\n"
    << "contact: {skin: 2.0e-4}\n"
    << "bonds: {model: " << model << ", gap_ratio: 0.05, modulus: " << kModulus
    << ", stiffness_ratio: " << kRatio << ", tensile_strength: " << kTensile << ", shear_strength: " << kShear
    << extra << "}\n"
    << "output: {progress_seconds: 0}\n";
  return s.str();
}

// Bond of two equal spheres of radius kR: Abar = pi R^2, kn = E / 2R.
const double kArea = kPi * kR * kR, kInertia = kPi * kR * kR * kR * kR / 4, kPolar = 2 * kInertia;
const double kKn = kModulus / (2 * kR), kKs = kKn / kRatio;

/// Two touching spheres along x, both held (kFlagFixed); the test moves sphere 0.
struct Pair {
  Scene scene;
  explicit Pair(const std::string& yaml, double gap = 0.0)
      : scene(yaml, {{Vec3(-kR - 0.5 * gap, 0, 0), kR, Vec3::Zero(), Vec3::Zero(), kFlagFixed},
                     {Vec3(kR + 0.5 * gap, 0, 0), kR, Vec3::Zero(), Vec3::Zero(), kFlagFixed}}) {}
  ParticleStore& p() { return scene.sim().particles; }
  /// One step of sphere 0 moving at v and spinning at w (sphere 1 at rest).
  void step(const Vec3& v, const Vec3& w) {
    p().v[0] = v;
    p().omega[0] = w;
    p().x[0] += scene.dt() * v;
    scene.run(1);
  }
  double bonds() const { return const_cast<Pair*>(this)->scene.sim().bonds.local_bonds; }
  const std::vector<CrackEvent>& events() { return scene.sim().bonds.events; }
};

/// An opening speed at which the strength is reached half-way through a step, so that
/// the breaking step does not hang on the rounding of a sum of increments.
double opening_speed(double strength, double dt) { return strength / (kKn * dt * 20000.5); }

/// Steps until the bond breaks; returns that step (1-based) or -1.
template <class Load>
int steps_to_break(Pair& pair, int max_steps, Load&& load) {
  for (int k = 1; k <= max_steps; ++k) {
    load(k);
    if (pair.bonds() == 0.0) return k;
  }
  return -1;
}

TEST(Bonds, TensionCarriesKnAbarTimesOpeningAndBreaksAtTheStrength) {
  Pair pair(deck());
  ASSERT_EQ(pair.scene.sim().bonds.initial, 1);
  const double dt = pair.scene.dt();
  const double u = opening_speed(kTensile, dt);  // sphere 0 moves towards -x
  pair.step(Vec3(-u, 0, 0), Vec3::Zero());
  // Force on sphere 0 pulls it back to +x: kn Abar u dt.
  EXPECT_NEAR(pair.p().f[0].x(), kKn * kArea * u * dt, 1e-9 * kKn * kArea * u * dt);
  EXPECT_NEAR(pair.p().f[1].x(), -kKn * kArea * u * dt, 1e-9 * kKn * kArea * u * dt);
  const int expected = static_cast<int>(std::ceil(kTensile / (kKn * u * dt) - 1e-9));
  const int broke =
      1 + steps_to_break(pair, 2 * expected, [&](int) { pair.step(Vec3(-u, 0, 0), Vec3::Zero()); });
  EXPECT_EQ(broke, expected);
  ASSERT_EQ(pair.events().size(), 1u);
  EXPECT_EQ(pair.events()[0].mode, BondFailure::Tension);
  EXPECT_NEAR(pair.events()[0].x.x(), -0.5 * u * dt * broke, 1e-12);  // the bond centre
  // Broken: the spheres part freely.
  pair.step(Vec3(-u, 0, 0), Vec3::Zero());
  EXPECT_EQ(pair.p().f[0].norm(), 0.0);
}

TEST(Bonds, ShearBreaksInShearAtTauCTimesArea) {
  Pair pair(deck());
  const double u = 1e-3, dt = pair.scene.dt();
  pair.step(Vec3(0, u, 0), Vec3::Zero());
  // Shear force opposes the sliding of sphere 0 (+y): -ks Abar u dt.
  EXPECT_NEAR(pair.p().f[0].y(), -kKs * kArea * u * dt, 1e-9 * kKs * kArea * u * dt);
  const int expected = static_cast<int>(std::ceil(kShear / (kKs * u * dt) - 1e-6));
  const int broke =
      1 + steps_to_break(pair, 2 * expected, [&](int) { pair.step(Vec3(0, u, 0), Vec3::Zero()); });
  // The normal turns slightly as sphere 0 slides: within one step of the straight-line count.
  EXPECT_NEAR(broke, expected, 1);
  ASSERT_EQ(pair.events().size(), 1u);
  EXPECT_EQ(pair.events()[0].mode, BondFailure::Shear);
}

// bonds.damping: a dashpot 2 zeta sqrt(m* k Abar) on the normal and the shear part of the
// relative velocity, added to the elastic load and not stored with it.
TEST(Bonds, DampingIsADashpotOnTheRelativeVelocityNotStoredWithTheLoad) {
  constexpr double kZeta = 0.2;
  Pair pair(deck("parallel", ", damping: " + std::to_string(kZeta)));
  const double dt = pair.scene.dt(), u = 1e-3;
  const double m_eff = 0.5 * 2600 * 4.0 / 3.0 * kPi * kR * kR * kR;
  const double cn = 2 * kZeta * std::sqrt(m_eff * kKn * kArea),
               cs = 2 * kZeta * std::sqrt(m_eff * kKs * kArea);
  pair.step(Vec3(-u, 0, 0), Vec3::Zero());  // opening at u: tension and the dashpot both pull back
  const double fx = kKn * kArea * u * dt + cn * u;
  EXPECT_NEAR(pair.p().f[0].x(), fx, 1e-9 * fx);
  EXPECT_NEAR(pair.p().f[1].x(), -fx, 1e-9 * fx);
  pair.step(Vec3::Zero(), Vec3::Zero());  // at rest: the elastic load alone
  EXPECT_NEAR(pair.p().f[0].x(), kKn * kArea * u * dt, 1e-9 * kKn * kArea * u * dt);
  pair.step(Vec3(0, u, 0), Vec3::Zero());  // sliding: the shear dashpot, and its torque on both
  const double fy = kKs * kArea * u * dt + cs * u;
  EXPECT_NEAR(pair.p().f[0].y(), -fy, 1e-6 * fy);
  EXPECT_NEAR(pair.p().torque[0].z(), -kR * fy, 1e-6 * kR * fy);
  EXPECT_NEAR(pair.p().torque[1].z(), -kR * fy, 1e-6 * kR * fy);
}

/// Successive peaks of the gap's oscillation of a free bonded pair set ringing along its
/// axis (a gap of 4% of r_a + r_b keeps the spheres out of contact), as a damping ratio:
/// delta = ln(peak_k / peak_k+1), zeta = delta / sqrt(4 pi^2 + delta^2).
double ring_down_ratio(double zeta) {
  const double gap = 0.04 * 2 * kR, v0 = 0.05;  // amplitude v0 / omega, 0.1 um: far inside the gap
  Scene scene(deck("parallel", ", damping: " + std::to_string(zeta)),
              {{Vec3(-kR - 0.5 * gap, 0, 0), kR, Vec3(-0.5 * v0, 0, 0), Vec3::Zero()},
               {Vec3(kR + 0.5 * gap, 0, 0), kR, Vec3(0.5 * v0, 0, 0), Vec3::Zero()}});
  EXPECT_EQ(scene.sim().bonds.initial, 1);
  const auto& p = scene.sim().particles;
  std::vector<double> peaks;
  double before = 0.0, now = 0.0;
  for (int k = 0; k < 2000 && peaks.size() < 4; ++k) {
    scene.run(1);
    const double next = (p.x[scene.index(1)] - p.x[scene.index(0)]).norm() - 2 * kR - gap;
    if (k > 1 && now > before && now >= next) peaks.push_back(now);
    before = now;
    now = next;
  }
  EXPECT_EQ(peaks.size(), 4u);
  const double delta = std::log(peaks.front() / peaks.back()) / static_cast<double>(peaks.size() - 1);
  return delta / std::sqrt(4 * kPi * kPi + delta * delta);
}

// The free pair rings down at the damping ratio asked for, within 1% (116 steps a period;
// measured 0.0501 and 0.2011), and an undamped bond does not ring down.
TEST(Bonds, DampedPairRingsDownAtTheDampingRatio) {
  EXPECT_NEAR(ring_down_ratio(0.0), 0.0, 1e-4);
  EXPECT_NEAR(ring_down_ratio(0.05), 0.05, 0.01 * 0.05);
  EXPECT_NEAR(ring_down_ratio(0.2), 0.2, 0.01 * 0.2);
}

TEST(Bonds, BendingMomentIsKnIbarThetaAndBreaksInTension) {
  Pair pair(deck());
  const double w = 1.0, dt = pair.scene.dt();  // rad/s about y
  // Spinning sphere 0 about its centre also slides its surface at the bond: hold the
  // bond centre still by moving the centre with it, v = w x (R n) with n = -x.
  const Vec3 omega(0, w, 0), v = Vec3(kR, 0, 0).cross(omega);
  pair.step(v, omega);
  EXPECT_NEAR(pair.p().torque[0].y(), -kKn * kInertia * w * dt, 1e-6 * kKn * kInertia * w * dt);
  const double theta_break = kTensile * kInertia / (kR * kKn * kInertia);  // sigma = M R / I
  const int expected = static_cast<int>(std::ceil(theta_break / (w * dt) - 1e-6));
  const int broke = 1 + steps_to_break(pair, 2 * expected, [&](int) { pair.step(v, omega); });
  // Sphere 0 orbits the bond centre, so the normal turns by theta: within 0.1%.
  EXPECT_NEAR(broke, expected, 0.001 * expected);
  ASSERT_EQ(pair.events().size(), 1u);
  EXPECT_EQ(pair.events()[0].mode, BondFailure::Tension);
}

TEST(Bonds, TwistMomentIsKsJbarThetaAndBreaksInShear) {
  Pair pair(deck());
  const double w = 1.0, dt = pair.scene.dt();  // about the normal (x)
  pair.step(Vec3::Zero(), Vec3(w, 0, 0));
  EXPECT_NEAR(pair.p().torque[0].x(), -kKs * kPolar * w * dt, 1e-9 * kKs * kPolar * w * dt);
  const double theta_break = kShear * kPolar / (kR * kKs * kPolar);
  const int expected = static_cast<int>(std::ceil(theta_break / (w * dt) - 1e-6));
  const int broke =
      1 + steps_to_break(pair, 2 * expected, [&](int) { pair.step(Vec3::Zero(), Vec3(w, 0, 0)); });
  EXPECT_EQ(broke, expected);
  ASSERT_EQ(pair.events().size(), 1u);
  EXPECT_EQ(pair.events()[0].mode, BondFailure::Shear);
}

TEST(Bonds, ContactBondCarriesNoMomentBreaksAtItsForceAndIsThenAFrictionalContact) {
  {
    // Rolling sphere 0 about the bond centre bends a parallel bond (kn Ibar theta): a
    // contact bond resists with nothing.
    Pair rolled(deck("contact"));
    const Vec3 omega(0, 1.0, 0);
    rolled.step(Vec3(kR, 0, 0).cross(omega), omega);
    EXPECT_LT(std::abs(rolled.p().torque[0].y()), 1e-9 * kKn * kInertia * rolled.scene.dt());
  }
  Pair pair(deck("contact"));
  const double dt = pair.scene.dt(), u = opening_speed(kTensile, dt);
  const int expected = static_cast<int>(std::ceil(kTensile / (kKn * u * dt) - 1e-9));
  int last_intact = 0;
  const int broke = steps_to_break(pair, 2 * expected, [&](int k) {
    pair.step(Vec3(-u, 0, 0), Vec3::Zero());
    if (pair.bonds() > 0.0) last_intact = k;
  });
  // The bond's tensile force when it broke is sigma_c Abar (a strength in force).
  EXPECT_EQ(broke, expected);
  EXPECT_EQ(last_intact, expected - 1);
  // Push back into contact: only the (repulsive) Hertz contact acts; pulling out again
  // leaves no tension.
  const int back = broke + 20;
  for (int k = 0; k < back; ++k) pair.step(Vec3(u, 0, 0), Vec3::Zero());
  ASSERT_LT(pair.p().x[1].x() - pair.p().x[0].x(), 2 * kR);
  EXPECT_LT(pair.p().f[0].x(), 0.0);  // pushed away from sphere 1
  for (int k = 0; k < 40; ++k) pair.step(Vec3(-u, 0, 0), Vec3::Zero());
  EXPECT_EQ(pair.p().f[0].norm(), 0.0);
  EXPECT_EQ(pair.bonds(), 0.0);
}

TEST(Bonds, MadeOnlyWithinTheGapTolerance) {
  {
    Pair close(deck(), 0.04 * 2 * kR);
    EXPECT_EQ(close.scene.sim().bonds.initial, 1);
  }
  Pair apart(deck(), 0.06 * 2 * kR);
  EXPECT_EQ(apart.scene.sim().bonds.initial, 0);
}

TEST(Bonds, DefaultSkinHoldsTheCoarsePairsWidestBondInAGradedBed) {
  // Two coarse spheres near the widest bondable gap among many fine ones: the mean
  // diameter's skin (0.1 of it) is a quarter of the coarse pair's bond reach.
  std::string yaml = deck();
  const std::string explicit_skin = "contact: {skin: 2.0e-4}\n";
  yaml.erase(yaml.find(explicit_skin), explicit_skin.size());
  const double coarse = 2e-3, fine = 1e-4, gap = 0.048 * 2 * coarse;
  std::vector<Sphere> spheres{
      {Vec3(-coarse - 0.5 * gap, 0, 0), coarse, Vec3::Zero(), Vec3::Zero(), kFlagFixed},
      {Vec3(coarse + 0.5 * gap, 0, 0), coarse, Vec3::Zero(), Vec3::Zero(), kFlagFixed}};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j)
      spheres.push_back(
          {Vec3(-4e-3 + 1e-3 * i, -8e-3 + 1e-3 * j, 0), fine, Vec3::Zero(), Vec3::Zero(), kFlagFixed});
  double diameter_sum = 0.0;
  for (const Sphere& sp : spheres) diameter_sum += 2 * sp.radius;
  const double mean_skin = 0.1 * diameter_sum / static_cast<double>(spheres.size());
  const double reach = 0.05 * 2 * coarse;
  ASSERT_LT(mean_skin, kBondMaxGapPerSkin * reach);

  Scene scene(yaml, spheres);
  EXPECT_NEAR(scene.sim().skin, reach / kBondMaxGapPerSkin, 1e-12);
  EXPECT_EQ(scene.sim().bonds.initial, 1);
  scene.run(10);
  EXPECT_EQ(scene.sim().bonds.local_bonds, 1.0);  // not broken as beyond the list's reach
}

TEST(Bonds, JointSetGivesCrossingBondsItsStrength) {
  // A plane x = 0 between the spheres, with a tenth of the rock's tensile strength.
  Pair pair(deck("parallel",
                 ", joints: [{normal: [1, 0, 0], origin: [0, 0, 0], spacing: 0.001, tensile_strength: 1.0e5, "
                 "shear_strength: 2.0e5}]"));
  const double dt = pair.scene.dt(), u = opening_speed(1e5, dt);
  const int expected = static_cast<int>(std::ceil(1e5 / (kKn * u * dt) - 1e-9));
  const int broke = steps_to_break(pair, 2 * expected, [&](int) { pair.step(Vec3(-u, 0, 0), Vec3::Zero()); });
  EXPECT_EQ(broke, expected);
  ASSERT_EQ(pair.events().size(), 1u);
  EXPECT_EQ(pair.events()[0].set, 1);
}

/// Sphere 0 pressed into sphere 1 by `overlap`, then orbiting it in the x-y plane at
/// `speed` (the overlap held) for `arc` of path; returns |F_t| / F_n of the contact on
/// sphere 0 at the end.
double sliding_friction_ratio(Pair& pair, double overlap, double speed, double arc) {
  const double dt = pair.scene.dt();
  const int press = 100;
  for (int k = 0; k < press; ++k) pair.step(Vec3(overlap / (press * dt), 0, 0), Vec3::Zero());
  const auto steps = static_cast<int>(arc / (speed * dt));
  for (int k = 0; k < steps; ++k) {
    const Vec3 r = pair.p().x[0] - pair.p().x[1];
    pair.step(speed * Vec3(-r.y(), r.x(), 0).normalized(), Vec3::Zero());
    // Held spheres never trigger the displacement criterion: rebuild by hand, so the
    // pair's history goes through records and back as after any rebuild.
    if (k == steps / 2) pair.scene.engine().force_rebuild();
  }
  const Vec3 n = (pair.p().x[0] - pair.p().x[1]).normalized();
  const Vec3 f = pair.p().f[0];
  const double fn = f.dot(n);
  return (f - fn * n).norm() / fn;
}

// A joint with a friction of its own: the contact across it slides at that friction
// once its bond has broken, also after list rebuilds (the pair keeps a joint mark in its
// bond slot); without the key the materials' friction (0.5) applies.
TEST(Bonds, JointFrictionGovernsTheContactAcrossTheJointAfterTheBreak) {
  const std::string joint =
      ", joints: [{normal: [1, 0, 0], origin: [0, 0, 0], spacing: 0.001, tensile_strength: 1.0e3, "
      "shear_strength: 1.0e3";
  for (const double mu : {0.1, -1.0}) {
    const std::string extra = joint + (mu >= 0 ? ", friction: " + std::to_string(mu) : std::string()) + "}]";
    Pair pair(deck("contact", extra));
    ASSERT_EQ(pair.scene.sim().bonds.initial, 1);
    const double ratio = sliding_friction_ratio(pair, 2e-5, 0.25, 3e-4);
    EXPECT_EQ(pair.bonds(), 0.0);
    ASSERT_EQ(pair.events().size(), 1u);
    EXPECT_EQ(pair.scene.sim().rebuilds, 2);  // the mark travelled through a rebuild
    EXPECT_NEAR(ratio, mu >= 0 ? mu : 0.5, 1e-9) << "joint friction " << mu;
  }
}

TEST(BondModel, StrengthScatterHasTheRequestedMeanAndDeviationAndIsReproducible) {
  BondModel m;
  m.intact.tensile_mean = 10e6;
  m.intact.tensile_sd = 2e6;
  m.intact.shear_mean = 20e6;
  m.intact.shear_sd = 1e6;
  m.seed = 7;
  double s1 = 0, s2 = 0, q1 = 0, q2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    double t = 0, s = 0;
    m.sample_strengths(0, k, k + 1, t, s);
    s1 += t;
    q1 += t * t;
    s2 += s;
    q2 += s * s;
  }
  const double mean_t = s1 / n, sd_t = std::sqrt(q1 / n - mean_t * mean_t);
  const double mean_s = s2 / n, sd_s = std::sqrt(q2 / n - mean_s * mean_s);
  // Standard errors: sd / sqrt(n) = 1.4e4 for the mean; truncation at 3 sd removes 0.3%.
  EXPECT_NEAR(mean_t, 10e6, 5e4);
  EXPECT_NEAR(sd_t, 2e6, 0.03 * 2e6);
  EXPECT_NEAR(mean_s, 20e6, 2.5e4);
  EXPECT_NEAR(sd_s, 1e6, 0.03 * 1e6);
  double a = 0, b = 0, c = 0, d = 0;
  m.sample_strengths(0, 3, 9, a, b);
  m.sample_strengths(0, 3, 9, c, d);
  EXPECT_EQ(a, c);
  EXPECT_EQ(b, d);
  m.seed = 8;
  m.sample_strengths(0, 3, 9, c, d);
  EXPECT_NE(a, c);
}

TEST(BondModel, JointPlanesAreCountedFromTheOrigin) {
  BondModel m;
  JointSet j;
  j.normal = Vec3::UnitZ();
  j.origin = Vec3::Zero();
  j.spacing = 1.0;
  j.count = 3;  // planes z = 0, 1, 2
  m.joints.push_back(j);
  EXPECT_EQ(m.set_of(Vec3(0, 0, -0.1), Vec3(0, 0, 0.1)), 1);
  EXPECT_EQ(m.set_of(Vec3(0, 0, 1.9), Vec3(0, 0, 2.1)), 1);
  EXPECT_EQ(m.set_of(Vec3(0, 0, 0.2), Vec3(0, 0, 0.8)), 0);
  EXPECT_EQ(m.set_of(Vec3(0, 0, 2.9), Vec3(0, 0, 3.1)), 0);  // no plane 3
  EXPECT_EQ(m.set_of(Vec3(0, 0, -1.1), Vec3(0, 0, -0.9)), 0);
}

}  // namespace
}  // namespace kerf::test
