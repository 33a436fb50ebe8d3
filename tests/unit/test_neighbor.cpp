// Unit tests of build_pair_list against an O(N^2) brute force on a random polydisperse
// set, single process. Periodic images are made here by hand the way the ghost build
// makes them (a copy with the same gid, raw x, and image +-1 on the periodic axis, ghosts
// sorted by (gid, image)), so no Decomposition or MPI is needed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "kerf/core/box.hpp"
#include "kerf/neighbor/pair_list_builder.hpp"

namespace kerf {
namespace {

constexpr double kRMin = 0.03, kRMax = 0.06, kSkin = 0.02;

struct Cloud {
  Box box;
  BinGrid grid;
  ParticleStore p;
};

/// n particles in the unit box, radii uniform in [kRMin, kRMax], gids increasing but
/// not contiguous. x is displaced from x_list_ref, so a builder that read x would fail.
Cloud make_cloud(int n, bool periodic_x, std::uint64_t seed) {
  Cloud s;
  s.box.lo = Vec3::Zero();
  s.box.hi = Vec3::Ones();
  s.box.periodic = {periodic_x, false, false};
  // Bins wide enough for the largest contact distance plus twice the skin, so the
  // history test may rebuild with a wider skin on the same grid.
  s.grid = BinGrid(s.box, 2.0 * kRMax + 2.0 * kSkin);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    const double r = kRMin + (kRMax - kRMin) * u(rng);
    const Vec3 ref(u(rng), u(rng), u(rng));
    s.p.add_owned(3 * i + 7, 0, r, 1.0, ref);
    s.p.x.back() = ref + 0.05 * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  }
  if (periodic_x) {
    // Images of the particles within one bin of either x face, as the ghost build makes.
    const double reach = s.grid.size()[0];
    const std::size_t n_owned = s.p.n_owned();
    std::vector<std::pair<std::size_t, int>> ghosts;  // (owned index, image), gid order
    for (std::size_t i = 0; i < n_owned; ++i) {
      if (s.p.x_list_ref[i].x() < s.box.lo.x() + reach) ghosts.emplace_back(i, +1);
      if (s.p.x_list_ref[i].x() > s.box.hi.x() - reach) ghosts.emplace_back(i, -1);
    }
    s.p.resize(n_owned + ghosts.size());
    for (std::size_t k = 0; k < ghosts.size(); ++k) {
      s.p.copy_entry(ghosts[k].first, n_owned + k);
      s.p.image[n_owned + k] = Int3{ghosts[k].second, 0, 0};
    }
  }
  return s;
}

/// Local-frame position at list time: the documented meaning of x_list_ref and image.
Vec3 list_position(const Cloud& s, std::size_t i) {
  const Vec3 len = s.box.length();
  Vec3 q = s.p.x_list_ref[i];
  for (int d = 0; d < 3; ++d) q[d] += static_cast<double>(s.p.image[i][d]) * len[d];
  return q;
}

using LocalPair = std::pair<std::uint32_t, std::uint32_t>;  // (lower, higher) local index

std::set<LocalPair> brute_force_local(const Cloud& s, double skin) {
  std::set<LocalPair> out;
  const std::size_t n = s.p.size(), n_owned = s.p.n_owned();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (i >= n_owned && j >= n_owned) continue;  // never two ghosts
      if (s.p.gid[i] == s.p.gid[j]) continue;      // a particle and its own image
      const double gap = (list_position(s, i) - list_position(s, j)).norm() - s.p.radius[i] - s.p.radius[j];
      if (gap < skin) out.emplace(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
  return out;
}

/// Pairs of owned particles within skin under the minimum image convention, by gid: the
/// physical answer, independent of how the ghosts were made.
std::set<std::pair<std::int64_t, std::int64_t>> brute_force_gids(const Cloud& s, double skin) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  const Vec3 len = s.box.length();
  for (std::size_t i = 0; i < s.p.n_owned(); ++i)
    for (std::size_t j = i + 1; j < s.p.n_owned(); ++j) {
      Vec3 d = s.p.x_list_ref[i] - s.p.x_list_ref[j];
      for (int a = 0; a < 3; ++a)
        if (s.box.periodic[a]) d[a] -= len[a] * std::round(d[a] / len[a]);
      if (d.norm() - s.p.radius[i] - s.p.radius[j] < skin)
        out.emplace(std::min(s.p.gid[i], s.p.gid[j]), std::max(s.p.gid[i], s.p.gid[j]));
    }
  return out;
}

std::set<LocalPair> listed(const PairList& list, std::size_t* duplicates) {
  std::set<LocalPair> out;
  *duplicates = 0;
  for (std::size_t k = 0; k < list.order.size(); ++k)
    for (std::uint32_t e = list.row_start[k]; e < list.row_start[k + 1]; ++e) {
      const std::uint32_t i = list.order[k], j = list.partner[e];
      if (!out.emplace(std::min(i, j), std::max(i, j)).second) ++*duplicates;
    }
  return out;
}

/// The canonical order of pair_list.hpp: rows by gid, partners by gid and above the row's.
void expect_canonical(const ParticleStore& p, const PairList& list) {
  const std::size_t n = p.size();
  ASSERT_EQ(list.order.size(), n);
  ASSERT_EQ(list.row_start.size(), n + 1);
  ASSERT_EQ(list.row_start.back(), list.partner.size());
  std::vector<std::uint32_t> sorted = list.order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(sorted[k], k) << "order is not a permutation";
  for (std::size_t k = 0; k + 1 < n; ++k) EXPECT_LE(p.gid[list.order[k]], p.gid[list.order[k + 1]]);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int64_t g = p.gid[list.order[k]];
    for (std::uint32_t e = list.row_start[k]; e < list.row_start[k + 1]; ++e) {
      EXPECT_GT(p.gid[list.partner[e]], g);
      if (e > list.row_start[k]) {
        EXPECT_LE(p.gid[list.partner[e - 1]], p.gid[list.partner[e]]);
      }
    }
  }
}

