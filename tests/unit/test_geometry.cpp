// Unit tests of the rigid surfaces: PlaneWall and BladeTool signed distances, contact
// points and normals, and their prescribed motion. The blade is checked against a
// brute-force distance to an axis-aligned box: at 90 degrees it is one, and a tilted
// blade is the same box rotated about y, so rotating the query point must give the same
// answer rotated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "kerf/geometry/surface.hpp"

namespace kerf {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;  // lengths here are O(0.1 m): a few ulps

struct Nearest {
  double distance;
  Vec3 normal, point;
};

Nearest query(const Surface& s, const Vec3& c) {
  Nearest r{};
  r.distance = s.signed_distance(c, r.normal, r.point);
  return r;
}

/// Signed distance to the axis-aligned box [lo, hi] (negative inside), written
/// independently of the code: outside, the distance to the clamped point; inside, minus
/// the distance to the nearest face.
Nearest box_distance(const Vec3& c, const Vec3& lo, const Vec3& hi) {
  const Vec3 clamped = c.cwiseMax(lo).cwiseMin(hi);
  if ((clamped - c).norm() > 0.0) return {(c - clamped).norm(), (c - clamped).normalized(), clamped};
  Nearest best{-INFINITY, Vec3::Zero(), c};
  for (int a = 0; a < 3; ++a) {
    for (const double sign : {-1.0, 1.0}) {
      const double depth = sign < 0 ? c[a] - lo[a] : hi[a] - c[a];
      if (-depth > best.distance) {
        best.distance = -depth;
        best.normal = sign * Vec3::Unit(a);
        best.point = c;
        best.point[a] = sign < 0 ? lo[a] : hi[a];
      }
    }
  }
  return best;
}

void expect_same(const Nearest& got, const Nearest& ref, const std::string& what) {
  EXPECT_NEAR(got.distance, ref.distance, kTol) << what;
  EXPECT_LT((got.normal - ref.normal).norm(), 1e-9) << what;  // 1/dist amplifies rounding
  EXPECT_LT((got.point - ref.point).norm(), kTol) << what;
}

// A blade standing upright: the working face looks along +x and the plate fills
// x in [ex - t, ex], y in [ey - w/2, ey + w/2], z in [ez, ez + h].
constexpr double kW = 0.2, kH = 0.1, kT = 0.02;
const Vec3 kEdge(0.3, -0.05, 0.01);
const Vec3 kLo = kEdge + Vec3(-kT, -0.5 * kW, 0.0);
const Vec3 kHi = kEdge + Vec3(0.0, 0.5 * kW, kH);

BladeTool upright_blade() { return BladeTool("blade", "tools[0]", 0, kEdge, kW, kH, kT, 0.5 * kPi); }

TEST(PlaneWall, NormalIsNormalisedAndDistanceSigned) {
  const Vec3 p0(0.1, 0.2, 0.3);
  const PlaneWall wall("floor", "walls[0]", 0, p0, Vec3(2.0, 4.0, 4.0));  // |n| = 6
  const Vec3 n_ref = Vec3(1.0, 2.0, 2.0) / 3.0;
  for (const double d : {0.05, -0.02, 0.0}) {
    // A point d along the normal from an arbitrary in-plane point.
    const Vec3 in_plane = p0 + Vec3(2.0, -1.0, 0.0) * 0.1;  // (2,-1,0) is orthogonal to n
    const Nearest r = query(wall, in_plane + d * n_ref);
    EXPECT_NEAR(r.distance, d, kTol);
    EXPECT_NEAR(r.normal.norm(), 1.0, kTol);
    EXPECT_LT((r.normal - n_ref).norm(), kTol);
    EXPECT_LT((r.point - in_plane).norm(), kTol);
  }
}

TEST(PlaneWall, MovesWithItsVelocity) {
  PlaneWall wall("lid", "walls[1]", 0, Vec3(0, 0, 1.0), Vec3(0, 0, -1.0));
  wall.set_kinematics(Kinematics{Vec3(0.0, 0.3, -0.5)});
  const Vec3 c(0.2, 0.1, 0.4);
  EXPECT_NEAR(query(wall, c).distance, 0.6, kTol);
  wall.set_time(0.4);  // the plane is now at z = 0.8; the in-plane motion changes nothing
  EXPECT_NEAR(query(wall, c).distance, 0.4, kTol);
  EXPECT_LT((wall.reference_point() - Vec3(0.0, 0.12, 0.8)).norm(), kTol);
  EXPECT_TRUE(wall.velocity_at(c) == Vec3(0.0, 0.3, -0.5));
}

TEST(BladeTool, UprightCornersSpanTheBox) {
  const BladeTool blade = upright_blade();
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const Vec3& c : blade.corners()) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
    // Every corner is a vertex of the box: each coordinate sits on a face.
    for (int a = 0; a < 3; ++a)
      EXPECT_TRUE(std::abs(c[a] - kLo[a]) < kTol || std::abs(c[a] - kHi[a]) < kTol) << a;
  }
  EXPECT_LT((lo - kLo).norm(), kTol);
  EXPECT_LT((hi - kHi).norm(), kTol);
}

