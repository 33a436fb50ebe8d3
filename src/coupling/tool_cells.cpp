#include "kerf/coupling/tool_cells.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace kerf {

namespace {

constexpr int kSub = 4;  // sub-cells a side

/// The remembered sub-cell samples of one cell of one tool: reused while the tool has
/// moved less than a sample's slack since it was measured (at `time`, plus `lag` for an
/// earlier pose); `write`: measurements are remembered.
struct SampleMemo {
  ToolCellCache::Measured* samples = nullptr;
  std::size_t* kept = nullptr;  ///< counts the samples reused
  double time = 0.0, lag = 0.0, speed = 0.0;
  bool write = false;
};

double sampled_fraction(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing,
                        double d_centre, const SampleMemo& memo) {
  Vec3 normal;
  // A sub-cell centre lies within 3/8 of the diagonal of the cell centre and its ramp
  // reaches at most 1/8 of it further (the distance is 1-Lipschitz): beyond half the
  // diagonal every ramp is saturated, so the shortcut is continuous with the sampling.
  const double reach = tool_fraction_reach(spacing);
  if (d_centre >= reach) return 0.0;
  if (d_centre <= -reach) return 1.0;
  const Vec3 sub = spacing / kSub;
  // A unit normal makes the ramp's width at most |sub|: a sample farther than half of it
  // from the surface is wholly in or out, whatever the normal there.
  const double half_sub = 0.5 * sub.norm();
  double inside = 0.0;
  int s = 0;
  for (int c = 0; c < kSub; ++c)
    for (int b = 0; b < kSub; ++b)
      for (int a = 0; a < kSub; ++a, ++s) {
        ToolCellCache::Measured* kept = memo.samples ? memo.samples + s : nullptr;
        if (kept && kept->slack > memo.speed * (std::abs(memo.time - kept->time) + memo.lag)) {
          inside += kept->fraction;
          ++*memo.kept;
          continue;
        }
        const Vec3 x = centre + Vec3((a + 0.5 - 0.5 * kSub) * sub[0], (b + 0.5 - 0.5 * kSub) * sub[1],
                                     (c + 0.5 - 0.5 * kSub) * sub[2]);
        const double d = distance(x, normal);
        double width = normal.cwiseAbs().dot(sub);   // the sub-cell's extent along the normal
        if (!(width > 0.0)) width = sub.maxCoeff();  // no normal on the surface itself
        const double part = std::clamp(0.5 - d / width, 0.0, 1.0);
        inside += part;
        if (kept && memo.write) *kept = {memo.time, std::abs(d) - half_sub, part};
      }
  return inside / (kSub * kSub * kSub);
}

}  // namespace

double cell_tool_fraction(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing) {
  Vec3 normal;
  return cell_tool_fraction(distance, centre, spacing, distance(centre, normal));
}

double cell_tool_fraction(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing,
                          double centre_distance) {
  return sampled_fraction(distance, centre, spacing, centre_distance, SampleMemo{});
}

