#include "kerf/geometry/tool_generators.hpp"

#include <cmath>
#include <numbers>

#include "kerf/core/error.hpp"
#include "kerf/geometry/surface.hpp"

namespace kerf {

namespace {

constexpr double kPi = std::numbers::pi;

/// Adds vertices and faces; each face is wound so its normal points along a hint (away
/// from the inside of the piece), so generators need not track winding by hand.
class Builder {
 public:
  explicit Builder(MeshData& m) : m_(m) {}
  int vertex(const Vec3& x) {
    m_.vertices.push_back(x);
    return static_cast<int>(m_.vertices.size()) - 1;
  }
  void triangle(int a, int b, int c, const Vec3& outward) {
    const Vec3 &pa = at(a), &pb = at(b), &pc = at(c);
    if ((pb - pa).cross(pc - pa).dot(outward) < 0.0) std::swap(b, c);
    m_.triangles.push_back({a, b, c});
  }
  /// A planar convex polygon (its corners in order), fanned from the first corner;
  /// outward = away from `inside`, a point inside the convex piece.
  void polygon(const std::vector<int>& corners, const Vec3& inside) {
    Vec3 centre = Vec3::Zero();
    for (int c : corners) centre += at(c);
    centre /= static_cast<double>(corners.size());
    for (std::size_t k = 1; k + 1 < corners.size(); ++k)
      triangle(corners[0], corners[k], corners[k + 1], centre - inside);
  }
  /// A convex cuboid from its 8 corners (index bits: s*4 + u*2 + w, as BladeTool).
  void cuboid(const std::array<Vec3, 8>& c) {
    std::array<int, 8> v{};
    Vec3 inside = Vec3::Zero();
    for (std::size_t k = 0; k < 8; ++k) {
      v[k] = vertex(c[k]);
      inside += c[k] / 8.0;
    }
    const int quads[6][4] = {{0, 1, 3, 2}, {4, 6, 7, 5}, {0, 4, 5, 1},
                             {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 5, 7, 3}};
    for (const auto& q : quads)
      polygon({v[static_cast<std::size_t>(q[0])], v[static_cast<std::size_t>(q[1])],
               v[static_cast<std::size_t>(q[2])], v[static_cast<std::size_t>(q[3])]},
              inside);
  }
  /// Quads between two rings of n vertices (ring a[k] .. b[k]), outward from the axis
  /// through `centre` along `axis` (or towards it when `inward`).
  void band(const std::vector<int>& a, const std::vector<int>& b, const Vec3& centre, const Vec3& axis,
            bool inward = false) {
    const std::size_t n = a.size();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t j = (k + 1) % n;
      Vec3 mid = 0.25 * (at(a[k]) + at(a[j]) + at(b[k]) + at(b[j])) - centre;
      mid -= mid.dot(axis) * axis;
      if (inward) mid = -mid;
      triangle(a[k], a[j], b[j], mid);
      triangle(a[k], b[j], b[k], mid);
    }
  }
  /// A fan from `apex` to a ring, facing `outward` (plus the radial part for cones).
  void fan(int apex, const std::vector<int>& ring, const Vec3& outward) {
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3 radial = 0.5 * (at(ring[k]) + at(ring[(k + 1) % n])) - at(apex);
      triangle(apex, ring[k], ring[(k + 1) % n], outward + 1e-3 * (radial - radial.dot(outward) * outward));
    }
  }
  /// n points on the circle of `radius` about `centre` in the plane of unit e1, e2,
  /// starting at angle `start` from e1.
  std::vector<int> ring(const Vec3& centre, const Vec3& e1, const Vec3& e2, double radius, int n,
                        double start = 0.0) {
    std::vector<int> out;
    for (int k = 0; k < n; ++k) {
      const double a = start + 2.0 * kPi * k / n;
      out.push_back(vertex(centre + radius * (std::cos(a) * e1 + std::sin(a) * e2)));
    }
    return out;
  }
  const Vec3& at(int i) const { return m_.vertices[static_cast<std::size_t>(i)]; }

 private:
  MeshData& m_;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(what);
}

}  // namespace

MeshData blade_mesh(const Vec3& edge, double width, double height, double thickness, double angle) {
  const BladeTool blade("", "", 0, edge, width, height, thickness, angle);
  MeshData m;
  Builder(m).cuboid(blade.corners_at(Vec3::Zero()));
  return m;
}

