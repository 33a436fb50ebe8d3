#include "kerf/geometry/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <tuple>

#include "kerf/core/error.hpp"
#include "kerf/geometry/mesh_wear.hpp"

namespace kerf {

namespace {

// A touched edge or vertex whose closest point is a local minimum of the distance, to
// this relative tolerance (a centre exactly over a shared edge stays a contact there).
constexpr double kLocalMinTolerance = 1e-9;
// Touches at the same point to this fraction of the radius are one contact.
constexpr double kSamePoint = 1e-8;

}  // namespace

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
  const int nv = static_cast<int>(vertices_.size());
  if (triangles_.empty()) throw Error("the mesh has no triangles");
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto& tri = triangles_[t];
    for (int k = 0; k < 3; ++k)
      if (tri[static_cast<std::size_t>(k)] < 0 || tri[static_cast<std::size_t>(k)] >= nv)
        throw Error("triangle " + std::to_string(t) + " refers to vertex " +
                    std::to_string(tri[static_cast<std::size_t>(k)]) + ", but there are " +
                    std::to_string(nv));
    const Vec3 &a = vertices_[static_cast<std::size_t>(tri[0])],
               &b = vertices_[static_cast<std::size_t>(tri[1])],
               &c = vertices_[static_cast<std::size_t>(tri[2])];
    const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!((b - a).cross(c - a).norm() > 1e-12 * longest)) {
      std::ostringstream s;
      s.precision(9);
      s << "triangle " << t << " has zero area (vertices (" << a.transpose() << "), (" << b.transpose()
        << "), (" << c.transpose() << "))";
      throw Error(s.str());
    }
  }
  build_topology();
  if (closed_ && volume() < 0.0) {
    for (auto& tri : triangles_) std::swap(tri[1], tri[2]);
    build_topology();
  }
  build_grid();
  bvh_ = TriangleBvh(vertices_, triangles_);
}

void TriangleMesh::build_topology() {
  const std::size_t nt = triangles_.size(), nv = vertices_.size();
  auto vtx = [&](int i) -> const Vec3& { return vertices_[static_cast<std::size_t>(i)]; };
  face_normal_.resize(nt);
  tri_centre_.resize(nt);
  tri_radius_.resize(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = triangles_[t];
    const Vec3 &a = vtx(tri[0]), &b = vtx(tri[1]), &c = vtx(tri[2]);
    face_normal_[t] = (b - a).cross(c - a).normalized();
    tri_centre_[t] = (a + b + c) / 3.0;
    tri_radius_[t] =
        std::sqrt(std::max({(a - tri_centre_[t]).squaredNorm(), (b - tri_centre_[t]).squaredNorm(),
                            (c - tri_centre_[t]).squaredNorm()}));
  }
  // Edges: one per vertex pair, in (lower, higher) order.
  std::vector<std::tuple<int, int, std::uint32_t, int>> sides;  // (lo, hi, triangle, corner)
  sides.reserve(3 * nt);
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles_[t][static_cast<std::size_t>(k)],
                b = triangles_[t][static_cast<std::size_t>((k + 1) % 3)];
      sides.emplace_back(std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t), k);
    }
  std::sort(sides.begin(), sides.end());
  edges_.clear();
  tri_edges_.assign(nt, {0, 0, 0});
  edge_tri_start_.assign(1, 0);
  edge_tri_.clear();
  edge_inward_.clear();
  closed_ = true;
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    const auto [a, b, t0, k0] = sides[i];
    const std::size_t e = edges_.size();
    edges_.push_back({a, b});
    const Vec3 axis = (vtx(b) - vtx(a)).normalized();
    for (; j < sides.size() && std::get<0>(sides[j]) == a && std::get<1>(sides[j]) == b; ++j) {
      const auto [la, lb, t, k] = sides[j];
      tri_edges_[t][static_cast<std::size_t>(k)] = static_cast<int>(e);
      const int other = triangles_[t][static_cast<std::size_t>((k + 2) % 3)];
      const Vec3 d = vtx(other) - vtx(a);
      edge_tri_.push_back(t);
      edge_inward_.push_back((d - d.dot(axis) * axis).normalized());
    }
    if (j - i != 2) closed_ = false;
    edge_tri_start_.push_back(static_cast<std::uint32_t>(edge_tri_.size()));
    i = j;
  }
  edge_normal_.assign(edges_.size(), Vec3::Zero());
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    for (std::uint32_t k = edge_tri_start_[e]; k < edge_tri_start_[e + 1]; ++k)
      edge_normal_[e] += face_normal_[edge_tri_[k]];
    const double n = edge_normal_[e].norm();
    edge_normal_[e] = n > 0.0 ? Vec3(edge_normal_[e] / n) : face_normal_[edge_tri_[edge_tri_start_[e]]];
  }
  // Vertex neighbours through the edges, and the angle-weighted pseudo-normals.
  std::vector<std::vector<Vec3>> dirs(nv);
  for (const auto& [a, b] : edges_) {
    const Vec3 d = (vtx(b) - vtx(a)).normalized();
    dirs[static_cast<std::size_t>(a)].push_back(d);
    dirs[static_cast<std::size_t>(b)].push_back(-d);
  }
  vertex_nbr_start_.assign(1, 0);
  vertex_dir_.clear();
  for (const auto& d : dirs) {
    vertex_dir_.insert(vertex_dir_.end(), d.begin(), d.end());
    vertex_nbr_start_.push_back(static_cast<std::uint32_t>(vertex_dir_.size()));
  }
  vertex_tri_start_.assign(nv + 1, 0);
  for (const auto& tri : triangles_)
    for (const int v : tri) ++vertex_tri_start_[static_cast<std::size_t>(v) + 1];
  std::partial_sum(vertex_tri_start_.begin(), vertex_tri_start_.end(), vertex_tri_start_.begin());
  vertex_tri_.resize(vertex_tri_start_.back());
  {
    std::vector<std::uint32_t> next(vertex_tri_start_.begin(), vertex_tri_start_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
      for (const int v : triangles_[t])
        vertex_tri_[next[static_cast<std::size_t>(v)]++] = static_cast<std::uint32_t>(t);
  }
  vertex_normal_.assign(nv, Vec3::Zero());
  for (std::size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const auto& tri = triangles_[t];
      const Vec3& p = vtx(tri[static_cast<std::size_t>(k)]);
      const Vec3 u = (vtx(tri[static_cast<std::size_t>((k + 1) % 3)]) - p).normalized();
      const Vec3 w = (vtx(tri[static_cast<std::size_t>((k + 2) % 3)]) - p).normalized();
      const double angle = std::acos(std::clamp(u.dot(w), -1.0, 1.0));
      vertex_normal_[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])] += angle * face_normal_[t];
    }
  for (Vec3& n : vertex_normal_) {
    const double len = n.norm();
    if (len > 0.0) n /= len;
  }
}

