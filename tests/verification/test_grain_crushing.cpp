// Grain crushing (materials.*.crushing_strength): a grain crushes when one contact's
// elastic normal force reaches sigma_c d^2, with grains and with surfaces alike; the
// smaller of two grains pressed together crushes first; a crushed grain leaves the run at
// the next step, counted with its volume, on any rank count. With a Weibull modulus the
// grains' own strengths follow McDowell and Bolton's survival law, and each grain is judged
// by its own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "kerf/contact/hertz_mindlin.hpp"
#include "kerf/geometry/grain_crushing.hpp"
#include "scene.hpp"

namespace kerf::test {
namespace {

constexpr double kE = 5e7, kNu = 0.3, kRho = 2650;

std::string deck(double g, double strength, const std::string& law = "") {
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.005, -0.005, -0.001], hi: [0.005, 0.005, 0.01]}\n"
    << "gravity: [0, 0, " << -g << "]\n"
    << "time: {steps: 1}\n"
    << "materials:\n  grain: {density: " << kRho << ", youngs_modulus: " << kE << ", poisson_ratio: " << kNu
    << ", restitution: 0.3, friction: 0.5, crushing_strength: " << strength << law << "}\n"
    << "contact: {model: hertz_mindlin}\n"
    << "particles: {material: grain}\n"
    << "output: {progress_seconds: 0}\n"
    << "walls:\n  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain}\n";
  return d.str();
}

// E* of two like bodies, E / (2 (1 - nu^2)).
double e_star() { return kE / (2.0 * (1.0 - kNu * kNu)); }
double hertz(double r_eff, double overlap) {
  return 4.0 / 3.0 * e_star() * std::sqrt(r_eff) * std::pow(overlap, 1.5);
}

std::vector<std::uint32_t> crushed_now(Scene& scene) {
  Simulation& s = scene.sim();
  std::vector<std::uint32_t> out;
  find_crushed_grains(s.particles, s.pair_list, s.pairs, s.box, s.surfaces, s.surface_lists, s.crushing,
                      &HertzMindlin::elastic_normal_force, out);
  return out;
}

// Two grains (r 1 and 1.5 mm) overlapping by 20 um, clear of the floor: the Hertz force
// F crushes the small one when sigma_c < F / d_small^2, both below F / d_big^2, neither
// above; within 1e-9 of the analytic threshold either way.
TEST(GrainCrushing, PairForceAgainstSigmaDSquared) {
  const double r1 = 1e-3, r2 = 1.5e-3, overlap = 2e-5;
  const double f = hertz(r1 * r2 / (r1 + r2), overlap);
  const double small = f / (4.0 * r1 * r1), big = f / (4.0 * r2 * r2);
  const std::vector<Sphere> two = {{Vec3(0, 0, 0.004), r1}, {Vec3(r1 + r2 - overlap, 0, 0.004), r2}};
  auto count = [&](double strength) {
    Scene scene(deck(0.0, strength), two);
    const auto out = crushed_now(scene);
    std::vector<std::int64_t> gids;
    for (const std::uint32_t i : out) gids.push_back(scene.sim().particles.gid[i]);
    return gids;
  };
  EXPECT_EQ(count(small * (1.0 + 1e-9)), std::vector<std::int64_t>{});
  EXPECT_EQ(count(small * (1.0 - 1e-9)), std::vector<std::int64_t>{0});
  EXPECT_EQ(count(big * (1.0 + 1e-9)), std::vector<std::int64_t>{0});
  EXPECT_EQ(count(big * (1.0 - 1e-9)), (std::vector<std::int64_t>{0, 1}));
}

// A grain pressed into the floor: the surface contact's Hertz force (R* = r) against
// sigma_c d^2, and a held grain never crushes.
TEST(GrainCrushing, SurfaceForceAndHeldGrains) {
  const double r = 1e-3, overlap = 1e-5;
  const double limit = hertz(r, overlap) / (4.0 * r * r);
  {
    Scene scene(deck(0.0, limit * (1.0 + 1e-9)), {{Vec3(0, 0, r - overlap), r}});
    EXPECT_TRUE(crushed_now(scene).empty());
  }
  {
    Scene scene(deck(0.0, limit * (1.0 - 1e-9)), {{Vec3(0, 0, r - overlap), r}});
    EXPECT_EQ(crushed_now(scene).size(), 1u);
  }
  {
    Sphere held{Vec3(0, 0, r - overlap), r};
    held.flags = kFlagFixed;
    Scene scene(deck(0.0, limit * 0.5), {held});
    EXPECT_TRUE(crushed_now(scene).empty());
  }
}