TEST(BladeTool, UprightFacesEdgesCornersAndInside) {
  const BladeTool blade = upright_blade();
  const Vec3 mid = 0.5 * (kLo + kHi);
  struct Case {
    const char* what;
    Vec3 c;
    double distance;
    Vec3 normal;
  };
  const double d = 0.01;
  const Vec3 diag = Vec3(1.0, 1.0, 1.0).normalized();
  const Vec3 edge_dir = Vec3(1.0, 0.0, -1.0).normalized();
  const Case cases[] = {
      {"in front of the working face", Vec3(kHi.x() + d, mid.y(), mid.z()), d, Vec3::UnitX()},
      {"behind the plate", Vec3(kLo.x() - d, mid.y(), mid.z()), d, -Vec3::UnitX()},
      {"above the top", Vec3(mid.x(), mid.y(), kHi.z() + d), d, Vec3::UnitZ()},
      {"beside the plate", Vec3(mid.x(), kLo.y() - d, mid.z()), d, -Vec3::UnitY()},
      {"below the cutting edge, diagonally", Vec3(kHi.x(), mid.y(), kLo.z()) + d * edge_dir, d, edge_dir},
      {"off the top corner", kHi + d * diag, d, diag},
      {"inside, nearest the working face", Vec3(kHi.x() - 0.2 * kT, mid.y(), mid.z()), -0.2 * kT,
       Vec3::UnitX()},
      {"inside, nearest the back", Vec3(kLo.x() + 0.1 * kT, mid.y(), mid.z()), -0.1 * kT, -Vec3::UnitX()},
      {"inside, nearest the cutting edge", Vec3(mid.x(), mid.y(), kLo.z() + 0.05 * kT), -0.05 * kT,
       -Vec3::UnitZ()},
  };
  for (const Case& k : cases) {
    const Nearest r = query(blade, k.c);
    EXPECT_NEAR(r.distance, k.distance, kTol) << k.what;
    EXPECT_LT((r.normal - k.normal).norm(), 1e-9) << k.what;
    EXPECT_NEAR(r.normal.norm(), 1.0, kTol) << k.what;
    // The contact point is where the distance is measured from, along the normal.
    EXPECT_LT((k.c - (r.point + r.distance * r.normal)).norm(), kTol) << k.what;
    expect_same(r, box_distance(k.c, kLo, kHi), k.what);
  }
}

TEST(BladeTool, UprightMatchesBruteForceBoxDistance) {
  const BladeTool blade = upright_blade();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const Vec3 mid = 0.5 * (kLo + kHi);
  for (int k = 0; k < 500; ++k) {
    const Vec3 c = mid + Vec3(u(rng), 1.5 * u(rng), u(rng));
    expect_same(query(blade, c), box_distance(c, kLo, kHi), "random point " + std::to_string(k));
  }
}

TEST(BladeTool, TiltedIsTheUprightBladeRotated) {
  // A blade at angle a is the upright one rotated about y (through the edge) by a - 90 deg:
  // that maps the upright face normal +x onto (sin a, 0, cos a), as documented.
  const BladeTool upright = upright_blade();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.12, 0.12);
  for (const double deg : {30.0, 45.0, 70.0}) {
    const double a = deg * kPi / 180.0;
    const BladeTool tilted("blade", "tools[0]", 0, kEdge, kW, kH, kT, a);
    const Mat3 rot = Eigen::AngleAxisd(a - 0.5 * kPi, Vec3::UnitY()).toRotationMatrix();
    ASSERT_LT((rot * Vec3::UnitX() - Vec3(std::sin(a), 0, std::cos(a))).norm(), kTol);
    for (int k = 0; k < 200; ++k) {
      const Vec3 local = Vec3(u(rng), 1.5 * u(rng), u(rng)) + Vec3(-0.5 * kT, 0.0, 0.5 * kH);
      const Nearest ref = query(upright, kEdge + local);
      const Nearest got = query(tilted, kEdge + rot * local);
      EXPECT_NEAR(got.distance, ref.distance, kTol) << deg << " deg, point " << k;
      EXPECT_LT((got.normal - rot * ref.normal).norm(), 1e-9) << deg << " deg, point " << k;
      EXPECT_LT((got.point - (kEdge + rot * (ref.point - kEdge))).norm(), kTol) << deg << " deg, point " << k;
    }
  }
}

TEST(BladeTool, MovesWithItsVelocityAfterSetTime) {
  BladeTool blade = upright_blade();
  const Vec3 vel(0.5, 0.0, -0.1);
  blade.set_kinematics(Kinematics{vel});
  const auto at_rest = blade.corners();
  // Points that start in front of the face; the second ends up inside the plate at t = 0.08.
  for (const Vec3& c : {Vec3(0.37, 0.0, 0.047), Vec3(0.332, -0.02, 0.05)}) {
    for (const double t : {0.03, 0.08, 0.0}) {
      blade.set_time(t);
      const Vec3 shift = vel * t;
      // Moving the blade by s is the same as moving the point by -s, then moving the
      // nearest point back by s.
      const Nearest ref = box_distance(c - shift, kLo, kHi);
      const Nearest got = query(blade, c);
      EXPECT_NEAR(got.distance, ref.distance, kTol) << "t " << t;
      EXPECT_LT((got.normal - ref.normal).norm(), 1e-9) << "t " << t;
      EXPECT_LT((got.point - (ref.point + shift)).norm(), kTol) << "t " << t;
      EXPECT_LT((blade.reference_point() - (kEdge + shift)).norm(), kTol) << "t " << t;
      const auto moved = blade.corners();
      for (std::size_t k = 0; k < moved.size(); ++k)
        EXPECT_LT((moved[k] - (at_rest[k] + shift)).norm(), kTol) << "t " << t << ", corner " << k;
      EXPECT_TRUE(blade.velocity_at(got.point) == vel);
    }
  }
  // The pose is formed from t, not integrated: back at t = 0.08 after visiting other times.
  blade.set_time(0.08);
  EXPECT_LT(query(blade, Vec3(0.332, -0.02, 0.05)).distance, 0.0);
}

}  // namespace
}  // namespace kerf