void TriangleMesh::build_grid() {
  lo_ = hi_ = vertices_.front();
  for (const Vec3& v : vertices_) {
    lo_ = lo_.cwiseMin(v);
    hi_ = hi_.cwiseMax(v);
  }
  const double diag = (hi_ - lo_).norm();
  const Vec3 pad = Vec3::Constant(1e-9 * diag + 1e-12);
  lo_ -= pad;
  hi_ += pad;
  const Vec3 extent = hi_ - lo_;
  // Cells about the size of a triangle, at most 128 a side and a few per triangle.
  double size = 0.0;
  for (const auto& tri : triangles_) {
    Vec3 a = vertices_[static_cast<std::size_t>(tri[0])], b = a;
    for (int k = 1; k < 3; ++k) {
      a = a.cwiseMin(vertices_[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])]);
      b = b.cwiseMax(vertices_[static_cast<std::size_t>(tri[static_cast<std::size_t>(k)])]);
    }
    size += (b - a).maxCoeff();
  }
  size = std::max(size / static_cast<double>(triangles_.size()), extent.maxCoeff() / 128.0);
  const double max_cells = 8.0 * static_cast<double>(triangles_.size()) + 64.0;
  for (;;) {
    double cells = 1.0;
    for (int d = 0; d < 3; ++d) {
      dims_[static_cast<std::size_t>(d)] = std::clamp(static_cast<int>(std::ceil(extent[d] / size)), 1, 128);
      cells *= dims_[static_cast<std::size_t>(d)];
    }
    if (cells <= max_cells) break;
    size *= 1.25;
  }
  for (int d = 0; d < 3; ++d) cell_[d] = extent[d] / dims_[static_cast<std::size_t>(d)];
  const std::size_t n_cells = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  auto index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * dims_[1] + static_cast<std::size_t>(j)) * dims_[0] +
           static_cast<std::size_t>(i);
  };
  std::vector<std::vector<std::uint32_t>> cells(n_cells);
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    Vec3 a = vertices_[static_cast<std::size_t>(triangles_[t][0])], b = a;
    for (int k = 1; k < 3; ++k) {
      a = a.cwiseMin(vertices_[static_cast<std::size_t>(triangles_[t][static_cast<std::size_t>(k)])]);
      b = b.cwiseMax(vertices_[static_cast<std::size_t>(triangles_[t][static_cast<std::size_t>(k)])]);
    }
    const auto c0 = cell_of(a), c1 = cell_of(b);
    for (int k = c0[2]; k <= c1[2]; ++k)
      for (int j = c0[1]; j <= c1[1]; ++j)
        for (int i = c0[0]; i <= c1[0]; ++i) cells[index(i, j, k)].push_back(static_cast<std::uint32_t>(t));
  }
  cell_start_.assign(1, 0);
  cell_tri_.clear();
  for (const auto& c : cells) {
    cell_tri_.insert(cell_tri_.end(), c.begin(), c.end());
    cell_start_.push_back(static_cast<std::uint32_t>(cell_tri_.size()));
  }
}

