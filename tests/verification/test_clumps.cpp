// Rigid clumps: mass properties of overlapping-sphere unions against exact results, the
// rigid-body integrator (free rotation keeps the angular momentum; free fall), and a
// tetrahedral clump dropped on a floor coming to rest on a face (doc/physics.md
// "Clumps"; doc/verification.md).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <sstream>

#include "kerf/particles/clump_motion.hpp"
#include "kerf/particles/clump_shape.hpp"
#include "scene.hpp"

namespace kerf::test {
namespace {

constexpr double kPi = std::numbers::pi;

/// Composite Simpson over [a, b] with n (even) intervals.
double simpson(const std::function<double(double)>& f, double a, double b, int n = 20000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return s * h / 3.0;
}

TEST(ClumpMass, SingleSphereIsExactToQuadrature) {
  const double r = 0.7;
  const MassProperties m = union_mass_properties({{Vec3(0.1, -0.2, 0.3)}, {r}});
  const double v = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(m.volume / v, 1.0, 2e-4);
  EXPECT_NEAR((m.centroid - Vec3(0.1, -0.2, 0.3)).norm(), 0.0, 1e-6);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(m.inertia(a, a) / (0.4 * v * r * r), 1.0, 3e-4);
  EXPECT_NEAR(m.inertia(0, 1), 0.0, 1e-6);
}

// Two overlapping equal spheres on the z axis form a solid of revolution: its volume and
// moments are 1-D integrals over the union's radius profile a(z), done by Simpson here,
// independently of the column integration (and of any lens formula).
TEST(ClumpMass, DumbbellMatchesSolidOfRevolution) {
  const double r = 1.0, d = 1.2;  // centres at z = 0 and z = d
  const MassProperties m = union_mass_properties({{Vec3::Zero(), Vec3(0, 0, d)}, {r, r}});
  auto a2 = [&](double z) {
    const double s = std::max(r * r - z * z, r * r - (z - d) * (z - d));
    return std::max(s, 0.0);
  };
  const double vol = simpson([&](double z) { return kPi * a2(z); }, -r, d + r);
  const double zc = d / 2;
  const double izz = simpson([&](double z) { return 0.5 * kPi * a2(z) * a2(z); }, -r, d + r);
  const double ixx =
      simpson([&](double z) { return kPi * a2(z) * (0.25 * a2(z) + (z - zc) * (z - zc)); }, -r, d + r);
  // The lens formula as a further check of the reference: 2 V - pi (4r + d)(2r - d)^2 / 12.
  EXPECT_NEAR(vol, 2 * 4.0 / 3.0 * kPi - kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12, 1e-9);
  EXPECT_NEAR(m.volume / vol, 1.0, 3e-4);
  EXPECT_NEAR(m.centroid.z(), zc, 1e-6);
  EXPECT_NEAR(m.inertia(2, 2) / izz, 1.0, 5e-4);
  EXPECT_NEAR(m.inertia(0, 0) / ixx, 1.0, 5e-4);
  EXPECT_NEAR(m.inertia(1, 1) / ixx, 1.0, 5e-4);
}

// The regular tetrahedral clump (spacing 0.9: pairwise overlaps only, no point in three
// spheres) has volume 4 V - 6 V_lens and, by symmetry, an isotropic inertia whose trace
// is 2 x (the integral of |x - c|^2), formed from the four spheres less the six lenses.
TEST(ClumpMass, TetrahedronMatchesOverlapCorrectedAnalyticValues) {
  const double s = 0.9, r = 1.0, d = 2 * s * r;
  const SphereUnion u = tetrahedral_clump(s);
  const double rho = (u.centres[0] - Vec3::Zero()).norm();  // circumradius of the centres
  ASSERT_NEAR((u.centres[0] - u.centres[1]).norm(), d, 1e-12);
  const double v_sphere = 4.0 / 3.0 * kPi;
  const double v_lens = kPi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12;
  const double volume = 4 * v_sphere - 6 * v_lens;
  // Lens about its own centre: slices at distance t from the mid-plane have radius^2
  // r^2 - (d/2 + |t|)^2; the integral of |x - m|^2 over a slice is pi a^2 (a^2 / 2 + t^2).
  const double h = r - d / 2;
  const double lens_r2 = 2 * simpson(
                                 [&](double t) {
                                   const double a2 = std::max(0.0, r * r - (d / 2 + t) * (d / 2 + t));
                                   return kPi * a2 * (0.5 * a2 + t * t);
                                 },
                                 0.0, h);
  const double mid = (0.5 * (u.centres[0] + u.centres[1])).norm();
  const double r2 = 4 * v_sphere * (0.6 * r * r + rho * rho) - 6 * (lens_r2 + v_lens * mid * mid);
  const double i_iso = 2.0 / 3.0 * r2;

  const MassProperties m = union_mass_properties(u);
  EXPECT_NEAR(m.volume / volume, 1.0, 1e-3);
  EXPECT_NEAR(m.centroid.norm(), 0.0, 1e-6);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(m.inertia(a, a) / i_iso, 1.0, 1e-3) << "axis " << a;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) EXPECT_NEAR(m.inertia(a, b) / i_iso, 0.0, 1e-4);

