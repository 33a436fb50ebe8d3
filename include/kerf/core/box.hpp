#pragma once
// The simulation box and its bin grid. Bins are no smaller than the interaction range,
// tile the box exactly, and are the unit of both neighbor search and decomposition.
#include <array>
#include <cmath>

#include "kerf/core/vec3.hpp"

namespace kerf {

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Ones();
  std::array<bool, 3> periodic{false, false, false};

  Vec3 length() const { return hi - lo; }
  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }
  bool inside(const Vec3& p) const {
    for (int d = 0; d < 3; ++d)
      if (!periodic[d] && (p[d] < lo[d] || p[d] > hi[d])) return false;
    return true;
  }
};

class BinGrid {
 public:
  BinGrid() = default;
  /// Bins of at least `min_size` per axis (as many as fit); periodic axes need >= 3 bins.
  BinGrid(const Box& box, double min_size);

  const Box& box() const { return box_; }
  const std::array<int, 3>& dims() const { return dims_; }
  const Vec3& size() const { return size_; }
  int n_bins() const { return dims_[0] * dims_[1] * dims_[2]; }

  int index(const std::array<int, 3>& c) const { return (c[2] * dims_[1] + c[1]) * dims_[0] + c[0]; }
  std::array<int, 3> coord(int index) const {
    return {index % dims_[0], (index / dims_[0]) % dims_[1], index / (dims_[0] * dims_[1])};
  }

  /// Bin of position p. On periodic axes a p outside the box maps into it and `wrap`
  /// gets the image the particle must add (+1 if p was below lo); on other axes p is
  /// clamped to the edge bins and `wrap` is 0.
  std::array<int, 3> locate(const Vec3& p, Int3& wrap) const {
    std::array<int, 3> c{};
    for (int d = 0; d < 3; ++d) {
      int k = static_cast<int>(std::floor((p[d] - box_.lo[d]) * inv_size_[d]));
      int w = 0;
      if (box_.periodic[d]) {
        while (k < 0) {
          k += dims_[d];
          ++w;
        }
        while (k >= dims_[d]) {
          k -= dims_[d];
          --w;
        }
      } else {
        k = k < 0 ? 0 : (k >= dims_[d] ? dims_[d] - 1 : k);
      }
      c[d] = k;
      wrap[d] = w;
    }
    return c;
  }

 private:
  Box box_;
  std::array<int, 3> dims_{1, 1, 1};
  Vec3 size_ = Vec3::Ones();
  Vec3 inv_size_ = Vec3::Ones();
};

}  // namespace kerf