MeshData pick_mesh(PickTip tip, double diameter, double tip_angle, double shank_length, int segments) {
  require(tip_angle > 0.0 && tip_angle < kPi, "the tip angle must lie between 0 and 180 degrees");
  const double r = 0.5 * diameter;
  const double h = r / std::tan(0.5 * tip_angle);  // length of the tip
  MeshData m;
  Builder b(m);
  const Vec3 z = Vec3::UnitZ();
  if (tip == PickTip::Cone) {
    const int apex = b.vertex(Vec3::Zero());
    const auto base = b.ring(h * z, Vec3::UnitX(), Vec3::UnitY(), r, segments);
    const auto top = b.ring((h + shank_length) * z, Vec3::UnitX(), Vec3::UnitY(), r, segments);
    const int cap = b.vertex((h + shank_length) * z);
    b.fan(apex, base, -z);
    b.band(base, top, Vec3::Zero(), z);
    b.fan(cap, top, z);
    return m;
  }
  // Wedge: the chisel edge along y at z = 0, faces to x = -r and x = +r at z = h.
  const Vec3 inside(0.0, 0.0, h + 0.5 * shank_length);
  const int e0 = b.vertex(Vec3(0.0, -r, 0.0)), e1 = b.vertex(Vec3(0.0, r, 0.0));
  int c[2][2][2];  // [x side][y side][0 at z = h, 1 at the top]
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) c[i][j][k] = b.vertex(Vec3(i ? r : -r, j ? r : -r, h + k * shank_length));
  b.polygon({e0, e1, c[1][1][0], c[1][0][0]}, inside);  // front face of the wedge
  b.polygon({e0, e1, c[0][1][0], c[0][0][0]}, inside);  // back face
  for (int j = 0; j < 2; ++j)                           // the two sides
    b.polygon({j ? e1 : e0, c[1][j][0], c[1][j][1], c[0][j][1], c[0][j][0]}, inside);
  for (int i = 0; i < 2; ++i) b.polygon({c[i][0][0], c[i][1][0], c[i][1][1], c[i][0][1]}, inside);
  b.polygon({c[0][0][1], c[1][0][1], c[1][1][1], c[0][1][1]}, inside);  // top
  return m;
}

MeshData pdc_mesh(double diameter, double thickness, double back_rake, double chamfer_width,
                  double chamfer_angle, int segments) {
  const double r = 0.5 * diameter;
  const double depth = chamfer_width > 0.0 ? chamfer_width * std::tan(chamfer_angle) : 0.0;
  require(chamfer_width < r, "the chamfer must be narrower than the cutter's radius");
  require(depth < thickness, "the chamfer must be shallower than the cutter is thick");
  // Face normal n (forwards and, with back rake, down: the body rises behind the face,
  // clear of the cut), up the face e2 (leaning forwards), across e1 = y.
  const Vec3 n(std::cos(back_rake), 0.0, -std::sin(back_rake));
  const Vec3 e1 = Vec3::UnitY(), e2(std::sin(back_rake), 0.0, std::cos(back_rake));
  // Vertex 0 of each ring at angle -pi/2 from e1: the lowest point, the cutting tip.
  const Vec3 face = depth * n + r * e2;  // face centre, so that the tip is the origin
  MeshData m;
  Builder b(m);
  const double start = -0.5 * kPi;
  const int front = b.vertex(face);
  const auto rim = b.ring(face - depth * n, e1, e2, r, segments, start);
  const auto back = b.ring(face - thickness * n, e1, e2, r, segments, start);
  const int rear = b.vertex(face - thickness * n);
  if (depth > 0.0) {
    const auto inner = b.ring(face, e1, e2, r - chamfer_width, segments, start);
    b.fan(front, inner, n);
    const std::size_t nn = inner.size();
    for (std::size_t k = 0; k < nn; ++k) {  // the chamfer band faces forwards and out
      const std::size_t j = (k + 1) % nn;
      Vec3 out = 0.5 * (b.at(rim[k]) + b.at(rim[j])) - face;
      out = out - out.dot(n) * n + n * out.norm();
      b.triangle(inner[k], inner[j], rim[j], out);
      b.triangle(inner[k], rim[j], rim[k], out);
    }
  } else {
    b.fan(front, rim, n);
  }
  b.band(rim, back, face, n);
  b.fan(rear, back, -n);
  return m;
}

