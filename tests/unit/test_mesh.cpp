// Unit tests of tools as triangle meshes and of rotating kinematics: the pose formed from
// t (exact after 1000 revolutions, velocity_at against finite differences of the pose),
// sphere-mesh contacts (a face hit gives the plane's force bit for bit, edge and vertex
// normals, one contact on a flat mesh of many triangles, two in a concave corner, a
// sliding sphere keeps its tangential spring across triangles), the mesh blade against
// the analytic BladeTool, STL round trips and errors, and the generated tools.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include <unistd.h>

#include "flat_sheet.hpp"
#include "kerf/contact/contact_batch.hpp"
#include "kerf/contact/hertz_mindlin.hpp"
#include "kerf/core/error.hpp"
#include "kerf/geometry/stl_io.hpp"
#include "kerf/geometry/surface_contacts.hpp"
#include "kerf/geometry/tool_generators.hpp"
#include "kerf/geometry/triangle_mesh.hpp"

namespace kerf {
namespace {

constexpr double kPi = std::numbers::pi;
namespace fs = std::filesystem;

Material grain() {
  Material m;
  m.name = "grain";
  m.density = 2650.0;
  m.youngs_modulus = 5e7;
  m.poisson_ratio = 0.3;
  m.restitution = 0.5;
  m.friction = 0.5;
  return m;
}

Material steel() {
  Material m = grain();
  m.name = "steel";
  m.density = 7800.0;
  m.youngs_modulus = 2e11;
  m.friction = 0.3;
  return m;
}

/// The grain on steel, optionally with adhesion (clay on steel) and rolling resistance.
PairTable table(double adhesion = 0.0, double rolling_friction = 0.0) {
  MaterialTable t;
  Material g = grain();
  g.adhesion = adhesion;
  g.rolling_friction = rolling_friction;
  t.add(g);
  t.add(steel());
  return PairTable(t, {});
}

/// A flat square [0, L]^2 at height z0 of n x n squares (tests/support/flat_sheet.hpp).
MeshData flat_grid(int n, double L, double z0) { return test::flat_sheet(n, L, 0.0, z0); }

std::unique_ptr<MeshTool> mesh_tool(MeshData m, int material = 1) {
  auto mesh = std::make_shared<const TriangleMesh>(std::move(m.vertices), std::move(m.triangles));
  return std::make_unique<MeshTool>("mesh", "tools[0]", material, mesh, Vec3::Zero(), "test mesh");
}

/// One particle on one surface through the real list and force loop.
struct OneSurface {
  ParticleStore p;
  SurfaceSet surfaces;
  std::vector<SurfaceList> lists;
  PairTable t;
  static constexpr int kStride = HertzMindlin::kHistorySize;
  int stride = kStride;

