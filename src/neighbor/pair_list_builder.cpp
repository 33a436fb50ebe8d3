#include "kerf/neighbor/pair_list_builder.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "kerf/core/error.hpp"

namespace kerf {

namespace {

struct CellIndex {
  std::array<int, 3> dims{};
  Vec3 lo;
  Vec3 inv;
  std::vector<std::uint32_t> start;   // per cell
  std::vector<std::uint32_t> member;  // local indices, by cell
  std::vector<int> cell_of;           // per local particle

  int cell(const Vec3& q) const {
    std::array<int, 3> c{};
    for (int d = 0; d < 3; ++d) {
      int k = static_cast<int>(std::floor((q[d] - lo[d]) * inv[d]));
      c[d] = std::clamp(k, 0, dims[d] - 1);
    }
    return (c[2] * dims[1] + c[1]) * dims[0] + c[0];
  }
};

}  // namespace

PairListStats build_pair_list(const ParticleStore& p, const BinGrid& grid, double skin,
                              const HistoryRecords& records, PairList& list) {
  const std::size_t n_owned = p.n_owned();
  const std::size_t n = p.size();
  const Vec3 box_len = grid.box().length();
  const bool clumps = p.has_clumps();

  // Merge owned (sorted by gid) and ghosts (sorted by gid, image) into one gid order.
  list.order.resize(n);
  {
    std::size_t a = 0, b = n_owned, k = 0;
    while (a < n_owned || b < n) {
      if (b >= n || (a < n_owned && p.gid[a] <= p.gid[b]))
        list.order[k++] = static_cast<std::uint32_t>(a++);
      else
        list.order[k++] = static_cast<std::uint32_t>(b++);
    }
  }
  std::vector<std::uint32_t> pos_of(n);
  for (std::size_t k = 0; k < n; ++k) pos_of[list.order[k]] = static_cast<std::uint32_t>(k);

  // Local-frame positions at list time, binned into cells one layer wider than the box.
  std::vector<Vec3> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = p.x_list_ref[i];
    for (int d = 0; d < 3; ++d)
      if (p.image[i][d] != 0) q[i][d] += p.image[i][d] * box_len[d];
  }
  CellIndex cells;
  for (int d = 0; d < 3; ++d) {
    cells.dims[d] = grid.dims()[d] + 2;
    cells.inv[d] = 1.0 / grid.size()[d];
    cells.lo[d] = grid.box().lo[d] - grid.size()[d];
  }
  const std::size_t n_cells = static_cast<std::size_t>(cells.dims[0]) * cells.dims[1] * cells.dims[2];
  cells.start.assign(n_cells + 1, 0);
  cells.cell_of.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cells.cell_of[i] = cells.cell(q[i]);
    ++cells.start[static_cast<std::size_t>(cells.cell_of[i]) + 1];
  }
  std::partial_sum(cells.start.begin(), cells.start.end(), cells.start.begin());
  cells.member.resize(n);
  {
    std::vector<std::uint32_t> fill(cells.start.begin(), cells.start.end() - 1);
    // Fill in gid order so each cell's members are sorted by gid as well.
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t i = list.order[k];
      cells.member[fill[static_cast<std::size_t>(cells.cell_of[i])]++] = i;
    }
  }

  list.row_start.assign(n + 1, 0);
  list.partner.clear();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> cand;  // (pos, local)
  const int dx = 1, dy = cells.dims[0], dz = cells.dims[0] * cells.dims[1];
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = list.order[k];
    const bool i_ghost = i >= n_owned;
    const int ci = cells.cell_of[i];
    const int cx = ci % cells.dims[0], cy = (ci / cells.dims[0]) % cells.dims[1], cz = ci / dz;
    cand.clear();
    for (int oz = -1; oz <= 1; ++oz) {
      if (cz + oz < 0 || cz + oz >= cells.dims[2]) continue;
      for (int oy = -1; oy <= 1; ++oy) {
        if (cy + oy < 0 || cy + oy >= cells.dims[1]) continue;
        for (int ox = -1; ox <= 1; ++ox) {
          if (cx + ox < 0 || cx + ox >= cells.dims[0]) continue;
          const auto c = static_cast<std::size_t>(ci + oz * dz + oy * dy + ox * dx);
          for (std::uint32_t m = cells.start[c]; m < cells.start[c + 1]; ++m) {
            const std::uint32_t j = cells.member[m];
            if (pos_of[j] <= k) continue;
            if (i_ghost && j >= n_owned) continue;
            if (p.gid[j] == p.gid[i]) continue;
            if (clumps && p.is_member(i) && p.body[j] == p.body[i]) continue;  // one rigid body
            const double reach = p.radius[i] + p.radius[j] + skin;
            if ((q[i] - q[j]).squaredNorm() < reach * reach) cand.emplace_back(pos_of[j], j);
          }
        }
      }
    }
    std::sort(cand.begin(), cand.end());
    for (const auto& c : cand) list.partner.push_back(c.second);
    list.row_start[k + 1] = static_cast<std::uint32_t>(list.partner.size());
  }

  // Attach history: records are sorted by (gid_a, gid_b); each row's partners by gid_b.
  PairListStats stats;
  stats.pairs = list.partner.size();
  // A bonded list (bond_stride set by the caller) splits each record into the contact
  // part and, where a bond is intact, a slot of the dense bond table.
  if (list.bond_stride == 0) list.stride = records.stride;
  const auto contact = static_cast<std::size_t>(list.stride);
  if (records.size() > 0 && records.stride != list.stride + list.bond_stride)
    throw Error("pair history records of stride " + std::to_string(records.stride) + " for a list of " +
                std::to_string(list.stride) + " + " + std::to_string(list.bond_stride));
  list.history.assign(list.partner.size() * contact, 0.0);
  list.bond_entry.clear();
  list.bond_row.clear();
  list.bond_state.clear();
  if (records.size() > 0) {
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t beg = list.row_start[k], end = list.row_start[k + 1];
      if (beg == end) continue;
      const std::int64_t ga = p.gid[list.order[k]];
      auto it = std::lower_bound(records.keys.begin(), records.keys.end(),
                                 std::pair<std::int64_t, std::int64_t>{ga, INT64_MIN});
      for (std::uint32_t e = beg; e < end && it != records.keys.end() && it->first == ga; ++e) {
        const std::int64_t gb = p.gid[list.partner[e]];
        while (it != records.keys.end() && it->first == ga && it->second < gb) ++it;
        if (it != records.keys.end() && it->first == ga && it->second == gb) {
          const auto src = records.value(static_cast<std::size_t>(it - records.keys.begin()));
          std::copy(src.begin(), src.begin() + static_cast<std::ptrdiff_t>(contact), list.hist(e));
          // The bond part's first value is its state: 0 = no bond (an intact bond or a
          // joint mark gets a slot).
          if (list.bond_stride > 0 && src[contact] != 0.0)
            std::copy(src.begin() + static_cast<std::ptrdiff_t>(contact), src.end(),
                      list.add_bond(e, list.order[k]));
          ++stats.histories_attached;
        }
      }
    }
  }
  return stats;
}

void collect_pair_history(const ParticleStore& p, const PairList& list, HistoryRecords& records) {
  records.clear();
  records.stride = list.stride + list.bond_stride;
  if (records.stride == 0) return;
  const auto contact = static_cast<std::size_t>(list.stride);
  std::vector<double> line(static_cast<std::size_t>(records.stride));
  std::size_t b = 0;  // next bond slot (bond_entry is ascending)
  const std::size_t rows = list.order.size();
  for (std::size_t k = 0; k < rows; ++k) {
    const std::int64_t ga = p.gid[list.order[k]];
    for (std::uint32_t e = list.row_start[k]; e < list.row_start[k + 1]; ++e) {
      const double* h = list.hist(e);
      std::copy(h, h + contact, line.begin());
      std::fill(line.begin() + static_cast<std::ptrdiff_t>(contact), line.end(), 0.0);
      if (b < list.n_bonds() && list.bond_entry[b] == e) {
        const double* s = list.bond(b++);
        std::copy(s, s + list.bond_stride, line.begin() + static_cast<std::ptrdiff_t>(contact));
      }
      if (!is_zero_history(line.data(), records.stride)) records.add(ga, p.gid[list.partner[e]], line.data());
    }
  }
  records.sort_unique();
}

}  // namespace kerf