void check_against_brute_force(bool periodic) {
  const Cloud s = make_cloud(300, periodic, periodic ? 2 : 1);
  if (periodic) {
    ASSERT_GT(s.p.n_ghost(), 0u);
  }
  PairList list;
  HistoryRecords none;
  none.stride = 3;
  const PairListStats stats = build_pair_list(s.p, s.grid, kSkin, none, list);
  expect_canonical(s.p, list);

  std::size_t duplicates = 0;
  const std::set<LocalPair> got = listed(list, &duplicates);
  const std::set<LocalPair> want = brute_force_local(s, kSkin);
  EXPECT_EQ(duplicates, 0u);
  EXPECT_EQ(got, want);
  EXPECT_GT(want.size(), 100u);  // enough pairs for the comparison to mean something
  EXPECT_EQ(stats.pairs, list.partner.size());
  EXPECT_EQ(stats.histories_attached, 0u);
  EXPECT_EQ(list.stride, 3);
  EXPECT_EQ(list.history.size(), 3 * list.partner.size());
  EXPECT_TRUE(std::all_of(list.history.begin(), list.history.end(), [](double h) { return h == 0.0; }));

  // By gid, the list holds exactly the physical pairs.
  std::set<std::pair<std::int64_t, std::int64_t>> gid_pairs;
  for (const auto& [i, j] : got)
    gid_pairs.emplace(std::min(s.p.gid[i], s.p.gid[j]), std::max(s.p.gid[i], s.p.gid[j]));
  EXPECT_EQ(gid_pairs, brute_force_gids(s, kSkin));
}

TEST(PairListBuilder, MatchesBruteForceNonPeriodic) { check_against_brute_force(false); }

TEST(PairListBuilder, MatchesBruteForcePeriodicX) { check_against_brute_force(true); }

/// Deterministic nonzero history per gid pair; every fifth pair is zero (not in contact).
std::array<double, 3> history_of(std::int64_t a, std::int64_t b) {
  if ((a + b) % 5 == 0) return {0.0, 0.0, 0.0};
  return {1e-6 * static_cast<double>(a), -1e-7 * static_cast<double>(b),
          static_cast<double>(a) / static_cast<double>(b)};
}