  OneSurface(std::unique_ptr<Surface> s, const Vec3& x, double r, const Vec3& v = Vec3::Zero(),
             PairTable with = table())
      : t(std::move(with)) {
    if (t.rolling()) stride = kStride + kRollingHistory;
    p.add_owned(0, 0, r, sphere_mass(2650.0, r), x, v, Vec3(30.0, -20.0, 10.0));
    surfaces.push_back(std::move(s));
    rebuild(r);
  }
  /// A list rebuild: the history goes through records, as in the step loop.
  void rebuild(double skin) {
    HistoryRecords records;
    records.stride = stride;
    if (!lists.empty()) collect_surface_history(p, lists, records);
    p.x_list_ref[0] = p.x[0];
    build_surface_lists(p, surfaces, {surfaces[0]->pose()}, skin, stride, records, lists);
  }
  SurfaceForceStats step(double dt = 1e-6) {
    p.f[0].setZero();
    p.torque[0].setZero();
    return compute_surface_forces<HertzMindlin>(p, surfaces, lists, t, dt, stride);
  }
};

// --- kinematics -------------------------------------------------------------------------------

Kinematics spinning() {
  Kinematics k;
  k.velocity = Vec3(0.3, -0.1, 0.05);
  k.axis = Vec3(1.0, 2.0, 3.0).normalized();
  k.centre = Vec3(0.2, -0.4, 1.1);
  k.rate = 7.3;  // rad/s
  return k;
}

TEST(Kinematics, RotationExactAfter1000Revolutions) {
  const Kinematics k = spinning();
  const double period = 2.0 * kPi / k.rate;
  const Vec3 p(0.7, 0.1, -0.3);
  const double t0 = 0.123;
  const Pose a = k.pose(t0);
  const double t1 = t0 + 1000.0 * period;
  const Pose b = k.pose(t1);
  // The same angle (to the rounding of rate * t, ~1e-12 at 6300 rad), never accumulated.
  EXPECT_NEAR(b.angle, a.angle, 2e-12);
  EXPECT_EQ(b.angle, std::fmod(k.rate * t1, 2.0 * kPi));
  // The same point, less the translation in between.
  const double radius = (p - k.centre).norm();
  const Vec3 moved = b.apply(p) - k.velocity * (t1 - t0);
  EXPECT_LT((moved - a.apply(p)).norm(), 2e-12 * radius);
  // An incremental pose (angle += rate dt a million times) would have drifted by far more.
  double accumulated = 0.0;
  const double dt = period / 1000.0;
  for (int s = 0; s < 1000 * 1000; ++s) accumulated += k.rate * dt;
  std::printf("[ 1000 revolutions ] angle error of the pose %.2e rad, of a sum of 1e6 steps %.2e rad\n",
              std::abs(b.angle - a.angle), std::abs(std::fmod(accumulated, 2.0 * kPi) - 0.0));
  // The rotation stays a rotation.
  EXPECT_LT((b.rotation * b.rotation.transpose() - Mat3::Identity()).norm(), 1e-14);
  EXPECT_NEAR(b.rotation.determinant(), 1.0, 1e-14);
}

TEST(Kinematics, VelocityAtIsTheDerivativeOfThePose) {
  const Kinematics k = spinning();
  const Vec3 rest(0.7, 0.1, -0.3);
  for (const double t : {0.0, 0.31, 12.7}) {
    const double h = 1e-6;
    const Vec3 fd = (k.pose(t + h).apply(rest) - k.pose(t - h).apply(rest)) / (2.0 * h);
    const Pose now = k.pose(t);
    const Vec3 v = k.velocity_at(now.apply(rest), now.centre);
    EXPECT_LT((fd - v).norm(), 1e-7 * v.norm()) << "t " << t;
    // to_rest undoes apply.
    EXPECT_LT((now.to_rest(now.apply(rest)) - rest).norm(), 1e-14);
  }
}

TEST(Kinematics, TranslationOnlyPoseIsTheOffset) {
  Kinematics k;
  k.velocity = Vec3(0.5, 0.0, -1.5);
  const Pose p = k.pose(0.37);
  EXPECT_FALSE(p.rotating);
  const Vec3 x(0.1, 0.2, 0.3);
  EXPECT_TRUE(p.apply(x) == x + k.velocity * 0.37);  // bit for bit
  EXPECT_TRUE(p.to_rest(x) == x - k.velocity * 0.37);
  EXPECT_TRUE(k.velocity_at(x, Vec3::Zero()) == k.velocity);
}

TEST(Kinematics, RotatingBladeIsTheRestBladeSeenFromTheRotatedPoint) {
  BladeTool blade("blade", "tools[0]", 1, Vec3(0.3, 0.0, 0.01), 0.2, 0.1, 0.02, 1.0);
  Kinematics k = spinning();
  blade.set_kinematics(k);
  BladeTool rest("rest", "tools[1]", 1, Vec3(0.3, 0.0, 0.01), 0.2, 0.1, 0.02, 1.0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (const double t : {0.2, 5.0}) {
    blade.set_time(t);
    const Pose pose = k.pose(t);
    EXPECT_TRUE(blade.reference_point() == pose.centre);
    for (int s = 0; s < 50; ++s) {
      const Vec3 c = pose.apply(Vec3(0.3 + u(rng), u(rng), u(rng)));
      Vec3 n, q, n0, q0;
      const double d = blade.signed_distance(c, n, q);
      const double d0 = rest.signed_distance(pose.to_rest(c), n0, q0);
      EXPECT_NEAR(d, d0, 1e-12);
      EXPECT_LT((n - pose.rotation * n0).norm(), 1e-9);
      EXPECT_LT((q - pose.apply(q0)).norm(), 1e-12);
    }
    // The list criterion bounds how far any corner moved since t = 0.
    const auto now = blade.corners();
    const auto then = rest.corners();
    double moved = 0.0;
    for (std::size_t c = 0; c < 8; ++c) moved = std::max(moved, (now[c] - then[c]).norm());
    EXPECT_LE(moved, blade.max_shift_since(0.0) * (1.0 + 1e-12));
  }
}

// --- contacts ----------------------------------------------------------------------------------

// A face hit: the same force as the plane wall, bit for bit, over a loading and sliding
// history (the tangential spring included), with the plain law, with adhesion (clay on
// steel, 66 kPa) and with adhesion and rolling resistance.
TEST(MeshContact, FaceHitGivesThePlaneForceBitForBit) {
  const double r = 1e-3;
  const Vec3 x0(0.31, 0.47, r - 2e-5);
  const Vec3 v(0.05, 0.02, -0.01);
  for (const auto& [adhesion, rolling] : {std::pair{0.0, 0.0}, std::pair{66e3, 0.0}, std::pair{66e3, 0.3}}) {
    const PairTable t = table(adhesion, rolling);
    OneSurface plane(std::make_unique<PlaneWall>("floor", "walls[0]", 1, Vec3::Zero(), Vec3::UnitZ()), x0, r,
                     v, t);
    OneSurface mesh(mesh_tool(flat_grid(1, 1.0, 0.0)), x0, r, v, t);
    ASSERT_EQ(mesh.lists[0].particle.size(), 1u);
    for (int s = 0; s < 200; ++s) {
      for (OneSurface* o : {&plane, &mesh}) o->p.x[0] += v * 1e-6;
      const auto sp = plane.step(), sm = mesh.step();
      ASSERT_EQ(sm.contacts, 1u);
      ASSERT_EQ(sp.contacts, 1u);
      ASSERT_TRUE(plane.p.f[0] == mesh.p.f[0]) << "step " << s << ", adhesion " << adhesion;
      ASSERT_TRUE(plane.p.torque[0] == mesh.p.torque[0]) << "step " << s << ", rolling " << rolling;
      ASSERT_TRUE(plane.surfaces[0]->step_force == mesh.surfaces[0]->step_force);
      ASSERT_TRUE(plane.surfaces[0]->step_torque == mesh.surfaces[0]->step_torque);
    }
    EXPECT_GT(std::abs(mesh.p.f[0].x()), 0.0);  // friction acted
    if (rolling > 0.0) {
      EXPECT_GT(mesh.lists[0].history[3] * mesh.lists[0].history[3], 0.0);  // the rolling spring
    }
  }
}

// A sphere on a flat mesh of many small triangles, placed over vertices, edges and faces
// and sliding across them: always exactly one contact and the plane's force.
TEST(MeshContact, FlatMeshOfManyTrianglesHasOneContactAndThePlaneForce) {
  const double r = 1e-3;
  const int n = 40;
  const double L = 8e-3;  // cells of 0.2 mm, a fifth of the radius
  const double cell = L / n;
  std::vector<Vec3> spots;
  for (int i = 10; i < 14; ++i)
    for (int j = 10; j < 14; ++j) {
      const Vec3 base(i * cell, j * cell, 0.0);
      spots.push_back(base);                                      // a vertex
      spots.push_back(base + Vec3(0.5 * cell, 0.0, 0.0));         // an edge
      spots.push_back(base + Vec3(0.5 * cell, 0.5 * cell, 0.0));  // a diagonal edge
      spots.push_back(base + Vec3(0.3 * cell, 0.6 * cell, 0.0));  // a face
    }
  const PlaneWall wall("floor", "walls[0]", 1, Vec3::Zero(), Vec3::UnitZ());
  const PairTable t = table();
  int exact = 0;
  for (const Vec3& s : spots) {
    const Vec3 x = s + Vec3(0.0, 0.0, r - 3e-5);
    OneSurface plane(std::make_unique<PlaneWall>("floor", "walls[0]", 1, Vec3::Zero(), Vec3::UnitZ()), x, r);
    OneSurface mesh(mesh_tool(flat_grid(n, L, 0.0)), x, r);
    const auto sm = mesh.step();
    plane.step();
    ASSERT_EQ(sm.contacts, 1u) << "at (" << s.transpose() << ")";
    EXPECT_LT((mesh.p.f[0] - plane.p.f[0]).norm(), 1e-12 * plane.p.f[0].norm())
        << "at (" << s.transpose() << ")";
    exact += mesh.p.f[0] == plane.p.f[0];
  }
  std::printf("[ flat mesh ] %zu spots, one contact each, %d bit-identical to the plane\n", spots.size(),
              exact);

  // Sliding diagonally across 30 triangles with friction: one contact throughout, and the
  // tangential spring carries over from triangle to triangle as on the plane.
  const Vec3 v(2.0, 1.3, 0.0);
  const Vec3 x0(2.05e-3, 2.1e-3, r - 3e-5);
  OneSurface plane(std::make_unique<PlaneWall>("floor", "walls[0]", 1, Vec3::Zero(), Vec3::UnitZ()), x0, r,
                   v);
  OneSurface mesh(mesh_tool(flat_grid(n, L, 0.0)), x0, r, v);
  double worst = 0.0;
  for (int s = 0; s < 2000; ++s) {
    for (OneSurface* o : {&plane, &mesh}) {
      o->p.x[0] += v * 1e-6;
      if (s % 400 == 399) o->rebuild(r);  // lists rebuilt on the way, history through records
    }
    plane.step();
    ASSERT_EQ(mesh.step().contacts, 1u) << "step " << s;
    worst = std::max(worst, (mesh.p.f[0] - plane.p.f[0]).norm() / plane.p.f[0].norm());
  }
  std::printf("[ flat mesh ] sliding 4 mm over 0.2 mm triangles: largest force difference %.2e (relative)\n",
              worst);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(std::abs(plane.p.f[0].x()), 1e-3 * plane.p.f[0].z());
}

// Edges and vertices of a closed cuboid: one contact, normal from the edge point or the
// corner to the centre (the analytic blade's answer); two contacts in a concave corner.
TEST(MeshContact, EdgeAndVertexNormalsAndAConcaveCorner) {
  const Vec3 lo(0.0, 0.0, 0.0), hi(0.02, 0.03, 0.01);
  // An upright blade is the box [edge - t x, edge + (0, w/2, h)]: reuse its mesh.
  const double w = hi.y() - lo.y(), h = hi.z() - lo.z(), th = hi.x() - lo.x();
  const Vec3 edge(hi.x(), 0.5 * (lo.y() + hi.y()), lo.z());
  MeshData box = blade_mesh(edge, w, h, th, 0.5 * kPi);
  TriangleMesh mesh(box.vertices, box.triangles);
  ASSERT_TRUE(mesh.closed());
  EXPECT_NEAR(mesh.volume(), w * h * th, 1e-15);
  const double r = 1e-3, d = 0.6e-3;
  MeshScratch scratch;
  std::vector<MeshContact> found;
  std::vector<std::uint32_t> all(mesh.n_triangles());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = static_cast<std::uint32_t>(k);
  struct Case {
    const char* what;
    Vec3 point, direction;
  };
  const Case cases[] = {
      {"edge along y", Vec3(hi.x(), 0.01, hi.z()), Vec3(1.0, 0.0, 1.0).normalized()},
      {"edge along z", Vec3(hi.x(), hi.y(), 0.004), Vec3(1.0, 1.0, 0.0).normalized()},
      {"edge, off the bisector", Vec3(lo.x(), 0.02, lo.z()), Vec3(-1.0, 0.0, -2.0).normalized()},
      {"vertex", hi, Vec3(1.0, 1.0, 1.0).normalized()},
      {"vertex, off the diagonal", lo, Vec3(-1.0, -2.0, -0.5).normalized()},
      {"face", Vec3(0.01, hi.y(), 0.004), Vec3::UnitY()},
  };
  for (const Case& c : cases) {
    const Vec3 x = c.point + d * c.direction;
    mesh.contacts(x, r, all, scratch, found);
    ASSERT_EQ(found.size(), 1u) << c.what;
    EXPECT_LT((found[0].normal - c.direction).norm(), 1e-12) << c.what;
    EXPECT_NEAR(found[0].distance, d, 1e-15) << c.what;
    EXPECT_LT((found[0].point - c.point).norm(), 1e-15) << c.what;
    // The signed distance agrees, and so does the analytic blade.
    Vec3 n, q;
    EXPECT_NEAR(mesh.signed_distance(x, n, q), d, 1e-15) << c.what;
    const BladeTool blade("b", "tools[1]", 1, edge, w, h, th, 0.5 * kPi);
    EXPECT_NEAR(blade.signed_distance(x, n, q), d, 1e-15) << c.what;
    EXPECT_LT((n - c.direction).norm(), 1e-12) << c.what;
  }
  // Inside: negative, nearest face outwards.
  Vec3 n, q;
  EXPECT_NEAR(mesh.signed_distance(Vec3(0.019, 0.015, 0.005), n, q), -1e-3, 1e-15);
  EXPECT_LT((n - Vec3::UnitX()).norm(), 1e-12);

  // A concave corner (an open L of two plates): a sphere in it presses on both faces.
  MeshData l;
  l.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0.01, 0.01, 0}, {0, 0.01, 0}, {0, 0, 0.01}, {0, 0.01, 0.01}};
  l.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  TriangleMesh corner(l.vertices, l.triangles);
  EXPECT_FALSE(corner.closed());
  const Vec3 x(0.9e-3, 0.005, 0.8e-3);
  corner.contacts(x, r, std::vector<std::uint32_t>{0, 1, 2, 3}, scratch, found);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_NEAR(found[0].distance, 0.8e-3, 1e-15);
  EXPECT_LT((found[0].normal - Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(found[1].distance, 0.9e-3, 1e-15);
  EXPECT_LT((found[1].normal - Vec3::UnitX()).norm(), 1e-12);
}

// The concave corner through the force loop: two slots, each its own history record.
TEST(MeshContact, TwoContactsKeepTwoHistoriesThroughRecords) {
  MeshData l;
  l.vertices = {{0, 0, 0}, {0.01, 0, 0}, {0.01, 0.01, 0}, {0, 0.01, 0}, {0, 0, 0.01}, {0, 0.01, 0.01}};
  l.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 5}, {0, 5, 4}};
  const double r = 1e-3;
  const Vec3 v(0.0, 0.5, 0.0);
  OneSurface o(mesh_tool(l), Vec3(r - 1e-5, 0.004, r - 2e-5), r, v);
  for (int s = 0; s < 20; ++s) {
    o.p.x[0] += v * 1e-6;
    ASSERT_EQ(o.step().contacts, 2u);
  }
  const Vec3 f_before = o.p.f[0];
  HistoryRecords records;
  records.stride = OneSurface::kStride;
  collect_surface_history(o.p, o.lists, records);
  ASSERT_EQ(records.size(), 2u);
  for (const auto& key : records.keys) EXPECT_GE(key.second, kSurfaceKeyStride);
  // Rebuild from the records and take the same step twice: the same force.
  auto saved = o.lists;
  o.p.x_list_ref[0] = o.p.x[0];
  build_surface_lists(o.p, o.surfaces, {o.surfaces[0]->pose()}, r, OneSurface::kStride, records, o.lists);
  const ParticleStore p0 = o.p;
  o.p.x[0] += v * 1e-6;
  o.step();
  const Vec3 f_rebuilt = o.p.f[0];
  o.p = p0;
  o.lists = saved;
  o.p.x[0] += v * 1e-6;
  o.step();
  EXPECT_TRUE(o.p.f[0] == f_rebuilt);
  EXPECT_GT(std::abs(f_rebuilt.y()), 1e-6 * f_before.norm());
}

// The mesh blade and the analytic blade give the same force on the same particles.
TEST(MeshBlade, SameForceAsTheBladeTool) {
  const Vec3 edge(0.006, 0.015, 0.0215);
  const double w = 0.012, h = 0.008, th = 0.001, angle = 60.0 * kPi / 180.0;
  auto blade = std::make_unique<BladeTool>("blade", "tools[0]", 1, edge, w, h, th, angle);
  MeshData m = blade_mesh(edge, w, h, th, angle);
  auto mesh = std::make_unique<MeshTool>("mesh_blade", "tools[1]", 1,
                                         std::make_shared<const TriangleMesh>(m.vertices, m.triangles), edge,
                                         "mesh blade");
  const Kinematics k{Vec3(0.5, 0.0, -1.5)};
  blade->set_kinematics(k);
  mesh->set_kinematics(k);
  // Particles all around the plate, just touching it.
  ParticleStore pa, pb;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double r = 4e-4;
  std::int64_t gid = 0;
  Vec3 n, q;
  while (pa.n_owned() < 300) {
    const Vec3 x = edge + Vec3(0.006 * u(rng), 0.008 * u(rng), 0.006 + 0.006 * u(rng));
    const double d = blade->signed_distance(x, n, q);
    if (d < 0.6 * r || d > 0.98 * r) continue;
    const Vec3 v(u(rng), u(rng), u(rng));
    pa.add_owned(gid, 0, r, sphere_mass(2650.0, r), x, v);
    pb.add_owned(gid, 0, r, sphere_mass(2650.0, r), x, v);
    ++gid;
  }
  SurfaceSet sa, sb;
  sa.push_back(std::move(blade));
  sb.push_back(std::move(mesh));
  std::vector<SurfaceList> la, lb;
  const PairTable t = table();
  const int stride = HertzMindlin::kHistorySize;
  build_surface_lists(pa, sa, {sa[0]->pose()}, r, stride, HistoryRecords{}, la);
  build_surface_lists(pb, sb, {sb[0]->pose()}, r, stride, HistoryRecords{}, lb);
  double worst = 0.0;
  for (int s = 0; s < 20; ++s) {
    for (auto* set : {&sa, &sb}) (*set)[0]->set_time(s * 1e-7);
    for (auto* p : {&pa, &pb})
      for (std::size_t i = 0; i < p->n_owned(); ++i) p->f[i].setZero();
    const auto ca = compute_surface_forces<HertzMindlin>(pa, sa, la, t, 1e-7, stride);
    const auto cb = compute_surface_forces<HertzMindlin>(pb, sb, lb, t, 1e-7, stride);
    ASSERT_EQ(ca.contacts, cb.contacts);
    for (std::size_t i = 0; i < pa.n_owned(); ++i)
      worst = std::max(worst, (pa.f[i] - pb.f[i]).norm() / std::max(pa.f[i].norm(), 1e-30));
    EXPECT_LT((sa[0]->step_force - sb[0]->step_force).norm(), 1e-9 * sa[0]->step_force.norm());
    EXPECT_LT((sa[0]->step_torque - sb[0]->step_torque).norm(), 1e-9 * sa[0]->step_torque.norm());
  }
  std::printf(
      "[ mesh blade ] 300 particles on faces, edges and corners: largest relative force difference %.2e\n",
      worst);
  EXPECT_LT(worst, 1e-9);
}

// Contact cost: one particle against a fine mesh (measured, printed).
TEST(MeshContact, CostPerParticleTriangleTest) {
  MeshData m = flat_grid(200, 0.2, 0.0);  // 80000 triangles of 1 mm
  const TriangleMesh mesh(m.vertices, m.triangles);
  const double r = 1.5e-3, skin = 2e-4;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.02, 0.18), z(0.2e-3, r + skin);
  std::vector<Vec3> xs;
  for (int k = 0; k < 2000; ++k) xs.emplace_back(u(rng), u(rng), z(rng));
  std::vector<std::uint32_t> cand;
  std::vector<std::uint32_t> start{0};
  auto t0 = std::chrono::steady_clock::now();
  for (const Vec3& x : xs) {
    mesh.triangles_near(x, r + skin, cand);
    start.push_back(static_cast<std::uint32_t>(cand.size()));
  }
  const double t_list = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MeshScratch scratch;
  std::vector<MeshContact> found;
  std::size_t contacts = 0;
  const int repeat = 20;
  t0 = std::chrono::steady_clock::now();
  for (int rep = 0; rep < repeat; ++rep)
    for (std::size_t k = 0; k < xs.size(); ++k) {
      mesh.contacts(xs[k], r, std::span<const std::uint32_t>(cand.data() + start[k], start[k + 1] - start[k]),
                    scratch, found);
      contacts += found.size();
    }
  const double t_contact = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double tests = static_cast<double>(cand.size()) * repeat;
  const double particles = static_cast<double>(xs.size());
  std::printf(
      "[ mesh cost ] %zu candidates for %zu particles (%.1f each); list build %.2f us per particle; "
      "contacts %.1f ns per particle-triangle test, %.2f us per particle\n",
      cand.size(), xs.size(), static_cast<double>(cand.size()) / particles, 1e6 * t_list / particles,
      1e9 * t_contact / tests, 1e6 * t_contact / (repeat * particles));
  const auto touching = std::count_if(xs.begin(), xs.end(), [&](const Vec3& x) { return x.z() < r; });
  EXPECT_EQ(contacts, static_cast<std::size_t>(repeat) * static_cast<std::size_t>(touching));
}

