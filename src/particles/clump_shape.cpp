#include "kerf/particles/clump_shape.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

#include "kerf/core/error.hpp"

namespace kerf {

namespace {

/// Moments of z over [a, b]: the integrals of 1, z and z^2.
struct ChordMoments {
  double m0 = 0.0, m1 = 0.0, m2 = 0.0;
  void add(double a, double b) {
    m0 += b - a;
    m1 += 0.5 * (b * b - a * a);
    m2 += (b * b * b - a * a * a) / 3.0;
  }
};

}  // namespace

MassProperties union_mass_properties(const SphereUnion& shape, int n) {
  if (shape.centres.empty() || shape.centres.size() != shape.radii.size() || n < 2)
    throw Error("union_mass_properties: needs at least one sphere, one radius per centre and n >= 2");
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (std::size_t k = 0; k < shape.centres.size(); ++k) {
    lo = lo.cwiseMin(shape.centres[k] - Vec3::Constant(shape.radii[k]));
    hi = hi.cwiseMax(shape.centres[k] + Vec3::Constant(shape.radii[k]));
  }
  const double hx = (hi.x() - lo.x()) / n, hy = (hi.y() - lo.y()) / n;
  // Raw moments: integrals of 1, x, y, z, x^2, y^2, z^2, xy, xz, yz over the union.
  double s0 = 0, sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
  std::vector<std::pair<double, double>> chords;
  for (int i = 0; i < n; ++i) {
    const double x = lo.x() + (i + 0.5) * hx;
    for (int j = 0; j < n; ++j) {
      const double y = lo.y() + (j + 0.5) * hy;
      chords.clear();
      for (std::size_t k = 0; k < shape.centres.size(); ++k) {
        const Vec3& c = shape.centres[k];
        const double h2 =
            shape.radii[k] * shape.radii[k] - (x - c.x()) * (x - c.x()) - (y - c.y()) * (y - c.y());
        if (h2 > 0.0) chords.emplace_back(c.z() - std::sqrt(h2), c.z() + std::sqrt(h2));
      }
      if (chords.empty()) continue;
      std::sort(chords.begin(), chords.end());
      ChordMoments m;
      double a = chords[0].first, b = chords[0].second;
      for (std::size_t k = 1; k < chords.size(); ++k) {
        if (chords[k].first > b) {
          m.add(a, b);
          a = chords[k].first;
        }
        b = std::max(b, chords[k].second);
      }
      m.add(a, b);
      const double w = hx * hy;
      s0 += w * m.m0;
      sx += w * x * m.m0;
      sy += w * y * m.m0;
      sz += w * m.m1;
      sxx += w * x * x * m.m0;
      syy += w * y * y * m.m0;
      szz += w * m.m2;
      sxy += w * x * y * m.m0;
      sxz += w * x * m.m1;
      syz += w * y * m.m1;
    }
  }
  MassProperties out;
  out.volume = s0;
  const Vec3 c(sx / s0, sy / s0, sz / s0);
  out.centroid = c;
  // Second moments about the centroid, then I = tr(S) 1 - S.
  Mat3 S;
  S(0, 0) = sxx - s0 * c.x() * c.x();
  S(1, 1) = syy - s0 * c.y() * c.y();
  S(2, 2) = szz - s0 * c.z() * c.z();
  S(0, 1) = S(1, 0) = sxy - s0 * c.x() * c.y();
  S(0, 2) = S(2, 0) = sxz - s0 * c.x() * c.z();
  S(1, 2) = S(2, 1) = syz - s0 * c.y() * c.z();
  out.inertia = S.trace() * Mat3::Identity() - S;
  return out;
}

ClumpTemplate clump_template(const SphereUnion& shape, int n) {
  const MassProperties mp = union_mass_properties(shape, n);
  Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia);
  Mat3 axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);  // a rotation, not a reflection
  ClumpTemplate t;
  double bound = 0.0;
  for (std::size_t k = 0; k < shape.centres.size(); ++k) {
    const Vec3 off = axes.transpose() * (shape.centres[k] - mp.centroid);
    t.offsets.push_back(off);
    t.radii.push_back(shape.radii[k]);
    bound = std::max(bound, off.norm() + shape.radii[k]);
  }
  for (auto& o : t.offsets) o /= bound;
  for (auto& r : t.radii) r /= bound;
  t.volume = mp.volume / (bound * bound * bound);
  t.inertia = eig.eigenvalues() / std::pow(bound, 5);
  return t;
}

SphereUnion tetrahedral_clump(double spacing) {
  // Corners of a regular tetrahedron with edge 2 sqrt(2): alternate corners of a cube.
  const double edge = 2.0 * spacing;  // unit radius: the edge is spacing x diameter
  const double s = edge / (2.0 * std::sqrt(2.0));
  SphereUnion u;
  u.centres = {Vec3(s, s, s), Vec3(s, -s, -s), Vec3(-s, s, -s), Vec3(-s, -s, s)};
  u.radii.assign(4, 1.0);
  return u;
}

}  // namespace kerf