std::array<int, 3> TriangleMesh::cell_of(const Vec3& x) const {
  std::array<int, 3> c{};
  for (int d = 0; d < 3; ++d) {
    const double u = std::floor((x[d] - lo_[d]) / cell_[d]);
    const double top = dims_[static_cast<std::size_t>(d)] - 1;
    c[static_cast<std::size_t>(d)] = static_cast<int>(std::clamp(u, 0.0, top));
  }
  return c;
}

double TriangleMesh::volume() const {
  double v = 0.0;
  for (const auto& t : triangles_)
    v += vertices_[static_cast<std::size_t>(t[0])].dot(
        vertices_[static_cast<std::size_t>(t[1])].cross(vertices_[static_cast<std::size_t>(t[2])]));
  return v / 6.0;
}

double TriangleMesh::triangle_area(std::size_t t) const {
  const auto& tri = triangles_[t];
  const Vec3& p = vertices_[static_cast<std::size_t>(tri[0])];
  return 0.5 * (vertices_[static_cast<std::size_t>(tri[1])] - p)
                   .cross(vertices_[static_cast<std::size_t>(tri[2])] - p)
                   .norm();
}

double TriangleMesh::area() const {
  double a = 0.0;
  for (std::size_t t = 0; t < triangles_.size(); ++t) a += triangle_area(t);
  return a;
}

int TriangleMesh::feature_vertices(std::int32_t feature, int out[3]) const {
  const auto f = static_cast<std::size_t>(feature);
  if (f < triangles_.size()) {
    for (int k = 0; k < 3; ++k) out[k] = triangles_[f][static_cast<std::size_t>(k)];
    return 3;
  }
  if (f < triangles_.size() + edges_.size()) {
    const auto& e = edges_[f - triangles_.size()];
    out[0] = e[0];
    out[1] = e[1];
    return 2;
  }
  out[0] = static_cast<int>(f - triangles_.size() - edges_.size());
  return 1;
}

bool TriangleMesh::features_adjacent(std::int32_t a, std::int32_t b) const {
  if (a == b) return true;
  int va[3], vb[3];
  const int na = feature_vertices(a, va), nb = feature_vertices(b, vb);
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j)
      if (va[i] == vb[j]) return true;
  return false;
}

Vec3 TriangleMesh::closest_on_triangle(const Vec3& p, std::size_t t, std::int32_t& feature) const {
  // Ericson, Real-Time Collision Detection, 5.1.5, with the feature of the answer.
  const auto& tri = triangles_[t];
  const Vec3 &a = vertices_[static_cast<std::size_t>(tri[0])],
             &b = vertices_[static_cast<std::size_t>(tri[1])],
             &c = vertices_[static_cast<std::size_t>(tri[2])];
  const auto vertex = [&](int k) {
    return vertex_feature(static_cast<std::size_t>(tri[static_cast<std::size_t>(k)]));
  };
  const auto edge = [&](int k) {
    return edge_feature(static_cast<std::size_t>(tri_edges_[t][static_cast<std::size_t>(k)]));
  };
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    feature = vertex(0);
    return a;
  }
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    feature = vertex(1);
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    feature = edge(0);
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    feature = vertex(2);
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    feature = edge(2);
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    feature = edge(1);
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  feature = static_cast<std::int32_t>(t);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