// --- STL ---------------------------------------------------------------------------------------

TEST(Stl, AsciiAndBinaryRoundTrip) {
  const MeshData pdc = pdc_mesh(0.013, 0.008, 20.0 * kPi / 180.0, 0.0005, kPi / 4.0, 32);
  const TriangleMesh ref(pdc.vertices, pdc.triangles);
  const fs::path dir = fs::temp_directory_path() / ("kerf_stl_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const bool binary : {false, true}) {
    const fs::path file = dir / (binary ? "pdc_binary.stl" : "pdc_ascii.stl");
    write_stl(file, ref.vertices(), ref.triangles(), binary, "pdc");
    const StlData back = read_stl(file);
    EXPECT_EQ(back.binary, binary);
    EXPECT_EQ(back.corners, 3 * ref.n_triangles());
    ASSERT_EQ(back.vertices.size(), ref.n_vertices()) << "welded vertex count";
    ASSERT_EQ(back.triangles.size(), ref.n_triangles());
    // Welding renumbers the vertices: compare triangle by triangle, corner by corner.
    for (std::size_t t = 0; t < ref.n_triangles(); ++t)
      for (int k = 0; k < 3; ++k) {
        const Vec3& a =
            ref.vertices()[static_cast<std::size_t>(ref.triangles()[t][static_cast<std::size_t>(k)])];
        const Vec3& b =
            back.vertices[static_cast<std::size_t>(back.triangles[t][static_cast<std::size_t>(k)])];
        const Vec3 expect = binary ? Vec3(a.cast<float>().cast<double>()) : a;
        ASSERT_TRUE(b == expect) << "triangle " << t << " corner " << k;
      }
    // Facet normals as written, and the welded mesh is closed again.
    for (std::size_t t = 0; t < ref.n_triangles(); ++t)
      EXPECT_LT((back.normals[t] - ref.face_normal(t)).norm(), binary ? 1e-6 : 1e-15);
    const TriangleMesh again(back.vertices, back.triangles);
    EXPECT_TRUE(again.closed());
    EXPECT_EQ(again.n_edges(), ref.n_edges());
    EXPECT_NEAR(again.volume(), ref.volume(), binary ? 1e-6 * ref.volume() : 1e-15 * ref.volume());
  }
  fs::remove_all(dir);
}

