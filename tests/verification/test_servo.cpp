// Servo walls through the full step loop (doc/physics.md "Servo walls"): a wall held at a
// stress on a column of spheres reaches its force within 1% and the position where the
// contact law puts it (Hertz and linear), stays there, follows a moving column without
// lag, and switches to its velocity at servo.until; six servo walls round a lattice hold an isotropic stress
// on areas that follow the walls (area_from); the reading is the force the contact loop applies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "kerf/core/error.hpp"
#include "scene.hpp"

namespace kerf::test {
namespace {

constexpr double kR = 1e-3, kE = 1e9, kNu = 0.3, kKn = 2e5;

std::string materials(const std::string& model) {
  std::ostringstream d;
  d.precision(17);
  d << "contact: {model: " << model << "}\n"
    << "materials:\n  grain: {density: 2650, youngs_modulus: " << kE << ", poisson_ratio: " << kNu
    << ", restitution: 0.5, friction: 0.4, normal_stiffness: " << kKn << "}\n"
    << "particles: {material: grain}\n"
    << "output: {progress_seconds: 0}\n";
  return d.str();
}

/// Normal force of the particles on surface k along its inward normal (> 0 compressive).
double wall_force(Scene& s, std::size_t k) {
  const ServoWall* w = nullptr;
  for (const ServoWall& sw : s.sim().servos)
    if (sw.surface == k) w = &sw;
  const Vec3 n = w != nullptr ? w->normal : Vec3::UnitZ();
  return -s.sim().surfaces[k]->step_force.dot(n);
}

/// Overlap of a contact carrying force f: Hertz (3 f / (4 E* sqrt(R*)))^(2/3), linear f / k_n.
double overlap_for(const std::string& model, double f, double r_eff) {
  const double e_star = kE / (2.0 * (1.0 - kNu * kNu));
  return model == "linear" ? f / kKn : std::pow(3.0 * f / (4.0 * e_star * std::sqrt(r_eff)), 2.0 / 3.0);
}

// Five spheres in a column between a fixed floor and a servo lid at 1e5 Pa on 1e-5 m^2
// (1 N): every contact carries 1 N, so the lid sinks by the six overlaps.
void column(const std::string& model, double relaxation) {
  const double stress = 1e5, area = 1e-5, target = stress * area;
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.005, -0.005, -0.001], hi: [0.005, 0.005, 0.012]}\n"
    << "gravity: [0, 0, 0]\n"
    << "time: {steps: 1, local_damping: 0.7}\n"
    << materials(model) << "walls:\n"
    << "  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain}\n"
    << "  - {type: plane, name: lid, point: [0, 0, " << 10 * kR << "], normal: [0, 0, -1], material: grain,\n"
    << "     servo: {stress: " << stress << ", area: " << area << ", relaxation: " << relaxation
    << ", max_speed: 0.1}}\n";
  std::vector<Sphere> spheres;
  for (int k = 0; k < 5; ++k) spheres.push_back({Vec3(0, 0, (2 * k + 1) * kR), kR});
  Scene scene(d.str(), spheres);
  ASSERT_EQ(scene.sim().servos.size(), 1u);
  scene.run(10000);
  const ServoWall& w = scene.sim().servos[0];
  const double sink = 2.0 * overlap_for(model, target, kR) + 4.0 * overlap_for(model, target, 0.5 * kR);
  EXPECT_NEAR(wall_force(scene, 1), target, 1e-3 * target) << model;
  EXPECT_NEAR(w.force, target, 1e-3 * target) << "the servo's reading is the applied force";
  EXPECT_NEAR(-w.offset.z(), sink, 5e-3 * sink) << model << ": the lid stands where the law puts it";
  EXPECT_NEAR(w.offset.x(), 0.0, 1e-15);
  // Stable: it stays within 1% for another 5000 steps.
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    scene.run(1);
    worst = std::max(worst, std::abs(wall_force(scene, 1) / target - 1.0));
  }
  EXPECT_LT(worst, 0.01) << model << " relaxation " << relaxation;
}

TEST(ServoWall, ColumnHertzReachesStressAndPosition) { column("hertz_mindlin", 0.5); }
TEST(ServoWall, ColumnLinearReachesStressAndPosition) { column("linear", 0.5); }
TEST(ServoWall, ColumnStableAtFullRelaxation) { column("hertz_mindlin", 1.0); }

// A lid that must keep moving: the floor sinks at 0.02 m/s, so the lid follows at that
// speed. A proportional servo would lag by the force that drives the speed; the
// integral term (speed bias) takes it over, and the force stays within 1%.
TEST(ServoWall, FollowsAMovingColumnWithoutLag) {
  const double target = 1.0;
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.005, -0.005, -0.02], hi: [0.005, 0.005, 0.012]}\n"
    << "gravity: [0, 0, 0]\n"
    << "time: {steps: 1, local_damping: 0.7}\n"
    << materials("hertz_mindlin") << "walls:\n"
    << "  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain,\n"
    << "     velocity: [0, 0, -0.02]}\n"
    << "  - {type: plane, name: lid, point: [0, 0, " << 6 * kR << "], normal: [0, 0, -1], material: grain,\n"
    << "     servo: {stress: 1.0e5, area: 1.0e-5, max_speed: 0.1}}\n";
  Scene scene(d.str(), {{Vec3(0, 0, kR), kR}, {Vec3(0, 0, 3 * kR), kR}, {Vec3(0, 0, 5 * kR), kR}});
  scene.run(4000);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    scene.run(1);
    worst = std::max(worst, std::abs(wall_force(scene, 1) / target - 1.0));
  }
  EXPECT_LT(worst, 0.01) << "the lid holds its force while it moves";
  EXPECT_NEAR(scene.sim().servos[0].velocity.z(), -0.02, 2e-4) << "at the floor's speed";
}

