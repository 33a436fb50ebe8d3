// The contact-step guard: dt sqrt(k_n / m*) at the deepest contacts, k_n the law's tangent
// stiffness at their overlap, against the analytic value; a Hertz contact pressed until
// it stiffens past guards.max_contact_step stops the run with a message naming it; the
// overlap guard's message names the surface bearing the load.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "kerf/core/error.hpp"
#include "kerf/core/number_text.hpp"
#include "scene.hpp"

namespace kerf::test {
namespace {

constexpr double kR = 1e-3, kE = 5e7, kNu = 0.3, kRho = 2650;

std::string deck(double g, const std::string& extra) {
  std::ostringstream d;
  d.precision(17);
  d << "domain: {lo: [-0.005, -0.005, -0.001], hi: [0.005, 0.005, 0.01]}\n"
    << "gravity: [0, 0, " << -g << "]\n"
    << "time: {steps: 1" << extra << "}\n"
    << "materials:\n  grain: {density: " << kRho << ", youngs_modulus: " << kE << ", poisson_ratio: " << kNu
    << ", restitution: 0.3, friction: 0.5}\n"
    << "contact: {model: hertz_mindlin}\n"
    << "particles: {material: grain}\n"
    << "output: {progress_seconds: 0}\n"
    << "walls:\n  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: grain}\n";
  return d.str();
}

double mass() { return kRho * 4.0 / 3.0 * M_PI * kR * kR * kR; }

// Hertz tangent stiffness 2 E* sqrt(R* delta), E* of two like bodies E / (2 (1 - nu^2)).
double hertz_k(double r_eff, double overlap) {
  return 2.0 * kE / (2.0 * (1.0 - kNu * kNu)) * std::sqrt(r_eff * overlap);
}

// Two spheres stacked on the floor under gravity: the surface contact (bottom sphere,
// its own mass) and the pair contact (reduced mass m/2, R* = r/2) each give dt
// sqrt(k_n(delta) / m*) at their own overlap.
TEST(ContactStepGuard, StepOmegaIsTheDeepestContactsOwnPeriod) {
  Scene scene(deck(9.81, ", local_damping: 0.7"),
              {{Vec3(0, 0, 0.9999 * kR), kR}, {Vec3(0, 0, 2.9997 * kR), kR}});
  scene.run(20000);
  const auto& p = scene.sim().particles;
  const std::size_t lo = scene.index(0), hi = scene.index(1);
  const double wall_overlap = kR - p.x[lo].z();
  const double pair_overlap = 2.0 * kR - (p.x[hi] - p.x[lo]).norm();
  ASSERT_GT(wall_overlap, 0.0);
  ASSERT_GT(pair_overlap, 0.0);
  const double dt = scene.dt();
  const double m = mass();
  EXPECT_NEAR(scene.engine().surface_stats().step_omega, dt * std::sqrt(hertz_k(kR, wall_overlap) / m),
              1e-9 * dt * std::sqrt(hertz_k(kR, wall_overlap) / m));
  EXPECT_NEAR(scene.engine().pair_stats().step_omega,
              dt * std::sqrt(hertz_k(0.5 * kR, pair_overlap) / (0.5 * m)),
              1e-9 * dt * std::sqrt(hertz_k(0.5 * kR, pair_overlap) / (0.5 * m)));
  // The wall carries two weights on a stiffer contact: it is the deeper one.
  EXPECT_GT(wall_overlap, pair_overlap);
}

// A sphere pressed into the floor by a huge gravity stiffens its Hertz contact: with the
// overlap guard out of the way the contact-step guard stops the run, naming the contact,
// before any position turns non-finite.
TEST(ContactStepGuard, StiffenedContactStopsTheRun) {
  const std::string extra = ", dt_fraction: 0.3";
  Scene scene(deck(2e6, extra), {{Vec3(0, 0, kR), kR}}, {"guards.max_overlap=1.0"});
  const double limit = scene.sim().guards.max_contact_step;
  EXPECT_DOUBLE_EQ(limit, 0.7);
  try {
    scene.run(100000);
    FAIL() << "the pressed contact did not stop the run";
  } catch (const GuardError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("guards.max_contact_step = 0.7"), std::string::npos) << what;
    // The contact by its particle, with the particle's radius and position, and its partner.
    std::ostringstream named;
    named.precision(4);
    named << "particle 0 (r = " << kR << " m, at (";
    EXPECT_NE(what.find(named.str()), std::string::npos) << what;
    EXPECT_NE(what.find(")) and surface 'floor'"), std::string::npos) << what;
  }
  const auto& p = scene.sim().particles;
  ASSERT_TRUE(p.x[0].allFinite());
  const double overlap = kR - p.x[0].z();
  const double step = scene.dt() * std::sqrt(hertz_k(kR, overlap) / mass());
  // Stopped on the step where it passed the limit: the previous force evaluation's value.
  EXPECT_GT(scene.engine().surface_stats().step_omega, limit);
  EXPECT_GT(step, 0.9 * limit);
}

// The overlap guard's message ends with what bears the load: the floor, with the force
// the contact pressed too deep carried at the evaluation that tripped it.
TEST(ContactStepGuard, OverlapStopNamesTheSurfaceBearingTheLoad) {
  Scene scene(deck(2e6, ", dt_fraction: 0.3"), {{Vec3(0, 0, kR), kR}});
  std::string what;
  try {
    scene.run(100000);
  } catch (const GuardError& e) {
    what = e.what();
  }
  ASSERT_NE(what.find("overlap / radius reached"), std::string::npos) << what;
  // The floor's force of the evaluation that tripped the guard (the sphere still falling in).
  const double f = scene.engine().global_step_forces()[0].norm();
  EXPECT_GT(f, 0.0);
  EXPECT_NE(what.find("; the surfaces bearing the most force then: 'floor' " + number_text(f, 4) + " N"),
            std::string::npos)
      << what;
}

// A sphere resting on the floor under a gravity that presses it to about 0.15 of its
// radius (Hertz: m g = 4/3 E* sqrt(R) delta^1.5, E* = E / (2 (1 - nu^2))): past
// guards.warn_overlap (0.1), below guards.max_overlap (0.3). The run goes on; kerf warns
// once, naming the contact and the surface bearing the load, and keeps the run's deepest.
TEST(ContactStepGuard, OverlapPastTheWarningIsSaidOnceAndTheRunGoesOn) {
  const double e_star = kE / (2.0 * (1.0 - kNu * kNu));
  const double g = 4.0 / 3.0 * e_star * std::sqrt(kR) * std::pow(0.15 * kR, 1.5) / mass();
  Scene scene(deck(g, ", local_damping: 0.7"), {{Vec3(0, 0, kR), kR}});
  EXPECT_DOUBLE_EQ(scene.sim().guards.warn_overlap, 0.1);
  EXPECT_DOUBLE_EQ(scene.sim().guards.max_overlap, 0.3);
  ASSERT_NO_THROW(scene.run(20000));
  const auto& rec = scene.engine().overlap_record();
  ASSERT_GT(rec.warned_step, 0);
  EXPECT_GT(rec.warned_value, 0.1);
  EXPECT_LT(rec.warned_value, 0.3);
  EXPECT_NE(rec.warning.find("guards.warn_overlap = 0.1"), std::string::npos) << rec.warning;
  std::ostringstream named;
  named.precision(4);
  named << "particle 0 (r = " << kR << " m, at (";
  EXPECT_NE(rec.warning.find(named.str()), std::string::npos) << rec.warning;
  EXPECT_NE(rec.warning.find(")) and surface 'floor'"), std::string::npos) << rec.warning;
  EXPECT_NE(rec.warning.find("the surfaces bearing the most force then: 'floor'"), std::string::npos)
      << rec.warning;
  // At rest the overlap is the static Hertz one; the peak is the first, damped overshoot.
  const double rest = (kR - scene.sim().particles.x[0].z()) / kR;
  EXPECT_NEAR(rest, 0.15, 0.005);
  EXPECT_GE(rec.peak, rec.warned_value);
  EXPECT_GE(rec.peak, rest);
  EXPECT_LT(rec.peak, 0.3);
  EXPECT_GE(rec.peak_step, rec.warned_step);
}

// A warning limit above the stop is refused before any compute, naming both keys.
TEST(ContactStepGuard, WarningAboveTheStopIsRefused) {
  try {
    Scene scene(deck(9.81, ""), {{Vec3(0, 0, kR), kR}}, {"guards.warn_overlap=0.4"});
    FAIL() << "warn_overlap 0.4 above max_overlap 0.3 was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("guards.warn_overlap"), std::string::npos) << what;
    EXPECT_NE(what.find("guards.max_overlap = 0.3"), std::string::npos) << what;
  }
}

// The same press with the guard raised to its upper bound runs on past that step: it is
// the guard, not something else, that stopped the run above.
TEST(ContactStepGuard, RaisedLimitLetsThePressRunOn) {
  Scene scene(deck(2e6, ", dt_fraction: 0.3"), {{Vec3(0, 0, kR), kR}},
              {"guards.max_overlap=1.0", "guards.max_contact_step=2.0"});
  Scene guarded(deck(2e6, ", dt_fraction: 0.3"), {{Vec3(0, 0, kR), kR}}, {"guards.max_overlap=1.0"});
  std::int64_t stopped = -1;
  try {
    guarded.run(100000);
  } catch (const GuardError&) {
    stopped = guarded.sim().step;
  }
  ASSERT_GT(stopped, 0);
  EXPECT_NO_THROW(scene.run(stopped + 5));
}

}  // namespace
}  // namespace kerf::test
