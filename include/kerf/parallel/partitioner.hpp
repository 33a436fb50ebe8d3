#pragma once
// Assigns blocks of bins to ranks with METIS k-way partitioning of the block graph,
// vertex weight = measured cost, so a bed that fills part of the box, or the busy zone
// at a tool, is spread evenly.
#include <cstdint>
#include <vector>

#include "kerf/parallel/owner_map.hpp"

namespace kerf {

/// Returns the owner rank of each block. `weight` has one entry per block (>= 0).
/// Deterministic: the same input gives the same map. Run on one rank and broadcast.
std::vector<int> partition_blocks(const OwnerMap& map, const std::vector<std::int64_t>& weight, int n_parts);

/// max / mean of the summed weight per part (1 = perfect balance).
double partition_imbalance(const std::vector<int>& owner, const std::vector<std::int64_t>& weight,
                           int n_parts);

}  // namespace kerf
