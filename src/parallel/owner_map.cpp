#include "kerf/parallel/owner_map.hpp"

#include <algorithm>

namespace kerf {

OwnerMap::OwnerMap(const BinGrid& grid, int block_bins) : grid_(grid), block_bins_(block_bins) {
  for (int d = 0; d < 3; ++d) block_dims_[d] = (grid.dims()[d] + block_bins - 1) / block_bins;
  block_owner_.assign(static_cast<std::size_t>(n_blocks()), 0);
}

void OwnerMap::block_graph(std::vector<std::int64_t>& xadj, std::vector<std::int64_t>& adjncy) const {
  const auto& bd = block_dims_;
  const auto& periodic = grid_.box().periodic;
  xadj.assign(1, 0);
  adjncy.clear();
  std::vector<std::int64_t> row;
  for (int z = 0; z < bd[2]; ++z)
    for (int y = 0; y < bd[1]; ++y)
      for (int x = 0; x < bd[0]; ++x) {
        const int self = (z * bd[1] + y) * bd[0] + x;
        row.clear();
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              std::array<int, 3> c{x + dx, y + dy, z + dz};
              bool ok = true;
              for (int d = 0; d < 3; ++d) {
                if (c[d] < 0 || c[d] >= bd[d]) {
                  if (!periodic[d]) {
                    ok = false;
                    break;
                  }
                  c[d] = (c[d] + bd[d]) % bd[d];
                }
              }
              if (!ok) continue;
              const int nb = (c[2] * bd[1] + c[1]) * bd[0] + c[0];
              if (nb != self) row.push_back(nb);
            }
        std::sort(row.begin(), row.end());
        row.erase(std::unique(row.begin(), row.end()), row.end());
        adjncy.insert(adjncy.end(), row.begin(), row.end());
        xadj.push_back(static_cast<std::int64_t>(adjncy.size()));
      }
}

}  // namespace kerf