// Grains settling on the floor under 1000 g, local damping 0.7: with sigma_c d^2 at half
// a grain's weight each crushes as its contact loads, leaves the run and is counted with
// its volume; at three weights (above the undamped Hertz overshoot, 2.5 weights) none
// does. On one rank or two.
TEST(GrainCrushing, CrushedGrainsLeaveTheRunCounted) {
  const double r = 1e-3, g = 9810.0;
  const double weight = kRho * 4.0 / 3.0 * std::numbers::pi * r * r * r * g;
  const std::vector<Sphere> row = {{Vec3(-0.003, 0, r), r}, {Vec3(0, 0, r), r}, {Vec3(0.003, 0, r), r}};
  for (const double load : {0.5, 3.0}) {
    Scene scene(deck(g, load * weight / (4.0 * r * r)), row, {"time.local_damping=0.7"});
    scene.run(4000);
    const Simulation& s = scene.sim();
    const bool crush = load < 1.0;
    EXPECT_EQ(s.crushed, crush ? 3 : 0) << "load " << load;
    EXPECT_EQ(s.n_global, crush ? 0 : 3);
    EXPECT_EQ(s.removed, 0);
    EXPECT_NEAR(s.crushed_volume, crush ? 3.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r : 0.0, 1e-20);
    EXPECT_EQ(s.comm.sum(static_cast<std::int64_t>(s.particles.n_owned())), s.n_global);
  }
}

// Weibull strengths (m 3, d0 2 mm): of 200,000 grains of diameter d0 a fraction 1/e
// survives sigma_c, and the median is sigma_c (ln 2)^(1/m), each within 1% (the sampling
// error is 0.1%); grains of 2 d0 are weaker by 2^(-3/m) = 1/2; a grain's strength is a
// function of its gid and the seed alone, and another seed draws others.
TEST(GrainCrushing, WeibullStrengthsFollowTheSurvivalLaw) {
  const CrushingLaw law{1e8, 3.0, 2e-3, 7};
  const std::size_t n = 200000;
  std::vector<double> s(n), big(n);
  for (std::size_t k = 0; k < n; ++k) {
    s[k] = law.grain_strength(static_cast<std::int64_t>(k), 2e-3);
    big[k] = law.grain_strength(static_cast<std::int64_t>(k), 4e-3);
  }
  const auto surviving = [&](const std::vector<double>& v, double sigma) {
    return static_cast<double>(std::count_if(v.begin(), v.end(), [&](double x) { return x > sigma; })) /
           static_cast<double>(n);
  };
  EXPECT_NEAR(surviving(s, 1e8), std::exp(-1.0), 0.01 * std::exp(-1.0));
  EXPECT_NEAR(surviving(big, 0.5e8), std::exp(-1.0), 0.01 * std::exp(-1.0));
  std::vector<double> sorted = s;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2), sorted.end());
  EXPECT_NEAR(sorted[n / 2], 1e8 * std::cbrt(std::log(2.0)), 0.01e8);
  for (std::size_t k = 0; k < 100; ++k) EXPECT_NEAR(big[k], 0.5 * s[k], 1e-12 * s[k]);
  EXPECT_EQ(law.grain_strength(12345, 2e-3), s[12345]);
  const CrushingLaw other{1e8, 3.0, 2e-3, 8};
  EXPECT_NE(other.grain_strength(12345, 2e-3), s[12345]);
  EXPECT_EQ((CrushingLaw{1e8, 0.0, 0.0, 1}.grain_strength(12345, 2e-3)), 1e8);
}

// With a Weibull modulus each grain crushes at its own sigma d^2: the pair of the first
// test, the material's sigma_c set so that the small grain's own limit lies 1e-9 above or
// below the contact's force; the large grain crushes only if its own limit is below.
TEST(GrainCrushing, WeibullGrainsCrushAtTheirOwnStrength) {
  const double r1 = 1e-3, r2 = 1.5e-3, overlap = 2e-5;
  const double f = hertz(r1 * r2 / (r1 + r2), overlap);
  const CrushingLaw unit{1.0, 4.0, 2e-3, 3};
  const double at = f / (unit.grain_strength(0, 2.0 * r1) * 4.0 * r1 * r1);
  const bool big_too = f >= at * unit.grain_strength(1, 2.0 * r2) * 4.0 * r2 * r2;
  const std::vector<Sphere> two = {{Vec3(0, 0, 0.004), r1}, {Vec3(r1 + r2 - overlap, 0, 0.004), r2}};
  for (const double side : {1.0 + 1e-9, 1.0 - 1e-9}) {
    Scene scene(deck(0.0, at * side,
                     ", crushing_weibull_modulus: 4, crushing_reference_diameter: 0.002, crushing_seed: 3"),
                two);
    std::vector<std::int64_t> gids;
    for (const std::uint32_t i : crushed_now(scene)) gids.push_back(scene.sim().particles.gid[i]);
    std::vector<std::int64_t> expect;
    if (side < 1.0) expect.push_back(0);
    if (big_too) expect.push_back(1);
    EXPECT_EQ(gids, expect) << "side " << side;
  }
}

}  // namespace
}  // namespace kerf::test
