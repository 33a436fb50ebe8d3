// Rolling resistance through the full step loop: a sphere rolling on a plane wall stops
// where the Ai et al. model says (deceleration (5/7) mu_r g), and a small slumped heap of
// spheres stands steeper with rolling resistance than without (doc/physics.md "Rolling
// resistance"; doc/verification.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "scene.hpp"

namespace kerf::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

struct RollCase {
  std::string model;
  double dt_fraction;
};

// VALIDATION.md case 6: a sphere set rolling without slip at 1 m/s on a plane floor,
// mu_r 0.05, decelerates at (5/7) mu_r g once the rolling torque is fully mobilised
// (after a rotation of mu_r R* F_n / k_r, about 4e-3 rad here) and stops after
// v0^2 / (2 (5/7) mu_r g) = 1.43 m.
void roll_and_stop(const RollCase& c) {
  const double R = 5e-3, rho = 2650, E = 5e7, nu = 0.3, mu_r = 0.05, v0 = 1.0, kn = 1e4;
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.05, -0.05, -0.01], hi: [1.6, 0.05, 0.05]}\n"
    << "gravity: [0, 0, " << -kG << "]\n"
    << "time: {steps: 1, dt_fraction: " << c.dt_fraction << "}\n"
    << "contact: {model: " << c.model << "}\n"
    << "materials:\n  sand: {density: " << rho << ", youngs_modulus: " << E << ", poisson_ratio: " << nu
    << ", restitution: 0.5, friction: 0.5, normal_stiffness: " << kn << ", rolling_friction: " << mu_r
    << "}\n"
    << "  steel: {density: 7800, youngs_modulus: " << E << ", poisson_ratio: " << nu
    << ", restitution: 0.5, friction: 0.5, normal_stiffness: " << kn << "}\n"
    << "particles: {material: sand}\n"
    << "walls:\n  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: steel}\n"
    << "output: {progress_seconds: 0}\n";
  // Start at the static overlap, so that the sphere does not bounce.
  const double m = rho * 4.0 / 3.0 * kPi * R * R * R;
  const double e_star = 1.0 / (2.0 * (1.0 - nu * nu) / E);
  const double overlap =
      c.model == "linear" ? m * kG / kn : std::pow(m * kG / (4.0 / 3.0 * e_star * std::sqrt(R)), 2.0 / 3.0);
  Scene scene(d.str(), {{Vec3(0, 0, R - overlap), R, Vec3(v0, 0, 0), Vec3(0, v0 / R, 0)}});
  auto& p = scene.sim().particles;
  ASSERT_EQ(scene.sim().contact_history, 6) << "rolling history carried";
  const double a = 5.0 / 7.0 * mu_r * kG;
  const double t_stop = v0 / a, d_ref = v0 * v0 / (2.0 * a);
  double stop = -1.0, t1 = -1.0, v1 = 0.0, t2 = -1.0, v2 = 0.0;
  while (scene.sim().time < 1.5 * t_stop) {
    scene.run(1);
    if (t1 < 0.0 && scene.sim().time >= 0.25 * t_stop) {
      t1 = scene.sim().time;
      v1 = p.v[0].x();
    }
    if (t2 < 0.0 && scene.sim().time >= 0.75 * t_stop) {
      t2 = scene.sim().time;
      v2 = p.v[0].x();
    }
    if (p.v[0].x() <= 0.0) {
      stop = p.x[0].x();
      break;
    }
  }
  ASSERT_GT(stop, 0.0) << "did not stop within 1.5 t_stop";
  const double decel = (v1 - v2) / (t2 - t1);
  std::printf(
      "[ rolling %s ] deceleration %.6g m/s^2, expected %.6g (error %.3g%%); stopping distance %.6g m, "
      "expected %.6g m (error %.3g%%)\n",
      c.model.c_str(), decel, a, 100.0 * (decel / a - 1.0), stop, d_ref, 100.0 * (stop / d_ref - 1.0));
  EXPECT_NEAR(decel, a, 0.01 * a);
  EXPECT_NEAR(stop, d_ref, 0.02 * d_ref);
  // It stays stopped: only the elastic rocking of the rolling spring is left.
  scene.run(static_cast<std::int64_t>(0.2 * t_stop / scene.dt()));
  EXPECT_LT(p.v[0].norm(), 0.01 * v0);
  EXPECT_NEAR(p.x[0].x(), d_ref, 0.02 * d_ref);
}