// servo.until: the lid holds 1 N, then rises at 0.01 m/s from where it stood.
TEST(ServoWall, UntilHandsOverToVelocity) {
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.005, -0.005, -0.001], hi: [0.005, 0.005, 0.012]}\n"
    << "gravity: [0, 0, 0]\n"
    << "time: {steps: 1, local_damping: 0.7}\n"
    << materials("hertz_mindlin") << "walls:\n"
    << "  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain}\n"
    << "  - {type: plane, name: lid, point: [0, 0, " << 4 * kR << "], normal: [0, 0, -1], material: grain,\n"
    << "     velocity: [0, 0, 0.01], servo: {stress: 1.0e5, area: 1.0e-5, until: 0.01}}\n";
  Scene scene(d.str(), {{Vec3(0, 0, kR), kR}, {Vec3(0, 0, 3 * kR), kR}});
  const double dt = scene.dt();
  const auto until_step = static_cast<std::int64_t>(std::ceil(0.01 / dt));
  scene.run(until_step - 1);
  const double held = scene.sim().servos[0].offset.z();
  EXPECT_NEAR(wall_force(scene, 1), 1.0, 1e-3);
  scene.run(2001);
  const double risen = scene.sim().servos[0].offset.z() - held;
  EXPECT_NEAR(risen, 0.01 * 2000 * dt, 0.01 * 2 * dt) << "rises at its velocity after until";
  EXPECT_LT(wall_force(scene, 1), 0.5) << "and lets go of the column";
}

// A servo wall with nothing to hold it runs at max_speed: this lid pushes its one sphere
// out through the open bottom of the domain (the sphere is removed) and runs on; once it
// has moved farther than the domain is long the run stops with a GuardError naming it.
TEST(ServoWall, RunawayWallStopsTheRun) {
  std::ostringstream d;
  d << "domain: {lo: [-0.005, -0.005, -0.001], hi: [0.005, 0.005, 0.012]}\n"
    << "gravity: [0, 0, 0]\n"
    << "time: {steps: 1}\n"
    << materials("hertz_mindlin") << "walls:\n"
    << "  - {type: plane, name: lid, point: [0, 0, 0.01], normal: [0, 0, -1], material: grain,\n"
    << "     servo: {stress: 1.0e5, area: 1.0e-5, max_speed: 10}}\n";
  Scene scene(d.str(), {{Vec3(0, 0, kR), kR}});
  try {
    scene.run(100000);
    FAIL() << "the runaway wall did not stop the run";
  } catch (const GuardError& e) {
    EXPECT_NE(std::string(e.what()).find("servo wall 'lid' (walls[0].servo)"), std::string::npos) << e.what();
  }
}

// A 3 x 3 x 3 simple cubic lattice in six servo walls, each at 2e5 Pa on the area between
// the walls of the other two axes: every face carries 2e5 Pa times its current area.
TEST(ServoWall, SixWallsHoldIsotropicStressOnFollowingAreas) {
  const double stress = 2e5, half = 3 * kR;
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.006, -0.006, -0.006], hi: [0.006, 0.006, 0.006]}\n"
    << "gravity: [0, 0, 0]\n"
    << "time: {steps: 1, local_damping: 0.7}\n"
    << materials("hertz_mindlin") << "walls:\n";
  const char* names[3][2] = {{"x0", "x1"}, {"y0", "y1"}, {"z0", "z1"}};
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
      point[a] = side == 0 ? -half : half;
      normal[a] = side == 0 ? 1.0 : -1.0;
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      d << "  - {type: plane, name: " << names[a][side] << ", point: [" << point.x() << ", " << point.y()
        << ", " << point.z() << "], normal: [" << normal.x() << ", " << normal.y() << ", " << normal.z()
        << "], material: grain,\n     servo: {stress: " << stress << ", area_from: [" << names[b][0] << ", "
        << names[b][1] << ", " << names[c][0] << ", " << names[c][1] << "], max_speed: 0.1}}\n";
    }
  std::vector<Sphere> spheres;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) spheres.push_back({Vec3(2 * kR * i, 2 * kR * j, 2 * kR * k), kR});
  Scene scene(d.str(), spheres);
  ASSERT_EQ(scene.sim().servos.size(), 6u);
  scene.run(15000);
  const auto& sv = scene.sim().servos;
  for (std::size_t k = 0; k < 6; ++k) {
    const ServoWall& w = sv[k];
    const double area = servo_area(w, scene.sim().surfaces);
    // The gaps of the other two axes, from the walls' own positions.
    const int a = static_cast<int>(k / 2), b = (a + 1) % 3, c = (a + 2) % 3;
    auto gap = [&](int axis) { return 2 * half - sv[2 * axis].offset[axis] + sv[2 * axis + 1].offset[axis]; };
    EXPECT_NEAR(area, gap(b) * gap(c), 1e-15) << names[a][k % 2];
    EXPECT_LT(area, 36 * kR * kR) << "the walls closed in: the area follows them";
    EXPECT_NEAR(wall_force(scene, k) / area, stress, 0.01 * stress) << names[a][k % 2];
  }
}

}  // namespace
}  // namespace kerf::test