namespace {

/// The remembered patches of one face of one tool (see SampleMemo).
struct PatchMemo {
  ToolCellCache::Measured* patches = nullptr;
  std::size_t* kept = nullptr;      ///< counts the patches reused
  std::size_t* measured = nullptr;  ///< counts the patches sampled
  double time = 0.0, speed = 0.0;
};

/// The lower face on `axis` of the cell centred at `centre`: its centre and its extent.
std::pair<Vec3, Vec3> lower_face(const Vec3& centre, const Vec3& spacing, int axis) {
  Vec3 face_centre = centre;
  face_centre[axis] -= 0.5 * spacing[axis];
  Vec3 extent = spacing;  // the face's extent: none across it
  extent[axis] = 0.0;
  return {face_centre, extent};
}

/// A face farther from the surface than half its diagonal lies wholly on one side.
double face_reach(const Vec3& extent) { return 0.5 * extent.norm(); }

/// face_tool_share of a face the surface may cross (|d_centre| below its reach).
double patched_share(const DistanceFunction& distance, const Vec3& face_centre, const Vec3& extent, int axis,
                     double step_width, const PatchMemo& memo) {
  const auto a = static_cast<std::size_t>(axis);
  const std::size_t u = (a + 1) % 3, v = (a + 2) % 3;
  const Vec3 patch = extent / kSub;
  // The ramp's width along a unit normal is at most |patch|: a patch farther than half of
  // it from the surface is wholly in or out, whatever the normal there.
  const double half_patch = 0.5 * patch.norm();
  Vec3 normal;
  double covered = 0.0;
  std::size_t n = 0;
  for (int b = 0; b < kSub; ++b)
    for (int c = 0; c < kSub; ++c, ++n) {
      ToolCellCache::Measured* kept = memo.patches ? memo.patches + n : nullptr;
      if (kept && kept->slack > memo.speed * std::abs(memo.time - kept->time)) {
        covered += kept->fraction;
        ++*memo.kept;
        continue;
      }
      Vec3 x = face_centre;
      x[static_cast<int>(u)] += (c + 0.5 - 0.5 * kSub) * patch[static_cast<int>(u)];
      x[static_cast<int>(v)] += (b + 0.5 - 0.5 * kSub) * patch[static_cast<int>(v)];
      const double d = distance(x, normal);
      const double width = normal.cwiseAbs().dot(patch);
      double part = 0.0;
      if (width > step_width)
        part = std::clamp(0.5 - d / width, 0.0, 1.0);
      else
        part = d < 0.0 ? 1.0 : (d > 0.0 ? 0.0 : 0.5);
      covered += part;
      if (kept) {
        *kept = {memo.time, std::abs(d) - half_patch, part};
        ++*memo.measured;
      }
    }
  return covered / (kSub * kSub);
}

/// A ramp narrower than this is a step (the surface parallel to the face).
double step_width_of(const Vec3& spacing) { return 1e-9 * spacing.maxCoeff(); }

/// The part of a face inside the surface: 0 or 1 beyond the face's reach, else its patches,
/// through `memo_of()`'s PatchMemo (asked only for a face the surface crosses).
template <class MemoOf>
double face_share_of(const DistanceFunction& distance, const Vec3& face_centre, const Vec3& extent, int axis,
                     double step_width, MemoOf memo_of) {
  Vec3 normal;
  const double d_centre = distance(face_centre, normal);
  const double reach = face_reach(extent);
  if (d_centre >= reach) return 0.0;
  if (d_centre <= -reach) return 1.0;
  return patched_share(distance, face_centre, extent, axis, step_width, memo_of());
}

PatchMemo no_memo() { return {}; }

/// A face of the grid by its cell (global, wrapped) and axis, the same on every rank.
std::size_t face_key(const std::array<int, 3>& cell, const std::array<int, 3>& cells, int axis) {
  const auto at = [](int i) { return static_cast<std::size_t>(i); };
  return ((at(cell[2]) * at(cells[1]) + at(cell[1])) * at(cells[0]) + at(cell[0])) * 3 + at(axis);
}

}  // namespace

double face_tool_share(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing, int axis) {
  const auto [face_centre, extent] = lower_face(centre, spacing, axis);
  return face_share_of(distance, face_centre, extent, axis, step_width_of(spacing), no_memo);
}

