#pragma once
// A bounding-volume hierarchy over a mesh's triangles for nearest-point queries: axis-
// aligned boxes split at the median of the triangles' centroids along their longest side.
// The pore coupling asks a mesh tool for the signed distance of every sample of the cells
// near its surface, at two poses each exchange; a uniform grid searched in rings around
// the query visits many empty cells (a cutter head's boxes are mostly hollow), the tree
// only the boxes nearer than the best triangle found so far.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "kerf/core/vec3.hpp"

namespace kerf {

class TriangleBvh {
 public:
  TriangleBvh() = default;
  TriangleBvh(std::span<const Vec3> vertices, std::span<const std::array<int, 3>> triangles);

  /// Calls visit(t) for each triangle t whose box may hold a point no farther from c than
  /// the best found so far, nearer boxes first; visit returns the best squared distance
  /// so far. A box is passed over only when farther than that by more than rounding
  /// (`tolerance` [m]), so the nearest triangle, and each one tied with it, is visited.
  template <class Visit>
  void search(const Vec3& c, double tolerance, Visit&& visit) const;

  std::size_t n_nodes() const { return nodes_.size(); }

 private:
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first = 0;  ///< a leaf's first entry in order_, else its first child
    std::uint32_t count = 0;  ///< triangles of a leaf; 0 for an inner node (children first, first + 1)
  };
  static double box_distance2(const Node& n, const Vec3& c) {
    return (c - c.cwiseMax(n.lo).cwiseMin(n.hi)).squaredNorm();
  }
  void split(std::uint32_t node, std::span<const Vec3> lo, std::span<const Vec3> hi,
             std::span<const Vec3> mid);

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;
};

template <class Visit>
void TriangleBvh::search(const Vec3& c, double tolerance, Visit&& visit) const {
  if (nodes_.empty()) return;
  double best2 = INFINITY, limit2 = INFINITY;  // limit: (best + tolerance)^2
  auto update = [&](double b2) {
    best2 = b2;
    const double reach = std::sqrt(best2) + tolerance;
    limit2 = reach * reach;
  };
  // Depth is log2 of the triangle count; 64 entries hold any mesh that fits in memory.
  std::array<std::uint32_t, 64> stack{};
  std::size_t top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (box_distance2(n, c) > limit2) continue;
    if (n.count > 0) {
      for (std::uint32_t m = n.first; m < n.first + n.count; ++m) {
        const double b2 = visit(order_[m]);
        if (b2 < best2) update(b2);
      }
      continue;
    }
    const double near_first = box_distance2(nodes_[n.first], c),
                 near_second = box_distance2(nodes_[n.first + 1], c);
    // The nearer child on top, searched first.
    if (near_first <= near_second) {
      stack[top++] = n.first + 1;
      stack[top++] = n.first;
    } else {
      stack[top++] = n.first;
      stack[top++] = n.first + 1;
    }
  }
}

}  // namespace kerf
