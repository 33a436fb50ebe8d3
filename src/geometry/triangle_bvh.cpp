#include "kerf/geometry/triangle_bvh.hpp"

#include <algorithm>
#include <numeric>

namespace kerf {

namespace {
constexpr std::uint32_t kLeafSize = 4;
}

TriangleBvh::TriangleBvh(std::span<const Vec3> vertices, std::span<const std::array<int, 3>> triangles) {
  const std::size_t n = triangles.size();
  if (n == 0) return;
  std::vector<Vec3> lo(n), hi(n), mid(n);
  for (std::size_t t = 0; t < n; ++t) {
    lo[t] = hi[t] = vertices[static_cast<std::size_t>(triangles[t][0])];
    for (std::size_t k = 1; k < 3; ++k) {
      const Vec3& v = vertices[static_cast<std::size_t>(triangles[t][k])];
      lo[t] = lo[t].cwiseMin(v);
      hi[t] = hi[t].cwiseMax(v);
    }
    mid[t] = 0.5 * (lo[t] + hi[t]);
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  nodes_.reserve(2 * n);
  nodes_.push_back(Node{Vec3::Zero(), Vec3::Zero(), 0, static_cast<std::uint32_t>(n)});
  split(0, lo, hi, mid);
}

void TriangleBvh::split(std::uint32_t node, std::span<const Vec3> lo, std::span<const Vec3> hi,
                        std::span<const Vec3> mid) {
  const std::uint32_t first = nodes_[node].first, count = nodes_[node].count;
  Vec3 box_lo = lo[order_[first]], box_hi = hi[order_[first]];
  for (std::uint32_t m = first; m < first + count; ++m) {
    box_lo = box_lo.cwiseMin(lo[order_[m]]);
    box_hi = box_hi.cwiseMax(hi[order_[m]]);
  }
  nodes_[node].lo = box_lo;
  nodes_[node].hi = box_hi;
  if (count <= kLeafSize) return;
  int axis = 0;
  (box_hi - box_lo).maxCoeff(&axis);
  const auto begin = order_.begin() + first, end = begin + count, middle = begin + count / 2;
  // Ties broken by index: the same tree on every machine.
  std::nth_element(begin, middle, end, [&](std::uint32_t a, std::uint32_t b) {
    return mid[a][axis] < mid[b][axis] || (mid[a][axis] == mid[b][axis] && a < b);
  });
  const auto children = static_cast<std::uint32_t>(nodes_.size());
  const std::uint32_t left = count / 2;
  nodes_.push_back(Node{Vec3::Zero(), Vec3::Zero(), first, left});
  nodes_.push_back(Node{Vec3::Zero(), Vec3::Zero(), first + left, count - left});
  nodes_[node].first = children;
  nodes_[node].count = 0;
  split(children, lo, hi, mid);
  split(children + 1, lo, hi, mid);
}

}  // namespace kerf