double cell_openness(double f) {
  const double t = std::clamp(f / kToolSeal, 0.0, 1.0);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

namespace {

/// Calls `empty(t)` for each tool whose entries no longer apply: all of them unless `same`,
/// else those whose speed bound changed since they were measured (kept in `max_speed`).
template <class Empty>
void follow_tools(std::vector<double>& max_speed, std::span<const ToolShape> tools, bool same, Empty empty) {
  max_speed.resize(tools.size(), 0.0);
  for (std::size_t t = 0; t < tools.size(); ++t) {
    if (!same || max_speed[t] != tools[t].max_speed) empty(t);
    max_speed[t] = tools[t].max_speed;
  }
}

/// The cache's entries for `tools` on `window`, emptied where they no longer apply.
void prepare_cache(ToolCellCache& cache, const CellWindow& window, std::span<const ToolShape> tools) {
  const bool same = cache.window == window && cache.cells.size() == tools.size();
  cache.window = window;
  cache.cells.resize(tools.size());
  cache.samples.resize(tools.size());
  cache.free_blocks.resize(tools.size());
  follow_tools(cache.max_speed, tools, same, [&](std::size_t t) {
    cache.cells[t].assign(window.size(), {});
    cache.samples[t].clear();
    cache.free_blocks[t].clear();
  });
}

/// The sub-cell samples of a cell of tool t near its surface: a block on first use,
/// a freed one if there is (emptied: its samples were another cell's).
ToolCellCache::Measured* samples_of(ToolCellCache& cache, std::size_t t, ToolCellCache::Cell& cell) {
  std::vector<ToolCellCache::Measured>& all = cache.samples[t];
  std::vector<std::size_t>& free = cache.free_blocks[t];
  if (cell.block == 0 && !free.empty()) {
    cell.block = free.back();
    free.pop_back();
    std::fill_n(all.begin() + static_cast<std::ptrdiff_t>((cell.block - 1) * kToolCellSamples),
                kToolCellSamples, ToolCellCache::Measured{});
  } else if (cell.block == 0) {
    all.resize(all.size() + kToolCellSamples);
    cell.block = all.size() / kToolCellSamples;
  }
  return all.data() + (cell.block - 1) * kToolCellSamples;
}

/// A cell wholly in or out of the tool gives its samples' block back.
void release_samples(ToolCellCache& cache, std::size_t t, ToolCellCache::Cell& cell) {
  if (cell.block == 0) return;
  cache.free_blocks[t].push_back(cell.block);
  cell.block = 0;
}

}  // namespace

ToolCells tool_cells(const FluidGridSpec& g, const CellWindow& own, std::span<const ToolShape> tools,
                     bool displaces, ToolCellCache* cache) {
  ToolCells out;
  out.fraction.assign(own.size(), 0.0);
  out.openness.assign(own.size(), 1.0);
  out.displaced.assign(own.size(), 0.0);
  if (tools.empty()) return out;
  constexpr int kRing = 2;
  ToolCells::Rings& x = out.rings;
  CellWindow& ext = x.window;
  for (std::size_t d = 0; d < 3; ++d) {
    ext.lo[d] = own.lo[d] - kRing;
    ext.n[d] = own.n[d] + 2 * kRing;
  }
  x.f.assign(ext.size(), 0.0);
  x.df.assign(ext.size(), 0.0);
  x.r.assign(ext.size(), 0.0);
  x.v.assign(ext.size(), Vec3::Zero());
  x.cell.assign(ext.size(), {0, 0, 0});
  x.exists.assign(ext.size(), 0);
  if (cache) prepare_cache(*cache, ext, tools);
  const double reach = tool_fraction_reach(g.spacing);
  // The tool's fraction of a cell now and one interval earlier.
  auto fractions = [&](std::size_t t, std::size_t e, const Vec3& centre) {
    const ToolShape& tool = tools[t];
    const bool earlier = displaces && tool.previous_distance;
    const double interval = tool.interval();
    ToolCellCache::Cell* kept = cache && tool.prescribed ? &cache->cells[t][e] : nullptr;
    if (kept && kept->slack > tool.max_speed * (std::abs(tool.time - kept->time) + interval)) {
      ++cache->kept;
      return std::pair{kept->fraction, kept->fraction};
    }
    // The last exchange measured this cell at the pose that is this one's earlier pose.
    const bool before_known = kept && kept->measured && kept->time == tool.previous_time;
    const double known_before = before_known ? kept->fraction : 0.0;
    Vec3 normal;
    const double d = tool.distance(centre, normal);
    const double slack = std::abs(d) - reach;
    SampleMemo memo;
    if (kept) {
      ++cache->measured;
      if (!(slack < 0.0)) release_samples(*cache, t, *kept);
      memo = {slack < 0.0 ? samples_of(*cache, t, *kept) : nullptr,
              &cache->samples_kept,
              tool.time,
              0.0,
              tool.max_speed,
              true};
    }
    const double now = sampled_fraction(tool.distance, centre, g.spacing, d, memo);
    if (kept) {
      kept->time = tool.time;
      kept->slack = slack;
      kept->fraction = now;
      kept->measured = true;
    }
    // Saturated now and farther from the surface than the tool moved over the interval:
    // saturated alike at the earlier pose.
    if (!earlier || (tool.prescribed && slack > tool.max_speed * interval)) return std::pair{now, now};
    if (before_known) {
      ++cache->reused;
      return std::pair{now, known_before};
    }
    Vec3 normal_before;
    const double d_before = tool.previous_distance(centre, normal_before);
    memo.lag = interval;
    memo.write = false;
    return std::pair{now, sampled_fraction(tool.previous_distance, centre, g.spacing, d_before, memo)};
  };
  auto wrap = [&](int i, std::size_t d, int& out_i) {
    const int n = g.cells[d];
    if (g.periodic[d]) {
      out_i = ((i % n) + n) % n;
      return true;
    }
    out_i = i;
    return i >= 0 && i < n;
  };
  for (int c = 0; c < ext.n[2]; ++c)
    for (int b = 0; b < ext.n[1]; ++b)
      for (int a = 0; a < ext.n[0]; ++a) {
        int i = 0, j = 0, k = 0;
        if (!wrap(ext.lo[0] + a, 0, i) || !wrap(ext.lo[1] + b, 1, j) || !wrap(ext.lo[2] + c, 2, k)) continue;
        const std::size_t e = ext.index(a, b, c);
        const Vec3 centre = g.centre(i, j, k);
        double now = 0.0, before = 0.0, most = 0.0;
        for (std::size_t t = 0; t < tools.size(); ++t) {
          const auto [f_now, f_before] = fractions(t, e, centre);
          now += f_now;
          before += f_before;
          if (std::abs(f_now - f_before) > most) {
            most = std::abs(f_now - f_before);
            x.v[e] = tools[t].velocity_at(centre);
          }
        }
        x.exists[e] = 1;
        x.cell[e] = {i, j, k};
        x.f[e] = std::min(now, 1.0);
        x.df[e] = displaces ? x.f[e] - std::min(before, 1.0) : 0.0;
        x.r[e] = cell_openness(x.f[e]);
      }
  for (int c = 0; c < own.n[2]; ++c)
    for (int b = 0; b < own.n[1]; ++b)
      for (int a = 0; a < own.n[0]; ++a) {
        const std::size_t e = ext.index(a + kRing, b + kRing, c + kRing), o = own.index(a, b, c);
        out.fraction[o] = x.f[e];
        out.openness[o] = x.r[e];
      }
  return out;
}

std::array<std::vector<double>, 3> face_tool_shares(const FluidGridSpec& g, const CellWindow& own,
                                                    std::span<const ToolShape> tools, const ToolCells& tc,
                                                    FaceShareCache* cache) {
  std::array<std::vector<double>, 3> share;
  for (std::vector<double>& s : share) s.assign(own.size(), 0.0);
  const ToolCells::Rings& x = tc.rings;
  const CellWindow& ext = x.window;
  if (tools.empty() || ext.size() == 0) return share;
  if (cache) {
    const bool same = cache->faces.size() == tools.size();
    cache->faces.resize(tools.size());
    follow_tools(cache->max_speed, tools, same, [&](std::size_t t) { cache->faces[t].clear(); });
    ++cache->exchanges;
  }
  const double step_width = step_width_of(g.spacing);
  // One face's share of tool t, through the cache's patches of that face where it keeps them.
  auto tool_share = [&](std::size_t t, std::size_t key, const Vec3& face_centre, const Vec3& extent,
                        int axis) {
    const ToolShape& tool = tools[t];
    return face_share_of(tool.distance, face_centre, extent, axis, step_width, [&] {
      if (!cache || !tool.prescribed) return PatchMemo{};
      FaceShareCache::Face& face = cache->faces[t][key];
      face.exchange = cache->exchanges;
      return PatchMemo{face.patches.data(), &cache->patches_kept, &cache->patches_measured, tool.time,
                       tool.max_speed};
    });
  };
  const int ring = (ext.n[0] - own.n[0]) / 2;
  const std::ptrdiff_t stride[3] = {1, ext.n[0], static_cast<std::ptrdiff_t>(ext.n[0]) * ext.n[1]};
  auto saturated = [](double f) { return f == 0.0 || f == 1.0; };
  for (int c = 0; c < own.n[2]; ++c)
    for (int b = 0; b < own.n[1]; ++b)
      for (int a = 0; a < own.n[0]; ++a) {
        const std::size_t e = ext.index(a + ring, b + ring, c + ring), o = own.index(a, b, c);
        const std::array<int, 3>& cell = x.cell[e];
        const Vec3 centre = g.centre(cell[0], cell[1], cell[2]);
        for (int d = 0; d < 3; ++d) {
          const auto m = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(e) - stride[d]);
          const double below = x.exists[m] ? x.f[m] : x.f[e];
          if (saturated(x.f[e]) && below == x.f[e]) {
            share[static_cast<std::size_t>(d)][o] = x.f[e];
            continue;
          }
          const auto [face_centre, extent] = lower_face(centre, g.spacing, d);
          const std::size_t key = face_key(cell, g.cells, d);
          double sum = 0.0;
          for (std::size_t t = 0; t < tools.size(); ++t) sum += tool_share(t, key, face_centre, extent, d);
          share[static_cast<std::size_t>(d)][o] = std::min(sum, 1.0);
        }
      }
  // The cache keeps the faces a surface crosses now alone.
  if (cache)
    for (auto& faces : cache->faces)
      std::erase_if(faces, [&](const auto& entry) { return entry.second.exchange != cache->exchanges; });
  return share;
}