  // The template is the same body scaled to a unit bounding radius.
  const ClumpTemplate t = clump_template(u);
  const double bound = rho + r;
  EXPECT_NEAR(t.volume * std::pow(bound, 3) / volume, 1.0, 1e-3);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(t.inertia[a] * std::pow(bound, 5) / i_iso, 1.0, 1e-3);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_NEAR(t.offsets[k].norm() + t.radii[k], 1.0, 1e-6);
    EXPECT_NEAR(t.radii[k], r / bound, 1e-12);
  }
}

/// One free body of three unequal spheres (an asymmetric top) built by hand.
ParticleStore asymmetric_top(const Vec3& v, const Vec3& omega) {
  const SphereUnion u{{Vec3(0, 0, 0), Vec3(1.1, 0, 0), Vec3(0.3, 0.9, 0.2)}, {0.8, 0.6, 0.5}};
  const ClumpTemplate t = clump_template(u);
  ParticleStore p;
  p.enable_clumps();
  for (std::size_t k = 0; k < 3; ++k) {
    const std::size_t i = p.add_owned(static_cast<std::int64_t>(k), 0, t.radii[k], 1.0, Vec3::Zero());
    p.flags[i] = kFlagClump;
    p.body[i] = 0;
    p.body_offset[i] = t.offsets[k];
    p.body_x[i] = Vec3(0.5, 0.5, 0.5);
    p.body_q[i] = Vec4(1, 0, 0, 0);
    p.body_v[i] = v;
    p.body_mass[i] = 1000 * t.volume;
    p.body_inertia[i] = 1000 * t.inertia;
  }
  place_members(p, {0, 3}, omega);
  for (std::size_t i = 0; i < 3; ++i) p.set_list_reference(i);
  return p;
}

Vec3 angular_momentum(const ParticleStore& p) {
  const Mat3 R = body_rotation(p, 0).toRotationMatrix();
  return R * (R.transpose() * p.omega[0]).cwiseProduct(p.body_inertia[0]);
}

TEST(ClumpMotion, FreeAsymmetricTopKeepsAngularMomentumAndShape) {
  ParticleStore p = asymmetric_top(Vec3(0.1, -0.2, 0.05), Vec3(0.3, 2.0, -0.7));
  ASSERT_GT((p.body_inertia[0] - Vec3::Constant(p.body_inertia[0][0])).norm(), 0.05 * p.body_inertia[0][0]);
  const Vec3 L0 = angular_momentum(p);
  const double e0 = clump_kinetic_energy(p);
  const double d01 = (p.x[0] - p.x[1]).norm(), d12 = (p.x[1] - p.x[2]).norm();
  const double dt = 2e-3;
  const int steps = 20000;  // about 13 turns
  for (int s = 0; s < steps; ++s) {
    clump_first_half(p, dt, Vec3::Zero());
    clump_second_half(p, dt, Vec3::Zero(), 0.0);
  }
  EXPECT_NEAR((angular_momentum(p) - L0).norm() / L0.norm(), 0.0, 1e-10);  // round-off only
  EXPECT_NEAR(clump_kinetic_energy(p) / e0, 1.0, 1e-5);                    // 1.3e-7 measured
  EXPECT_NEAR((p.x[0] - p.x[1]).norm(), d01, 1e-12);
  EXPECT_NEAR((p.x[1] - p.x[2]).norm(), d12, 1e-12);
  // The centre drifts at the body velocity.
  EXPECT_NEAR((p.body_x[0] - (Vec3(0.5, 0.5, 0.5) + steps * dt * Vec3(0.1, -0.2, 0.05))).norm(), 0.0, 1e-10);
  // Members move as the body: v = V + omega x arm.
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR((p.v[i] - (p.body_v[i] + p.omega[i].cross(p.x[i] - p.body_x[i]))).norm(), 0.0, 1e-12);
}