TEST(Stl, ClearErrors) {
  const fs::path dir = fs::temp_directory_path() / ("kerf_stl_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto message = [](const fs::path& f) {
    try {
      read_stl(f);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(dir / "missing.stl").find("not found"), std::string::npos);
  std::ofstream(dir / "bad.stl") << "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 zero\n";
  const std::string bad = message(dir / "bad.stl");
  EXPECT_NE(bad.find("line 4"), std::string::npos) << bad;
  EXPECT_NE(bad.find("expected a number, got 'zero'"), std::string::npos) << bad;
  std::ofstream(dir / "short.stl") << "solid x\n facet normal 0 0 1\n  outer loop\n";
  EXPECT_NE(message(dir / "short.stl").find("the file ends"), std::string::npos);
  {
    std::ofstream f(dir / "truncated.stl", std::ios::binary);
    char header[80] = {};
    f.write(header, 80);
    const std::uint32_t n = 10;
    f.write(reinterpret_cast<const char*>(&n), 4);
    f.write(header, 60);  // 60 bytes where 500 belong
  }
  EXPECT_NE(message(dir / "truncated.stl").find("announces 10 triangles"), std::string::npos);
  // A zero-area triangle is refused by the mesh, naming it.
  try {
    TriangleMesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}}, {{0, 1, 3}, {0, 1, 2}});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 1 has zero area"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// --- generated tools -----------------------------------------------------------------------------

