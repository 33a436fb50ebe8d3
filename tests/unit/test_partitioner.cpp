// Unit tests of the block partitioner (METIS on the block graph of an OwnerMap) and its
// imbalance measure. Serial: neither OwnerMap nor partition_blocks talks to MPI.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "kerf/core/box.hpp"
#include "kerf/core/error.hpp"
#include "kerf/parallel/owner_map.hpp"
#include "kerf/parallel/partitioner.hpp"

namespace kerf {
namespace {

/// A box of nx x ny x nz bins of 0.1 m, grouped in blocks of 2^3 bins.
OwnerMap block_map(int nx, int ny, int nz, bool periodic_x = false) {
  Box box;
  box.lo = Vec3::Zero();
  box.hi = Vec3(0.1 * nx, 0.1 * ny, 0.1 * nz);
  box.periodic = {periodic_x, false, false};
  // A bin size slightly under 0.1 so rounding of L / size never loses a bin.
  return OwnerMap(BinGrid(box, 0.0999), 2);
}

/// Summed weight per part and max / mean, computed here from scratch.
double imbalance_ref(const std::vector<int>& owner, const std::vector<std::int64_t>& w, int parts) {
  std::vector<double> load(static_cast<std::size_t>(parts), 0.0);
  double total = 0.0;
  for (std::size_t b = 0; b < owner.size(); ++b) {
    load[static_cast<std::size_t>(owner[b])] += static_cast<double>(w[b]);
    total += static_cast<double>(w[b]);
  }
  return *std::max_element(load.begin(), load.end()) * parts / total;
}

void expect_valid(const std::vector<int>& owner, std::size_t n_blocks, int parts) {
  ASSERT_EQ(owner.size(), n_blocks);
  std::vector<int> count(static_cast<std::size_t>(parts), 0);
  for (const int o : owner) {
    ASSERT_GE(o, 0);
    ASSERT_LT(o, parts);
    ++count[static_cast<std::size_t>(o)];
  }
  for (int r = 0; r < parts; ++r) EXPECT_GT(count[static_cast<std::size_t>(r)], 0) << "part " << r;
}

/// Valid, balanced below 1.1, measured consistently and reproducible on 2, 3, 4 parts.
void expect_balanced_on_2_to_4_parts(const OwnerMap& map, const std::vector<std::int64_t>& w) {
  for (const int parts : {2, 3, 4}) {
    const std::vector<int> owner = partition_blocks(map, w, parts);
    expect_valid(owner, static_cast<std::size_t>(map.n_blocks()), parts);
    const double imb = imbalance_ref(owner, w, parts);
    EXPECT_LT(imb, 1.1) << parts << " parts";
    EXPECT_NEAR(partition_imbalance(owner, w, parts), imb, 1e-12) << parts << " parts";
    // Deterministic: the same input gives the same map.
    EXPECT_EQ(partition_blocks(map, w, parts), owner) << parts << " parts";
  }
}

TEST(OwnerMap, BlockDimsRoundUp) {
  const OwnerMap map = block_map(8, 6, 5);
  ASSERT_EQ(map.grid().dims(), (std::array<int, 3>{8, 6, 5}));
  EXPECT_EQ(map.block_dims(), (std::array<int, 3>{4, 3, 3}));  // ceil(5 / 2) = 3
  EXPECT_EQ(map.n_blocks(), 36);
  // The last bin on z shares a block with no other z layer.
  EXPECT_EQ(map.block_of_bin({7, 5, 4}), (2 * 3 + 2) * 4 + 3);
}

TEST(Partitioner, UniformWeightsBalance) {
  const OwnerMap map = block_map(10, 10, 10);  // 5^3 = 125 blocks
  const std::vector<std::int64_t> w(static_cast<std::size_t>(map.n_blocks()), 10);
  expect_balanced_on_2_to_4_parts(map, w);
}

TEST(Partitioner, WeightsInBottomLayersBalance) {
  // A bed filling the bottom 30% of the box: 4 x 4 x 10 blocks, weight only in z < 3.
  const OwnerMap map = block_map(8, 8, 20);
  ASSERT_EQ(map.block_dims(), (std::array<int, 3>{4, 4, 10}));
  std::vector<std::int64_t> w(static_cast<std::size_t>(map.n_blocks()), 0);
  for (int b = 0; b < map.n_blocks(); ++b)
    if (b / (4 * 4) < 3) w[static_cast<std::size_t>(b)] = 1000;
  expect_balanced_on_2_to_4_parts(map, w);
}

TEST(Partitioner, PeriodicBoxBalances) {
  // The block graph wraps on a periodic axis; the partition must still be valid.
  const OwnerMap map = block_map(12, 6, 6, true);
  const std::vector<std::int64_t> w(static_cast<std::size_t>(map.n_blocks()), 5);
  const std::vector<int> owner = partition_blocks(map, w, 3);
  expect_valid(owner, static_cast<std::size_t>(map.n_blocks()), 3);
  EXPECT_LT(imbalance_ref(owner, w, 3), 1.1);
}

TEST(Partitioner, ImbalanceOfHandMadeOwners) {
  // Loads 5 + 0 = 5, 2 + 3 = 5, 2: mean 4, max 5.
  EXPECT_NEAR(partition_imbalance({0, 1, 1, 0, 2}, {5, 2, 3, 0, 2}, 3), 5.0 / 4.0, 1e-15);
  // Perfect balance.
  EXPECT_NEAR(partition_imbalance({0, 0, 1, 2}, {3, 1, 4, 4}, 3), 1.0, 1e-15);
  // An empty part counts in the mean: loads 6, 0 give 6 / 3.
  EXPECT_NEAR(partition_imbalance({0, 0}, {2, 4}, 2), 2.0, 1e-15);
}

TEST(Partitioner, OnePartOwnsEverything) {
  const OwnerMap map = block_map(4, 4, 4);
  const std::vector<std::int64_t> w(static_cast<std::size_t>(map.n_blocks()), 1);
  EXPECT_EQ(partition_blocks(map, w, 1), std::vector<int>(static_cast<std::size_t>(map.n_blocks()), 0));
}

TEST(Partitioner, FewerBlocksThanRanksIsInputError) {
  const OwnerMap map = block_map(4, 4, 4);  // 2^3 = 8 blocks
  ASSERT_EQ(map.n_blocks(), 8);
  const std::vector<std::int64_t> w(8, 1);
  EXPECT_THROW(partition_blocks(map, w, 9), InputError);
  // As many blocks as ranks is accepted (only the balance of such a map is poor).
  EXPECT_NO_THROW(partition_blocks(map, w, 8));
}

}  // namespace
}  // namespace kerf

namespace kerf {
namespace {

// With only a few blocks per rank METIS can leave parts empty; every rank must still
// get blocks (the in-order fallback split), for every part count up to the block count.
TEST(Partitioner, FewBlocksPerRankLeaveNoRankEmpty) {
  const OwnerMap map = block_map(4, 4, 4);  // 2^3 = 8 blocks
  const std::vector<std::int64_t> w(static_cast<std::size_t>(map.n_blocks()), 1);
  for (int parts = 2; parts <= map.n_blocks(); ++parts)
    expect_valid(partition_blocks(map, w, parts), static_cast<std::size_t>(map.n_blocks()), parts);
  const OwnerMap bigger = block_map(8, 8, 8);  // 64 blocks, parts 34-42 once left ranks empty
  const std::vector<std::int64_t> w10(static_cast<std::size_t>(bigger.n_blocks()), 10);
  for (int parts = 30; parts <= 44; ++parts)
    expect_valid(partition_blocks(bigger, w10, parts), static_cast<std::size_t>(bigger.n_blocks()), parts);
}

}  // namespace
}  // namespace kerf
