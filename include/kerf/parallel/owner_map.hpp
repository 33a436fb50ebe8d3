#pragma once
// Which rank owns which bin. Bins are grouped into cubic blocks of `block_bins`^3 bins;
// the partitioner assigns blocks to ranks. Every rank holds the whole (small) map, so
// any rank can tell the owner of any bin without asking.
#include <array>
#include <cstdint>
#include <vector>

#include "kerf/core/box.hpp"

namespace kerf {

class OwnerMap {
 public:
  OwnerMap() = default;
  OwnerMap(const BinGrid& grid, int block_bins);

  const BinGrid& grid() const { return grid_; }
  int block_bins() const { return block_bins_; }
  const std::array<int, 3>& block_dims() const { return block_dims_; }
  int n_blocks() const { return block_dims_[0] * block_dims_[1] * block_dims_[2]; }

  int block_of_bin(const std::array<int, 3>& c) const {
    return ((c[2] / block_bins_) * block_dims_[1] + c[1] / block_bins_) * block_dims_[0] + c[0] / block_bins_;
  }
  int owner_of_bin(const std::array<int, 3>& c) const {
    return block_owner_[static_cast<std::size_t>(block_of_bin(c))];
  }
  int owner_of_block(int b) const { return block_owner_[static_cast<std::size_t>(b)]; }

  void assign(std::vector<int> block_owner) { block_owner_ = std::move(block_owner); }
  const std::vector<int>& block_owners() const { return block_owner_; }

  /// Face- and edge-adjacent blocks (26-neighborhood, periodic where the box is) in CSR
  /// form, as METIS wants the graph.
  void block_graph(std::vector<std::int64_t>& xadj, std::vector<std::int64_t>& adjncy) const;

 private:
  BinGrid grid_;
  int block_bins_ = 1;
  std::array<int, 3> block_dims_{1, 1, 1};
  std::vector<int> block_owner_;
};

}  // namespace kerf