// The tree search of signed_distance finds the nearest triangle of all: the distance is
// the least over every triangle to the bit, and of tied triangles (points over shared
// edges and vertices of a flat sheet, where 2-6 triangles are equally near) the sign
// comes out as the plane's.
TEST(MeshDistance, TheNearestOfAllTrianglesToTheBit) {
  struct Case {
    const char* what;
    MeshData mesh;
  };
  const Case cases[] = {
      {"cutter head", cutter_head_mesh(6, 0.5, 0.3, 0.15, 0.02, kPi / 4, 0.08, 0.03, 64)},
      {"saw disc", saw_disc_mesh(0.3, 0.003, 24, 0.02, 0.01, 0.004, 96)},
      {"flat sheet", test::flat_sheet(12, 0.06)},
  };
  std::mt19937 rng(11);
  for (const Case& c : cases) {
    const TriangleMesh mesh(c.mesh.vertices, c.mesh.triangles);
    const Vec3 lo = mesh.lo() - 0.3 * (mesh.hi() - mesh.lo()), span = 1.6 * (mesh.hi() - mesh.lo());
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 3000; ++k) {
      Vec3 x(lo.x() + u(rng) * span.x(), lo.y() + u(rng) * span.y(), lo.z() + u(rng) * span.z());
      if (c.mesh.vertices.size() == 13 * 13 && k % 2 == 0) {
        // Over a vertex or an edge of the sheet: ties between its triangles.
        x.x() = std::round(x.x() / 0.005) * 0.005;
        if (k % 4 == 0) x.y() = std::round(x.y() / 0.005) * 0.005;
      }
      double nearest = INFINITY;
      for (std::size_t t = 0; t < mesh.n_triangles(); ++t)
        nearest = std::min(nearest, mesh.triangle_distance(x, t));
      Vec3 n, q;
      const double d = mesh.signed_distance(x, n, q);
      ASSERT_EQ(std::abs(d), nearest) << c.what << " at (" << x.transpose() << ")";
      EXPECT_EQ((x - q).norm(), nearest) << c.what;
      if (c.mesh.vertices.size() == 13 * 13 && x.z() != 0.0) {
        EXPECT_EQ(d > 0.0, x.z() * mesh.face_normal(0).z() > 0.0) << c.what;
      }
    }
  }
}