TEST(ClumpMotion, ForceOnOneMemberGivesTheRigidBodyResponse) {
  ParticleStore p = asymmetric_top(Vec3::Zero(), Vec3::Zero());
  const Vec3 F(0, 0, 3.0);
  const double dt = 1e-4;
  p.f[1] = F;  // off-centre: pushes and spins the body
  const Vec3 arm = p.x[1] - p.body_x[1];
  clump_first_half(p, dt, Vec3::Zero());
  clump_second_half(p, dt, Vec3::Zero(), 0.0);  // the same force again
  EXPECT_NEAR((p.body_v[0] - F * dt / p.body_mass[0]).norm(), 0.0, 1e-14);
  // L = T dt at the start: omega follows from the inertia tensor in the world frame.
  const Vec3 L = angular_momentum(p);
  EXPECT_NEAR((L - arm.cross(F) * dt).norm() / (arm.cross(F) * dt).norm(), 0.0, 1e-6);
}

// A tetrahedral clump dropped on a floor tumbles and comes to rest on three members:
// its centre then lies r + rho / 3 above the floor (rho: circumradius of the member
// centres; a regular tetrahedron's face is rho / 3 from its centre), less the contact
// overlap.
TEST(ClumpScene, TetrahedronComesToRestOnAFace) {
  const double R = 5e-3;
  std::ostringstream d;
  d << "domain: {lo: [-0.05, -0.05, -0.01], hi: [0.05, 0.05, 0.05]}\n"
    << "gravity: [0, 0, -9.81]\n"
    << "time: {steps: 1, local_damping: 0.3}\n"
    << "contact: {model: hertz_mindlin}\n"
    << "materials:\n  sand: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.3, "
       "friction: 0.5}\n"
    << "particles: {source: file, file: none.csv, material: sand, clump: {shape: tetrahedron, spacing: 0.8, "
       "seed: 7}}\n"
    << "walls:\n  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: sand}\n"
    << "output: {progress_seconds: 0}\n";
  Scene scene(d.str(), {Sphere{Vec3(0, 0, 0.012), R, Vec3(0.02, 0, 0), Vec3(0, 5, 3)}});
  auto& p = scene.sim().particles;
  ASSERT_EQ(p.n_owned(), 4u);
  ASSERT_TRUE(p.has_clumps());
  const double r = p.radius[0];
  const double rho = p.body_offset[0].norm();
  EXPECT_NEAR(rho + r, R, 1e-12);  // inscribed in the sphere it replaces
  scene.run(static_cast<std::int64_t>(0.4 / scene.dt()));
  const double expected = r + rho / 3.0;
  EXPECT_LT(clump_kinetic_energy(p), 1e-9);
  EXPECT_NEAR(p.body_x[0].z(), expected, 0.01 * expected);
  int touching = 0;
  for (std::size_t i = 0; i < 4; ++i) touching += p.x[i].z() < 1.01 * r;
  EXPECT_EQ(touching, 3);
}