MeshData cutter_head_mesh(int blades, double radius, double blade_length, double blade_height,
                          double blade_thickness, double cutting_angle, double ring_width,
                          double ring_thickness, int segments) {
  require(ring_width < radius, "the ring must be narrower than the head's radius");
  require(blade_height * std::sin(cutting_angle) < radius, "the blades reach past the axis");
  MeshData m;
  Builder b(m);
  const Vec3 z = Vec3::UnitZ();
  // Ring: outer and inner walls, bottom and top, wound by their own directions.
  const auto ob = b.ring(-ring_thickness * z, Vec3::UnitX(), Vec3::UnitY(), radius, segments);
  const auto ot = b.ring(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), radius, segments);
  const auto ib = b.ring(-ring_thickness * z, Vec3::UnitX(), Vec3::UnitY(), radius - ring_width, segments);
  const auto it = b.ring(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), radius - ring_width, segments);
  b.band(ob, ot, Vec3::Zero(), z);
  b.band(ib, it, Vec3::Zero(), z, true);
  for (std::size_t k = 0; k < ob.size(); ++k) {
    const std::size_t j = (k + 1) % ob.size();
    b.triangle(ob[k], ob[j], ib[j], -z);
    b.triangle(ob[k], ib[j], ib[k], -z);
    b.triangle(ot[k], ot[j], it[j], z);
    b.triangle(ot[k], it[j], it[k], z);
  }
  // Blades: the BladeTool plate with its axes mapped to (tangent, axis, inward).
  const BladeTool plate("", "", 0, Vec3::Zero(), blade_length, blade_height, blade_thickness, cutting_angle);
  for (int k = 0; k < blades; ++k) {
    const double phi = 2.0 * kPi * k / blades;
    const Vec3 radial(std::cos(phi), std::sin(phi), 0.0), tangent(-std::sin(phi), std::cos(phi), 0.0);
    Mat3 frame;
    frame.col(0) = tangent;
    frame.col(1) = z;
    frame.col(2) = -radial;
    std::array<Vec3, 8> c = plate.corners_at(Vec3::Zero());
    for (Vec3& x : c) x = radius * radial + 0.5 * blade_length * z + frame * x;
    b.cuboid(c);
  }
  return m;
}

MeshData saw_disc_mesh(double diameter, double thickness, int segments, double segment_width,
                       double segment_height, double segment_thickness, int sides) {
  const double r = 0.5 * diameter;
  require(segment_width < diameter, "the segments must be narrower than the disc");
  MeshData m;
  Builder b(m);
  const Vec3 z = Vec3::UnitZ();
  const auto lower = b.ring(-0.5 * thickness * z, Vec3::UnitX(), Vec3::UnitY(), r, sides);
  const auto upper = b.ring(0.5 * thickness * z, Vec3::UnitX(), Vec3::UnitY(), r, sides);
  b.fan(b.vertex(-0.5 * thickness * z), lower, -z);
  b.fan(b.vertex(0.5 * thickness * z), upper, z);
  b.band(lower, upper, Vec3::Zero(), z);
  // Each segment is a block from a quarter of its height inside the rim to its height
  // beyond it, so that it is seated in the disc.
  for (int k = 0; k < segments; ++k) {
    const double phi = 2.0 * kPi * k / segments;
    const Vec3 radial(std::cos(phi), std::sin(phi), 0.0), tangent(-std::sin(phi), std::cos(phi), 0.0);
    std::array<Vec3, 8> c;
    for (int s = 0; s < 2; ++s)
      for (int u = 0; u < 2; ++u)
        for (int w = 0; w < 2; ++w)
          c[static_cast<std::size_t>(4 * s + 2 * u + w)] =
              (r + (u ? segment_height : -0.25 * segment_height)) * radial +
              (w ? 0.5 : -0.5) * segment_width * tangent + (s ? 0.5 : -0.5) * segment_thickness * z;
    b.cuboid(c);
  }
  return m;
}

Mat3 orientation_matrix(const Vec3& degrees) {
  const Vec3 a = degrees * (kPi / 180.0);
  return (Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(a.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

void place(MeshData& mesh, const Vec3& position, const Mat3& rotation, double scale) {
  for (Vec3& v : mesh.vertices) v = position + rotation * (scale * v);
}

}  // namespace kerf
