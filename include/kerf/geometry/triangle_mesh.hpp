#pragma once
// Tools as triangle meshes: the mesh with shared vertices and its topology (edges, the
// triangles of each edge, the neighbours of each vertex), a uniform grid that finds the
// triangles near a point and a tree that finds the nearest one, sphere-mesh contacts
// without double counting, and MeshTool, the Surface a mesh becomes. Everything here
// works in the rest frame (the mesh as placed at t = 0); the tool's pose maps particles
// into it and the answers back.
//
// Features. Every contact is with one feature of the mesh: a face (the inside of a
// triangle), an edge (the inside of a segment shared by the triangles around it) or a
// vertex. Feature ids: triangle t -> t; edge e -> n_triangles + e; vertex v ->
// n_triangles + n_edges + v.
//
// The contact rule (doc/physics.md "Mesh tools"). A sphere touches a feature when the
// closest point of the feature is nearer than its radius. A touched feature is a contact
// only if that closest point is a local minimum of the distance over the mesh: always
// for a face; for an edge, if the centre does not lie over any triangle of the edge
// ((c - q) . u <= 0 for the in-plane direction u from the edge into each of its
// triangles); for a vertex, if (c - v) . (w - v) <= 0 for every neighbour w. Each feature
// is one contact however many triangles share it, and touches that remain at the same
// point (to 1e-8 r: rounding at a shared edge or vertex) are one contact, the face kept
// before the edge before the vertex. So a sphere on a flat mesh of many triangles has
// exactly one contact, the plane's; on a convex edge or corner one; in a concave corner
// one per face it presses on.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "kerf/geometry/surface.hpp"
#include "kerf/geometry/triangle_bvh.hpp"

namespace kerf {

/// One contact of a sphere with a mesh, in the rest frame.
struct MeshContact {
  std::int32_t feature = -1;
  double distance = 0.0;       ///< |centre - point| (>= 0)
  Vec3 normal = Vec3::Zero();  ///< unit, from the mesh towards the centre
  Vec3 point = Vec3::Zero();   ///< the closest point of the feature
};

/// Reusable buffers of the contact search (one per force loop; not shared by threads).
struct MeshScratch {
  std::vector<MeshContact> touches;
};

struct WearSpec;

class TriangleMesh {
 public:
  /// Builds topology, normals and the search grid. Throws Error (naming the triangle)
  /// for a vertex index out of range or a triangle of zero area. A closed mesh wound
  /// inwards (negative volume) is turned outwards.
  TriangleMesh(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles);

  std::size_t n_vertices() const { return vertices_.size(); }
  std::size_t n_triangles() const { return triangles_.size(); }
  std::size_t n_edges() const { return edges_.size(); }
  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  const Vec3& face_normal(std::size_t t) const { return face_normal_[t]; }
  /// Every edge is shared by exactly two triangles.
  bool closed() const { return closed_; }
  /// Enclosed volume (divergence theorem; > 0 for a closed mesh wound outwards).
  double volume() const;
  double area() const;
  const Vec3& lo() const { return lo_; }
  const Vec3& hi() const { return hi_; }

  /// Which kind of feature an id is, and its vertices (1 to 3, returned count).
  int feature_vertices(std::int32_t feature, int out[3]) const;
  /// Two features share a vertex (or are the same).
  bool features_adjacent(std::int32_t a, std::int32_t b) const;
  std::int32_t edge_feature(std::size_t e) const { return static_cast<std::int32_t>(triangles_.size() + e); }
  std::int32_t vertex_feature(std::size_t v) const {
    return static_cast<std::int32_t>(triangles_.size() + edges_.size() + v);
  }
  /// The triangles that share edge e, and those around vertex v (ascending).
  std::span<const std::uint32_t> edge_triangles(std::size_t e) const {
    return {edge_tri_.data() + edge_tri_start_[e], edge_tri_start_[e + 1] - edge_tri_start_[e]};
  }
  std::span<const std::uint32_t> vertex_triangles(std::size_t v) const {
    return {vertex_tri_.data() + vertex_tri_start_[v], vertex_tri_start_[v + 1] - vertex_tri_start_[v]};
  }
  double triangle_area(std::size_t t) const;