/// The deck of one clump of material `sand` (friction mu) over a floor at z = 0.
std::string floor_deck(double mu, double damping) {
  std::ostringstream d;
  d << "domain: {lo: [-0.5, -0.05, -0.01], hi: [0.5, 0.05, 0.05]}\n"
    << "gravity: [0, 0, -9.81]\n"
    << "time: {steps: 1, local_damping: " << damping << "}\n"
    << "contact: {model: hertz_mindlin}\n"
    << "materials:\n  sand: {density: 2650, youngs_modulus: 5.0e8, poisson_ratio: 0.3, restitution: 0.3, "
       "friction: "
    << mu << "}\n"
    << "particles: {source: file, file: none.csv, material: sand, clump: {shape: tetrahedron, spacing: 0.8, "
       "seed: 7}}\n"
    << "walls:\n  - {type: plane, name: floor, point: [0, 0, 0], normal: [0, 0, 1], material: sand}\n"
    << "output: {progress_seconds: 0}\n";
  return d.str();
}

/// Turns the (single) clump so that members 0, 1, 2 face the floor, just touching it, at rest.
void set_face_down(ParticleStore& p) {
  const Vec3 n =
      (p.body_offset[1] - p.body_offset[0]).cross(p.body_offset[2] - p.body_offset[0]).normalized();
  const Vec3 out = n.dot(p.body_offset[0] - p.body_offset[3]) > 0 ? n : Vec3(-n);
  // The rotation taking `out` to -z (Quat::FromTwoVectors would do, but its SVD
  // fallback trips a false maybe-uninitialized warning of GCC 12 with AVX-512).
  const Vec3 down(0, 0, -1), axis = out.cross(down);
  const Quat q = axis.norm() < 1e-12
                     ? (out.dot(down) > 0 ? Quat::Identity() : Quat(0, 1, 0, 0))
                     : Quat(Eigen::AngleAxisd(std::atan2(axis.norm(), out.dot(down)), axis.normalized()));
  const double r = p.radius[0];
  const double height = r + out.dot(p.body_offset[0]);
  for (std::size_t i = 0; i < 4; ++i) {
    p.body_q[i] = Vec4(q.w(), q.x(), q.y(), q.z());
    p.body_x[i] = Vec3(0, 0, height);
    p.body_v[i].setZero();
  }
  place_members(p, {0, 4}, Vec3::Zero());
}

// VALIDATION.md case 4 with a clump: a tetrahedral clump resting on a face on a plane
// tilted by theta (gravity turned instead of the plane) sticks while tan(theta) < mu and
// slides without turning at a = g (sin theta - mu cos theta) above. mu = 0.2 (11.3 deg) is
// below the tipping angle of this clump (19.2 deg: the base triangle's inradius over the
// centre's height), so the clump slides rather than tumbles.
TEST(ClumpScene, InclineSticksBelowFrictionAngleSlidesAbove) {
  const double mu = 0.2, g = 9.81;
  for (const double deg : {8.0, 15.0}) {
    Scene scene(floor_deck(mu, 0.3), {Sphere{Vec3(0, 0, 0.01), 5e-3}});
    Simulation& sim = scene.sim();
    auto& p = sim.particles;
    set_face_down(p);
    scene.run(static_cast<std::int64_t>(0.02 / scene.dt()));  // settle on the face, damped
    sim.local_damping = 0.0;
    const double th = deg * kPi / 180.0;
    sim.gravity = Vec3(g * std::sin(th), 0, -g * std::cos(th));
    scene.run(static_cast<std::int64_t>(0.01 / scene.dt()));  // the tangential springs load
    const double x1 = p.body_x[0].x(), v1 = p.body_v[0].x(), t1 = sim.time;
    scene.run(static_cast<std::int64_t>(0.02 / scene.dt()));
    const double x2 = p.body_x[0].x(), v2 = p.body_v[0].x(), t2 = sim.time;
    const double a = (v2 - v1) / (t2 - t1);
    EXPECT_LT(p.omega[0].norm(), 1e-3) << deg << " deg: the clump turns";
    if (std::tan(th) < mu) {
      EXPECT_NEAR(a, 0.0, 1e-3 * g) << deg << " deg";
      EXPECT_LT(std::abs(x2 - x1), 1e-7) << deg << " deg: creeps";
    } else {
      const double expected = g * (std::sin(th) - mu * std::cos(th));
      EXPECT_NEAR(a / expected, 1.0, 0.01) << deg << " deg";
    }
  }
}

}  // namespace
}  // namespace kerf::test
