// Grain crushing (materials.*.crushing_strength): a grain crushes when one contact's
// elastic normal force reaches sigma_c d^2, with grains and with surfaces alike; the
// smaller of two grains pressed together crushes first; a crushed grain leaves the run at
// the next step, counted with its volume, on any rank count.
#include <gtest/gtest.h>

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

std::string deck(double g, double strength) {
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.005, -0.005, -0.001], hi: [0.005, 0.005, 0.01]}\n"
    << "gravity: [0, 0, " << -g << "]\n"
    << "time: {steps: 1}\n"
    << "materials:\n  grain: {density: " << kRho << ", youngs_modulus: " << kE << ", poisson_ratio: " << kNu
    << ", restitution: 0.3, friction: 0.5, crushing_strength: " << strength << "}\n"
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
  find_crushed_grains(s.particles, s.pair_list, s.pairs, s.box, s.surfaces, s.surface_lists,
                      s.crushing_strength, &HertzMindlin::elastic_normal_force, out);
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

}  // namespace
}  // namespace kerf::test