  /// The triangles within `reach` of c, in ascending order (appended to out).
  void triangles_near(const Vec3& c, double reach, std::vector<std::uint32_t>& out) const;
  /// Unsigned distance from c to triangle t.
  double triangle_distance(const Vec3& c, std::size_t t) const;
  /// Nearest point of the whole mesh, signed by the angle-weighted pseudo-normal of the
  /// nearest feature: negative inside a closed mesh (behind the faces of an open one).
  /// `normal` points outwards (from c to the surface when inside).
  double signed_distance(const Vec3& c, Vec3& normal, Vec3& point) const;
  /// The contacts of the sphere (c, r) with the candidate triangles (the rule above), in
  /// ascending feature order, into out (cleared first).
  void contacts(const Vec3& c, double r, std::span<const std::uint32_t> candidates, MeshScratch& scratch,
                std::vector<MeshContact>& out) const;

 private:
  void build_topology();
  void build_grid();
  /// Closest point of triangle t to c and the feature it lies on.
  Vec3 closest_on_triangle(const Vec3& c, std::size_t t, std::int32_t& feature) const;
  Vec3 pseudo_normal(std::int32_t feature) const;
  std::array<int, 3> cell_of(const Vec3& x) const;

  std::vector<Vec3> vertices_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Vec3> face_normal_;
  std::vector<Vec3> tri_centre_;  ///< bounding sphere of each triangle
  std::vector<double> tri_radius_;
  std::vector<std::array<int, 3>> tri_edges_;  ///< edge k joins corners k and k+1
  std::vector<std::array<int, 2>> edges_;      ///< (lower, higher) vertex index
  // Triangles of each edge, and the unit in-plane direction from the edge into each.
  std::vector<std::uint32_t> edge_tri_start_, edge_tri_;
  std::vector<Vec3> edge_inward_;
  std::vector<Vec3> edge_normal_;  ///< pseudo-normal: sum of the adjacent face normals
  // Neighbours of each vertex (through an edge) as unit directions.
  std::vector<std::uint32_t> vertex_nbr_start_;
  std::vector<Vec3> vertex_dir_;
  std::vector<Vec3> vertex_normal_;                           ///< angle-weighted pseudo-normal
  std::vector<std::uint32_t> vertex_tri_start_, vertex_tri_;  ///< triangles around each vertex
  bool closed_ = false;

  // Uniform grid over the bounding box: the triangles whose bounding box meets a cell.
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero(), cell_ = Vec3::Ones();
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> cell_start_, cell_tri_;
  TriangleBvh bvh_;  ///< for signed_distance: the nearest triangle of the whole mesh
};

/// A rigid tool given as a triangle mesh (imported or generated), in world coordinates
/// at t = 0; `reference` is the point its torque is reported about (its position).
class MeshTool final : public Surface {
 public:
  MeshTool(std::string name, std::string key_path, int material, std::shared_ptr<const TriangleMesh> mesh,
           const Vec3& reference, std::string what);
  ~MeshTool() override;
  using Surface::signed_distance;
  double signed_distance(const Vec3& c, const Vec3& offset, Vec3& normal, Vec3& point) const override;
  Vec3 rest_reference_point() const override { return reference_; }
  void triangulate_at(const Vec3& offset, std::vector<Vec3>& points,
                      std::vector<std::array<int, 3>>& tris) const override;
  double reach_from_axis(const Vec3& centre, const Vec3& axis) const override;
  const TriangleMesh* mesh() const override { return mesh_.get(); }
  MeshWear* wear() override { return wear_.get(); }
  const MeshWear* wear() const override { return wear_.get(); }
  /// Turns on wear accounting (mesh_wear.hpp).
  void enable_wear(const WearSpec& spec);
  std::string describe() const override;

 private:
  std::shared_ptr<const TriangleMesh> mesh_;
  std::unique_ptr<MeshWear> wear_;
  Vec3 reference_;
  std::string what_;
};

}  // namespace kerf