void hand_over(const CellWindow& own, ToolCells& tc, const GrainStrain& grain_strain) {
  const ToolCells::Rings& x = tc.rings;
  const CellWindow& ext = x.window;
  if (ext.size() == 0) return;  // no tools
  const int ring = (ext.n[0] - own.n[0]) / 2;
  // Neighbour offsets in ext, fixed order: every rank adds the same terms in the same order.
  const std::ptrdiff_t sx = 1, sy = ext.n[0], sz = static_cast<std::ptrdiff_t>(ext.n[0]) * ext.n[1];
  const std::ptrdiff_t nb[6] = {-sx, sx, -sy, sy, -sz, sz};
  // The share of cell m's handed-over water that its neighbour n (direction k) takes:
  // open, and ahead of the tool for water pushed out, behind it for water drawn in.
  auto weight = [&](std::size_t m, int k) {
    const auto n = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(m) + nb[k]);
    if (!x.exists[n]) return 0.0;
    const double along = (k % 2 == 0 ? -1.0 : 1.0) * x.v[m][k / 2] * (x.df[m] > 0.0 ? 1.0 : -1.0);
    return x.r[n] * std::max(along, 0.0);
  };
  auto weights_around = [&](std::size_t m) {
    double sum = 0.0;
    for (int k = 0; k < 6; ++k) sum += weight(m, k);
    return sum;
  };
  // The water a closing cell m hands over: the tool volume entering it, less what its
  // own grains draw in (their source fades with the cell's openness as well).
  auto net = [&](std::size_t m) {
    if (!grain_strain) return x.df[m];
    const std::array<int, 3>& c = x.cell[m];
    return x.df[m] - grain_strain(c[0], c[1], c[2]);
  };
  for (int c = 0; c < own.n[2]; ++c)
    for (int b = 0; b < own.n[1]; ++b)
      for (int a = 0; a < own.n[0]; ++a) {
        const std::size_t e = ext.index(a + ring, b + ring, c + ring), o = own.index(a, b, c);
        tc.displaced[o] = 0.0;
        if (!(x.r[e] > 0.0)) continue;
        double received = x.r[e] * x.df[e];
        for (int k = 0; k < 6; ++k) {
          const auto m = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(e) + nb[k]);
          if (!x.exists[m] || x.df[m] == 0.0 || x.r[m] >= 1.0) continue;
          const double total = weights_around(m);
          // The neighbour m sees this cell in the opposite direction, k ^ 1.
          if (total > 0.0) received += (1.0 - x.r[m]) * net(m) * weight(m, k ^ 1) / total;
        }
        tc.displaced[o] = received;
      }
}

}  // namespace kerf
