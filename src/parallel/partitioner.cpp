#include "kerf/parallel/partitioner.hpp"

#include <metis.h>

#include <algorithm>
#include <string>

#include "kerf/core/error.hpp"

namespace kerf {

namespace {

std::vector<int> split_in_order(const std::vector<std::int64_t>& weight, int n_parts) {
  const auto n = static_cast<int>(weight.size());
  double total = 0.0;
  for (const auto w : weight) total += static_cast<double>(1 + w);
  std::vector<int> owner(weight.size(), 0);
  double sum = 0.0;
  int part = 0;
  for (int b = 0; b < n; ++b) {
    // Never leave fewer blocks than parts still to fill.
    const int parts_left = n_parts - part - 1;
    const bool full = sum >= total * (part + 1) / n_parts;
    if (part < n_parts - 1 && (full || n - b <= parts_left)) ++part;
    owner[static_cast<std::size_t>(b)] = part;
    sum += static_cast<double>(1 + weight[static_cast<std::size_t>(b)]);
  }
  return owner;
}

}  // namespace

std::vector<int> partition_blocks(const OwnerMap& map, const std::vector<std::int64_t>& weight, int n_parts) {
  const int n = map.n_blocks();
  std::vector<int> owner(static_cast<std::size_t>(n), 0);
  if (n_parts <= 1) return owner;
  if (n < n_parts)
    throw InputError("parallel.block_bins", "the box has " + std::to_string(n) +
                                                " blocks of bins, fewer than the " + std::to_string(n_parts) +
                                                " ranks: use smaller blocks or fewer ranks");
  std::vector<std::int64_t> xadj64, adj64;
  map.block_graph(xadj64, adj64);
  std::vector<idx_t> xadj(xadj64.begin(), xadj64.end()), adjncy(adj64.begin(), adj64.end());
  // Empty blocks still cost a little (bins to scan), so METIS never sees zero weights.
  std::vector<idx_t> vwgt(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b)
    vwgt[static_cast<std::size_t>(b)] = static_cast<idx_t>(1 + weight[static_cast<std::size_t>(b)]);
  idx_t nvtxs = n, ncon = 1, nparts = n_parts, objval = 0;
  std::vector<idx_t> part(static_cast<std::size_t>(n));
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_CONTIG] = 1;
  options[METIS_OPTION_SEED] = 1;
  options[METIS_OPTION_UFACTOR] = 20;
  int status = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, nullptr,
                                   &nparts, nullptr, nullptr, options, &objval, part.data());
  if (status != METIS_OK) {
    // Contiguity cannot always be met (e.g. a disconnected block graph); retry without.
    options[METIS_OPTION_CONTIG] = 0;
    status = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, nullptr,
                                 &nparts, nullptr, nullptr, options, &objval, part.data());
  }
  if (status != METIS_OK) throw Error("METIS_PartGraphKway failed with status " + std::to_string(status));
  for (int b = 0; b < n; ++b)
    owner[static_cast<std::size_t>(b)] = static_cast<int>(part[static_cast<std::size_t>(b)]);
  // With few blocks per rank METIS may leave a part empty: then split the blocks in index
  // order by cumulative weight instead, which gives every rank at least one block.
  std::vector<int> count(static_cast<std::size_t>(n_parts), 0);
  for (const int o : owner) ++count[static_cast<std::size_t>(o)];
  if (std::find(count.begin(), count.end(), 0) != count.end()) owner = split_in_order(weight, n_parts);
  return owner;
}

double partition_imbalance(const std::vector<int>& owner, const std::vector<std::int64_t>& weight,
                           int n_parts) {
  std::vector<double> load(static_cast<std::size_t>(n_parts), 0.0);
  double total = 0.0;
  for (std::size_t b = 0; b < owner.size(); ++b) {
    load[static_cast<std::size_t>(owner[b])] += static_cast<double>(weight[b]);
    total += static_cast<double>(weight[b]);
  }
  if (total <= 0.0) return 1.0;
  return *std::max_element(load.begin(), load.end()) / (total / n_parts);
}

}  // namespace kerf
