// Impacts against analytical and independently integrated references
// (../shared/VALIDATION.md cases 1-4; doc/verification.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "kerf/contact/pair_coeffs.hpp"
#include "scene.hpp"

namespace kerf::test {
namespace {

constexpr double kPi = std::numbers::pi;

std::string deck(double density, double E, double nu, double e, double mu, const std::string& extra = "",
                 const std::string& model = "hertz_mindlin", double kn = 0.0) {
  std::ostringstream s;
  s.precision(17);
  s << "domain: {lo: [-0.1, -0.1, -0.1], hi: [0.1, 0.1, 0.1]}\n"
    << "gravity: [0, 0, 0]\n"
    << "time: {steps: 1}\n"
    << "contact: {model: " << model << "}\n"
    << "materials:\n  m: {density: " << density << ", youngs_modulus: " << E << ", poisson_ratio: " << nu
    << ", restitution: " << e << ", friction: " << mu << ", normal_stiffness: " << kn << "}\n"
    << "particles: {material: m}\n"
    << "output: {progress_seconds: 0}\n"
    << extra;
  return s.str();
}

// Case 1 (Chung & Ooi 2011, test 1): two glass spheres head-on, no damping or friction.
TEST(HertzImpact, SphereSphereMatchesHertzTheory) {
  const double E = 4.8e10, nu = 0.2, rho = 2800, R = 0.01, v = 10.0;
  const std::vector<Sphere> spheres = {{Vec3(-R - 1e-5, 0, 0), R, Vec3(v, 0, 0)},
                                       {Vec3(R + 1e-5, 0, 0), R, Vec3(-v, 0, 0)}};
  Scene scene(deck(rho, E, nu, 1.0, 0.0), spheres, {"time.dt_fraction=0.01"});
  auto& p = scene.sim().particles;
  double max_overlap = 0.0, max_force = 0.0, t_first = -1.0, t_last = -1.0, prev_overlap = -1.0;
  for (int k = 0; k < 2000; ++k) {
    scene.run(1);
    const double t = scene.sim().time;
    const double overlap = 2.0 * R - (p.x[0] - p.x[1]).norm();
    max_overlap = std::max(max_overlap, overlap);
    max_force = std::max(max_force, p.f[0].norm());
    // Contact start and end by linear interpolation of the overlap's zero crossings.
    if (prev_overlap <= 0.0 && overlap > 0.0) t_first = t - scene.dt() * overlap / (overlap - prev_overlap);
    if (prev_overlap > 0.0 && overlap <= 0.0) t_last = t - scene.dt() * overlap / (overlap - prev_overlap);
    prev_overlap = overlap;
  }
  ASSERT_GT(t_first, 0.0);
  ASSERT_GT(t_last, t_first);
  const double m = rho * 4.0 / 3.0 * kPi * R * R * R;
  const double m_eff = m / 2, r_eff = R / 2, e_star = E / (2 * (1 - nu * nu)), v_rel = 2 * v;
  const double overlap_ref = std::pow(15 * m_eff * v_rel * v_rel / (16 * e_star * std::sqrt(r_eff)), 0.4);
  const double force_ref = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(overlap_ref, 1.5);
  const double duration_ref = 2.868 * std::pow(m_eff * m_eff / (r_eff * e_star * e_star * v_rel), 0.2);
  // The published values of the benchmark, as a check of the formulas themselves.
  EXPECT_NEAR(overlap_ref, 2.741e-4, 0.01 * 2.741e-4);
  EXPECT_NEAR(force_ref, 10.70e3, 0.01 * 10.70e3);
  EXPECT_NEAR(duration_ref, 40.3e-6, 0.01 * 40.3e-6);
  EXPECT_NEAR(max_overlap, overlap_ref, 0.01 * overlap_ref);
  EXPECT_NEAR(max_force, force_ref, 0.01 * force_ref);
  EXPECT_NEAR(t_last - t_first, duration_ref, 0.01 * duration_ref);
  const double e = (p.v[1].x() - p.v[0].x()) / v_rel;
  EXPECT_NEAR(e, 1.0, 1e-4);
}

// Independent reference for the damped Hertz law against a rigid wall: RK4 on
// m x'' = -(4/3 E* sqrt(R) x^1.5 + damp sqrt(2 E* sqrt(R x) m) x'), returns v_out / v_in.
double hertz_restitution_reference(double m, double R, double e_star, double damp, double v_in) {
  auto accel = [&](double x, double xd) {
    if (x <= 0.0) return 0.0;
    const double k = 2.0 * e_star * std::sqrt(R * x);
    return -(4.0 / 3.0 * e_star * std::sqrt(R) * std::pow(x, 1.5) + damp * std::sqrt(k * m) * xd) / m;
  };
  const double t_c = 2.868 * std::pow(m * m / (R * e_star * e_star * v_in), 0.2);
  const double h = t_c / 200000.0;
  double x = 0.0, xd = v_in;
  for (int k = 0; k < 4000000; ++k) {
    const double k1x = xd, k1v = accel(x, xd);
    const double k2x = xd + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, xd + 0.5 * h * k1v);
    const double k3x = xd + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, xd + 0.5 * h * k2v);
    const double k4x = xd + h * k3v, k4v = accel(x + h * k3x, xd + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    xd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (x < 0.0 && k > 10) return -xd / v_in;
  }
  return NAN;
}

// Measured restitution of a sphere dropped on a wall at speed v (no gravity).
double wall_restitution(const std::string& model, double e, double v, double kn, double dt_fraction) {
  const double R = 2.5e-3;
  const std::string walls = "walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m}\n";
  Scene scene(deck(2500, 1e8, 0.3, e, 0.0, walls, model, kn), {{Vec3(0, 0, R + 1e-6), R, Vec3(0, 0, -v)}},
              {"time.dt_fraction=" + std::to_string(dt_fraction)});
  auto& p = scene.sim().particles;
  bool touched = false;
  for (int k = 0; k < 1000000; ++k) {
    scene.run(1);
    const double gap = p.x[0].z() - R;
    if (gap < 0.0) touched = true;
    if (touched && gap > 1e-7) break;
  }
  return p.v[0].z() / v;
}

class RestitutionSweep : public ::testing::TestWithParam<double> {};

TEST_P(RestitutionSweep, HertzMatchesIntegratedLawAtBothSpeeds) {
  const double e = GetParam();
  const double R = 2.5e-3, m = 2500 * 4.0 / 3.0 * kPi * R * R * R;
  const double e_star = 1.0 / (2 * (1 - 0.09) / 1e8);
  const double damp = -2.0 * std::sqrt(5.0 / 6.0) * damping_beta(e);
  for (const double v : {3.9, 0.39}) {
    const double ref = hertz_restitution_reference(m, R, e_star, damp, v);
    const double measured = wall_restitution("hertz_mindlin", e, v, 0.0, 0.005);
    EXPECT_NEAR(measured, ref, (v > 1.0 ? 0.01 : 0.005) * ref) << "e = " << e << ", v = " << v;
  }
}

TEST_P(RestitutionSweep, LinearMatchesExactRestitution) {
  const double e = GetParam();
  for (const double v : {3.9, 0.39}) {
    // The dashpot force jumps at contact start and end, an O(dt) error of about
    // 2 zeta omega dt in e (doc/verification.md): a fine step isolates the law.
    const double measured = wall_restitution("linear", e, v, 2e5, 0.002);
    EXPECT_NEAR(measured, e, 0.005 * e) << "e = " << e << ", v = " << v;
  }
}

INSTANTIATE_TEST_SUITE_P(Targets, RestitutionSweep, ::testing::Values(0.2, 0.4, 0.6, 0.8, 1.0));

// Case 3: oblique impact in the sliding regime: tangential restitution and exit spin
// follow from Coulomb's law with the measured normal restitution.
TEST(ObliqueImpact, SlidingRegimeFollowsCoulomb) {
  const double R = 2.5e-3, mu = 0.092, speed = 3.9;
  const std::string walls = "walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: m}\n";
  for (const double angle_deg : {40.0, 50.0, 60.0, 70.0, 80.0}) {
    const double th = angle_deg * kPi / 180.0;
    const double vn = speed * std::cos(th), vt = speed * std::sin(th);
    // Stiff enough that the lever arm r - overlap/2 is within 0.2% of r.
    Scene scene(deck(2500, 1e10, 0.3, 0.98, mu, walls), {{Vec3(0, 0, R + 1e-6), R, Vec3(vt, 0, -vn)}},
                {"time.dt_fraction=0.02"});
    auto& p = scene.sim().particles;
    bool touched = false;
    for (int k = 0; k < 1000000; ++k) {
      scene.run(1);
      const double gap = p.x[0].z() - R;
      if (gap < 0.0) touched = true;
      if (touched && gap > 1e-7) break;
    }
    const double e = p.v[0].z() / vn;
    const double et_ref = 1.0 - mu * (1.0 + e) / std::tan(th);
    const double spin_ref = 2.5 * mu * (1.0 + e) * vn / R;
    EXPECT_NEAR(p.v[0].x() / vt, et_ref, 0.02 * et_ref) << angle_deg << " deg";
    // Friction at the bottom of a sphere moving +x spins it about +y.
    EXPECT_NEAR(p.omega[0].y(), spin_ref, 0.02 * spin_ref) << angle_deg << " deg";
  }
}

// Case 4: a non-rotating sphere (a sliding block) on an incline sticks below the
// friction angle and slides with a = g (sin - mu cos) above it.
double slope_acceleration(double slope_deg, double mu, double* creep) {
  const double R = 2e-3, g = 9.81, th = slope_deg * kPi / 180.0;
  std::ostringstream walls;
  walls.precision(17);
  walls << "walls:\n  - {type: plane, point: [0, 0, 0], normal: [" << -std::sin(th) << ", 0, " << std::cos(th)
        << "], material: m}\n";
  const Vec3 n(-std::sin(th), 0, std::cos(th));
  Sphere s{R * n, R, Vec3::Zero(), Vec3::Zero(), kFlagNoRotate};
  Scene scene(deck(2500, 1e8, 0.3, 0.5, mu, walls.str()), {s}, {"gravity=[0, 0, -9.81]"});
  auto& p = scene.sim().particles;
  const Vec3 down_slope(-std::cos(th), 0, -std::sin(th));
  const auto settle = static_cast<std::int64_t>(0.02 / scene.dt());
  scene.run(settle);
  const double v1 = p.v[0].dot(down_slope), x1 = p.x[0].dot(down_slope);
  const auto span = static_cast<std::int64_t>(0.02 / scene.dt());
  scene.run(span);
  const double v2 = p.v[0].dot(down_slope), x2 = p.x[0].dot(down_slope);
  if (creep) *creep = x2 - x1;
  (void)g;
  return (v2 - v1) / (static_cast<double>(span) * scene.dt());
}

TEST(Incline, SticksBelowFrictionAngleSlidesAbove) {
  const double mu = 0.5, g = 9.81;
  double creep = 0.0;
  const double a_stick = slope_acceleration(20.0, mu, &creep);
  EXPECT_NEAR(a_stick, 0.0, 1e-3 * g);
  EXPECT_LT(std::abs(creep), 1e-7);
  for (const double slope : {30.0, 40.0}) {
    const double th = slope * kPi / 180.0;
    const double ref = g * (std::sin(th) - mu * std::cos(th));
    EXPECT_NEAR(slope_acceleration(slope, mu, nullptr), ref, 0.01 * ref) << slope << " deg";
  }
}

}  // namespace
}  // namespace kerf::test