TEST(RollingResistance, HertzSphereOnPlaneStopsAtPredictedDistance) { roll_and_stop({"hertz_mindlin", 0.2}); }
TEST(RollingResistance, LinearSphereOnPlaneStopsAtPredictedDistance) { roll_and_stop({"linear", 0.1}); }

/// Angle of repose [deg] of the settled slope: a least-squares line through its top
/// surface (highest sphere top per 2 mm column, against the distance from the wall at
/// x = 0), on the flank between 20% and 80% of the height at the wall.
double repose_angle(const ParticleStore& p) {
  const double bin = 2e-3;
  std::map<int, double> top;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const int k = static_cast<int>(std::floor(p.x[i].x() / bin));
    top[k] = std::max(top[k], p.x[i].z() + p.radius[i]);
  }
  double h = 0.0;
  for (const auto& [k, z] : top) h = std::max(h, z);
  double sx = 0, sz = 0, sxx = 0, sxz = 0, n = 0;
  for (const auto& [k, z] : top) {
    if (z < 0.2 * h || z > 0.8 * h) continue;
    const double x = (k + 0.5) * bin;
    sx += x;
    sz += z;
    sxx += x * x;
    sxz += x * z;
    n += 1;
  }
  const double slope = (n * sxz - sx * sz) / (n * sxx - sx * sx);
  return std::atan(-slope) * 180.0 / kPi;
}

/// Dam break: a block of NX x 4 x NZ spheres (periodic across its 4-sphere depth) against
/// a wall at x = 0 on a rough floor, open on the other side, slumps into a slope.
double heap_angle(double mu_r) {
  const double s = 2.2e-3;  // lattice spacing, above the largest diameter
  const int nx = 12, nz = 12;
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.005, 0, -0.005], hi: [0.12, " << 4 * s
    << ", 0.05], periodic: [false, true, false]}\n"
    << "gravity: [0, 0, -9.81]\n"
    << "time: {steps: 1}\n"
    << "contact: {model: hertz_mindlin}\n"
    << "materials:\n  sand: {density: 2650, youngs_modulus: 5.0e6, poisson_ratio: 0.3, restitution: 0.3, "
    << "friction: 0.5, rolling_friction: " << mu_r << "}\n"
    << "particles: {material: sand}\n"
    << "walls:\n  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: sand}\n"
    << "  - {type: plane, name: back, point: [0, 0, 0], normal: [1, 0, 0], material: sand}\n"
    << "output: {progress_seconds: 0}\n";
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Sphere> spheres;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < nx; ++i) {
        const double r = 0.9e-3 + 0.15e-3 * u(rng);
        spheres.push_back({Vec3((i + 0.55) * s + 1e-4 * u(rng), (j + 0.5) * s, 1.2e-3 + k * s), r});
      }
  Scene scene(d.str(), spheres);
  scene.run(static_cast<std::int64_t>(0.6 / scene.dt()));
  return repose_angle(scene.sim().particles);
}

// 576 spheres, 0.6 s: about 3 s for both runs. Without rolling resistance round spheres
// keep rolling on the floor and the block spreads almost flat (measured 6 deg); with
// mu_r = 0.3 a slope stands (measured 22.6 deg).
TEST(RollingResistance, SlumpedHeapStandsSteeperWithRollingResistance) {
  const double plain = heap_angle(0.0), rolling = heap_angle(0.3);
  std::printf("[ heap ] angle of repose %.1f deg without, %.1f deg with mu_r = 0.3\n", plain, rolling);
  EXPECT_GT(rolling, plain + 10.0);
  EXPECT_GT(rolling, 15.0);
}

}  // namespace
}  // namespace kerf::test