Vec3 TriangleMesh::pseudo_normal(std::int32_t feature) const {
  const auto f = static_cast<std::size_t>(feature);
  if (f < triangles_.size()) return face_normal_[f];
  if (f < triangles_.size() + edges_.size()) return edge_normal_[f - triangles_.size()];
  return vertex_normal_[f - triangles_.size() - edges_.size()];
}

double TriangleMesh::triangle_distance(const Vec3& c, std::size_t t) const {
  std::int32_t f = 0;
  return (c - closest_on_triangle(c, t, f)).norm();
}

void TriangleMesh::triangles_near(const Vec3& c, double reach, std::vector<std::uint32_t>& out) const {
  for (int d = 0; d < 3; ++d)
    if (c[d] - reach > hi_[d] || c[d] + reach < lo_[d]) return;
  const std::size_t first = out.size();
  const auto c0 = cell_of(c - Vec3::Constant(reach)), c1 = cell_of(c + Vec3::Constant(reach));
  for (int k = c0[2]; k <= c1[2]; ++k)
    for (int j = c0[1]; j <= c1[1]; ++j)
      for (int i = c0[0]; i <= c1[0]; ++i) {
        const std::size_t cell =
            (static_cast<std::size_t>(k) * dims_[1] + static_cast<std::size_t>(j)) * dims_[0] +
            static_cast<std::size_t>(i);
        for (std::uint32_t m = cell_start_[cell]; m < cell_start_[cell + 1]; ++m) out.push_back(cell_tri_[m]);
      }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(first), out.end()), out.end());
  const auto keep_end = std::remove_if(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
                                       [&](std::uint32_t t) { return !(triangle_distance(c, t) < reach); });
  out.erase(keep_end, out.end());
}

double TriangleMesh::signed_distance(const Vec3& c, Vec3& normal, Vec3& point) const {
  double best2 = INFINITY;
  std::int32_t best_feature = -1;
  std::uint32_t best_triangle = 0;
  Vec3 best_point = Vec3::Zero();
  // Rounding of the boxes against the triangles' closest points, far below any length
  // of the mesh: a triangle tied with the nearest is still visited.
  const double tolerance = 1e-12 * ((hi_ - lo_).maxCoeff() + c.cwiseAbs().maxCoeff());
  bvh_.search(c, tolerance, [&](std::uint32_t t) {
    std::int32_t f = 0;
    const Vec3 q = closest_on_triangle(c, t, f);
    const double d2 = (c - q).squaredNorm();
    // Ties go to the lower feature, then (a shared edge or vertex, its point rounded
    // apart by each triangle) to the lower triangle: the answer is not the search order's.
    if (d2 < best2 || (d2 == best2 && (f < best_feature || (f == best_feature && t < best_triangle)))) {
      best2 = d2;
      best_feature = f;
      best_triangle = t;
      best_point = q;
    }
    return best2;
  });
  point = best_point;
  const Vec3 pn = pseudo_normal(best_feature);
  const Vec3 w = c - best_point;
  const double dist = std::sqrt(best2);
  const double sign = w.dot(pn) < 0.0 ? -1.0 : 1.0;
  normal = dist > 0.0 ? Vec3(sign * w / dist) : pn;
  return sign * dist;
}