TEST(PairListBuilder, HistoryCollectAndReattachRoundTrip) {
  for (const bool periodic : {false, true}) {
    const Cloud s = make_cloud(250, periodic, 5);
    PairList list;
    HistoryRecords records;
    records.stride = 3;
    build_pair_list(s.p, s.grid, kSkin, records, list);
    std::map<std::pair<std::int64_t, std::int64_t>, std::array<double, 3>> expected;
    for (std::size_t k = 0; k < list.order.size(); ++k)
      for (std::uint32_t e = list.row_start[k]; e < list.row_start[k + 1]; ++e) {
        const std::int64_t ga = s.p.gid[list.order[k]], gb = s.p.gid[list.partner[e]];
        const auto h = history_of(ga, gb);
        std::copy(h.begin(), h.end(), list.hist(e));
        if (h[0] != 0.0) expected[{ga, gb}] = h;
      }

    collect_pair_history(s.p, list, records);
    EXPECT_EQ(records.stride, 3);
    // One record per nonzero gid pair (the two copies of a pair across a periodic face
    // collapse into one), sorted by key.
    ASSERT_EQ(records.size(), expected.size()) << "periodic " << periodic;
    EXPECT_TRUE(std::is_sorted(records.keys.begin(), records.keys.end()));
    for (std::size_t r = 0; r < records.size(); ++r) {
      const auto it = expected.find(records.keys[r]);
      ASSERT_NE(it, expected.end());
      for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(records.value(r)[c], it->second[c]);
    }

    // Rebuild with a wider skin: the old pairs get their history back, new ones start at 0.
    PairList wider;
    const PairListStats stats = build_pair_list(s.p, s.grid, 1.5 * kSkin, records, wider);
    EXPECT_GT(wider.n_pairs(), list.n_pairs());
    std::size_t attached = 0;
    std::set<std::pair<std::int64_t, std::int64_t>> found;
    for (std::size_t k = 0; k < wider.order.size(); ++k)
      for (std::uint32_t e = wider.row_start[k]; e < wider.row_start[k + 1]; ++e) {
        const std::int64_t ga = s.p.gid[wider.order[k]], gb = s.p.gid[wider.partner[e]];
        const auto it = expected.find({ga, gb});
        const std::array<double, 3> want = it == expected.end() ? std::array<double, 3>{} : it->second;
        if (it != expected.end()) {
          ++attached;
          found.insert(it->first);
        }
        for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(wider.hist(e)[c], want[c]) << ga << "-" << gb;
      }
    EXPECT_EQ(stats.histories_attached, attached);
    // Every record found its pair again (a pair across a periodic face on both copies).
    EXPECT_EQ(found.size(), expected.size()) << "periodic " << periodic;
  }
}

TEST(PairListBuilder, RecordsOfUnlistedPairsAreIgnored) {
  const Cloud s = make_cloud(100, false, 9);
  // Particle 0 (gid 7) and the particle farthest from it: a real pair, but not listed.
  const auto dist0 = [&](std::size_t j) { return (s.p.x_list_ref[j] - s.p.x_list_ref[0]).norm(); };
  std::size_t far = 1;
  for (std::size_t j = 1; j < s.p.n_owned(); ++j)
    if (dist0(j) > dist0(far)) far = j;
  ASSERT_GT(dist0(far), 2 * kRMax + kSkin);
  HistoryRecords records;
  records.stride = 3;
  const double h[3] = {1.0, 2.0, 3.0};
  records.add(7, 8, h);  // gid 8 belongs to no particle (gids are 3 i + 7)
  records.add(7, s.p.gid[far], h);
  records.add(8, 9, h);  // neither exists
  records.sort_unique();
  PairList list;
  const PairListStats stats = build_pair_list(s.p, s.grid, kSkin, records, list);
  EXPECT_GT(list.n_pairs(), 0u);
  EXPECT_EQ(stats.histories_attached, 0u);
  EXPECT_TRUE(std::all_of(list.history.begin(), list.history.end(), [](double v) { return v == 0.0; }));
}

}  // namespace
}  // namespace kerf