TEST(Generators, ClosedOutwardWithTheExpectedVolume) {
  struct Case {
    const char* what;
    MeshData mesh;
    double volume, tolerance;
    Vec3 inside;
  };
  const double d = 0.02, len = 0.03;
  const double cone_h = 0.5 * d / std::tan(40.0 * kPi / 180.0);
  const int n = 256;
  const double polygon = n / (2.0 * kPi) * std::sin(2.0 * kPi / n);  // area of an n-gon / circle
  const double chamfer_w = 0.001, chamfer_depth = chamfer_w * std::tan(kPi / 4);
  const double rc = 0.5 * 0.013;
  // Frustum of the chamfer (radii rc - w and rc, depth chamfer_depth) and the rest of the cylinder.
  const double pdc_volume =
      kPi * (0.008 - chamfer_depth) * rc * rc +
      kPi * chamfer_depth / 3.0 * (rc * rc + rc * (rc - chamfer_w) + (rc - chamfer_w) * (rc - chamfer_w));
  const Vec3 face_normal(std::cos(0.3), 0.0, -std::sin(0.3)), up_face(std::sin(0.3), 0.0, std::cos(0.3));
  const Vec3 pdc_middle = (chamfer_depth - 0.004) * face_normal + rc * up_face;
  const Case cases[] = {
      {"conical pick", pick_mesh(PickTip::Cone, d, 80.0 * kPi / 180.0, len, n),
       polygon * kPi * 0.25 * d * d * (len + cone_h / 3.0), 1e-9, Vec3(0, 0, cone_h + 0.5 * len)},
      {"chisel", pick_mesh(PickTip::Wedge, d, 80.0 * kPi / 180.0, len, 4), d * d * (len + cone_h / 2.0),
       1e-12, Vec3(0, 0, cone_h + 0.5 * len)},
      {"pdc", pdc_mesh(0.013, 0.008, 0.3, chamfer_w, kPi / 4, n), polygon * pdc_volume, 1e-9, pdc_middle},
      {"saw disc", saw_disc_mesh(0.3, 0.003, 0, 0.02, 0.01, 0.004, n), polygon * kPi * 0.15 * 0.15 * 0.003,
       1e-9, Vec3(0.1, 0.0, 0.0)},
  };
  for (const Case& c : cases) {
    const TriangleMesh m(c.mesh.vertices, c.mesh.triangles);
    EXPECT_TRUE(m.closed()) << c.what;
    EXPECT_NEAR(m.volume(), c.volume, c.tolerance * c.volume) << c.what;
    Vec3 nrm, q;
    EXPECT_LT(m.signed_distance(c.inside, nrm, q), 0.0) << c.what;
    // Every face looks outwards: just outside its centre the distance is positive.
    for (std::size_t t = 0; t < m.n_triangles(); t += 7) {
      const auto& tri = m.triangles()[t];
      const Vec3 centre =
          (m.vertices()[static_cast<std::size_t>(tri[0])] + m.vertices()[static_cast<std::size_t>(tri[1])] +
           m.vertices()[static_cast<std::size_t>(tri[2])]) /
          3.0;
      EXPECT_GT(m.signed_distance(centre + 1e-7 * m.face_normal(t), nrm, q), 0.0) << c.what << " face " << t;
    }
  }
  // The PDC's origin is its cutting tip: the lowest point, on the face's rim, with the
  // face raked back (normal (cos b, 0, -sin b)).
  for (const double chamfer : {0.0, 5e-4}) {
    const MeshData pdc = pdc_mesh(0.013, 0.008, 0.3, chamfer, kPi / 4, 64);
    double lowest = INFINITY;
    for (const Vec3& v : pdc.vertices) lowest = std::min(lowest, v.z());
    EXPECT_NEAR(lowest, 0.0, 1e-15);
    const TriangleMesh mesh(pdc.vertices, pdc.triangles);
    Vec3 nrm, q;
    // 1 mm in front of the face's centre, and 1 mm behind it.
    const Vec3 centre = chamfer * face_normal + 0.0065 * up_face;
    EXPECT_NEAR(mesh.signed_distance(centre + 1e-3 * face_normal, nrm, q), 1e-3, 1e-12);
    EXPECT_LT((nrm - face_normal).norm(), 1e-12);
    EXPECT_NEAR(mesh.signed_distance(centre - 1e-3 * face_normal, nrm, q), -1e-3, 1e-12);
  }
  // Cutter head and saw disc with segments: every piece closed, outward, as many as asked.
  for (const MeshData& m : {cutter_head_mesh(6, 0.5, 0.3, 0.15, 0.02, kPi / 4, 0.08, 0.03, 64),
                            saw_disc_mesh(0.3, 0.003, 24, 0.02, 0.01, 0.004, 96)}) {
    const TriangleMesh mesh(m.vertices, m.triangles);
    EXPECT_TRUE(mesh.closed());
    EXPECT_GT(mesh.volume(), 0.0);
  }
  const MeshData head = cutter_head_mesh(6, 0.5, 0.3, 0.15, 0.02, kPi / 4, 0.08, 0.03, 64);
  const double ring = kPi * (0.5 * 0.5 - 0.42 * 0.42) * 0.03 * (64 / (2 * kPi) * std::sin(2 * kPi / 64));
  EXPECT_NEAR(TriangleMesh(head.vertices, head.triangles).volume(), ring + 6 * 0.3 * 0.15 * 0.02, 1e-9);
}

}  // namespace
}  // namespace kerf