void TriangleMesh::contacts(const Vec3& c, double r, std::span<const std::uint32_t> candidates,
                            MeshScratch& scratch, std::vector<MeshContact>& out) const {
  out.clear();
  auto& touches = scratch.touches;
  touches.clear();
  const double r2 = r * r;
  const auto n_tri = static_cast<std::int32_t>(triangles_.size());
  const auto n_edge = static_cast<std::int32_t>(edges_.size());
  // A feature that is a local minimum of the distance over the mesh is the nearest
  // point of each of its triangles (the distance is convex on a triangle), so the
  // nearest feature of every candidate triangle is all there is to test.
  for (const std::uint32_t t : candidates) {
    const double reach = r + tri_radius_[t];
    if ((c - tri_centre_[t]).squaredNorm() >= reach * reach) continue;
    std::int32_t f = 0;
    const Vec3 q = closest_on_triangle(c, t, f);
    if (!((c - q).squaredNorm() < r2)) continue;
    bool seen = false;
    for (const MeshContact& k : touches) seen = seen || k.feature == f;
    if (seen) continue;
    if (f < n_tri) {
      // The plane's own formula, so that a face hit gives a plane wall's force.
      const Vec3& n = face_normal_[t];
      const double d = (c - vertices_[static_cast<std::size_t>(triangles_[t][0])]).dot(n);
      if (closed_ && !(d > 0.0)) continue;  // a solid's face acts from outside only
      touches.push_back({f, std::abs(d), d < 0.0 ? Vec3(-n) : n, c - d * n});
      continue;
    }
    touches.push_back({f, 0.0, Vec3::Zero(), q});
  }
  // Edges and vertices: the point from the feature itself (the same whichever triangle
  // found it), then the local-minimum test.
  std::size_t kept = 0;
  for (std::size_t k = 0; k < touches.size(); ++k) {
    MeshContact m = touches[k];
    if (m.feature >= n_tri) {
      std::span<const Vec3> away;  // directions along which the distance must not fall
      Vec3 pn;
      if (m.feature < n_tri + n_edge) {
        const auto e = static_cast<std::size_t>(m.feature - n_tri);
        const Vec3& p0 = vertices_[static_cast<std::size_t>(edges_[e][0])];
        const Vec3 ev = vertices_[static_cast<std::size_t>(edges_[e][1])] - p0;
        const double s = (c - p0).dot(ev) / ev.squaredNorm();
        m.point = p0 + s * ev;
        away = std::span<const Vec3>(edge_inward_.data() + edge_tri_start_[e],
                                     edge_tri_start_[e + 1] - edge_tri_start_[e]);
        pn = edge_normal_[e];
      } else {
        const auto v = static_cast<std::size_t>(m.feature - n_tri - n_edge);
        away = std::span<const Vec3>(vertex_dir_.data() + vertex_nbr_start_[v],
                                     vertex_nbr_start_[v + 1] - vertex_nbr_start_[v]);
        pn = vertex_normal_[v];
      }
      const Vec3 w = c - m.point;
      const double dist2 = w.squaredNorm();
      if (!(dist2 < r2)) continue;
      m.distance = std::sqrt(dist2);
      if (closed_ && !(w.dot(pn) > 0.0)) continue;
      bool local_min = true;
      for (const Vec3& u : away) local_min = local_min && !(w.dot(u) > kLocalMinTolerance * m.distance);
      if (!local_min) continue;
      m.normal = m.distance > 0.0 ? Vec3(w / m.distance) : pn;
    }
    touches[kept++] = m;
  }
  touches.resize(kept);
  // Faces before edges before vertices, each ascending; of touches at one point the
  // first is kept.
  std::sort(touches.begin(), touches.end(),
            [](const MeshContact& a, const MeshContact& b) { return a.feature < b.feature; });
  const double same2 = kSamePoint * kSamePoint * r2;
  for (const MeshContact& t : touches) {
    bool seen = false;
    for (const MeshContact& k : out) seen = seen || (k.point - t.point).squaredNorm() <= same2;
    if (!seen) out.push_back(t);
  }
}

MeshTool::MeshTool(std::string name, std::string key_path, int material,
                   std::shared_ptr<const TriangleMesh> mesh, const Vec3& reference, std::string what)
    : Surface(std::move(name), std::move(key_path), material, true),
      mesh_(std::move(mesh)),
      reference_(reference),
      what_(std::move(what)) {}

MeshTool::~MeshTool() = default;

void MeshTool::enable_wear(const WearSpec& spec) { wear_ = std::make_unique<MeshWear>(*mesh_, spec); }

double MeshTool::signed_distance(const Vec3& c, const Vec3& offset, Vec3& normal, Vec3& point) const {
  const double d = mesh_->signed_distance(c - offset, normal, point);
  point += offset;
  return d;
}

void MeshTool::triangulate_at(const Vec3& offset, std::vector<Vec3>& points,
                              std::vector<std::array<int, 3>>& tris) const {
  const int base = static_cast<int>(points.size());
  for (const Vec3& v : mesh_->vertices()) points.push_back(v + offset);
  for (const auto& t : mesh_->triangles()) tris.push_back({base + t[0], base + t[1], base + t[2]});
}

double MeshTool::reach_from_axis(const Vec3& centre, const Vec3& axis) const {
  double reach = 0.0;
  for (const Vec3& v : mesh_->vertices()) {
    const Vec3 r = v - centre;
    reach = std::max(reach, (r - r.dot(axis) * axis).norm());
  }
  return reach;
}

std::string MeshTool::describe() const {
  std::ostringstream s;
  s << what_ << ", " << mesh_->n_triangles() << " triangles" << (mesh_->closed() ? " (closed)" : " (open)")
    << ", reference point (" << pose().apply(reference_).transpose() << ")";
  return s.str();
}

}  // namespace kerf
