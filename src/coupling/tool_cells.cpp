#include "kerf/coupling/tool_cells.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace kerf {

double cell_tool_fraction(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing) {
  Vec3 normal;
  const double d_centre = distance(centre, normal);
  // A sub-cell centre lies within 3/8 of the diagonal of the cell centre and its ramp
  // reaches at most 1/8 of it further (the distance is 1-Lipschitz): beyond half the
  // diagonal every ramp is saturated, so the shortcut is continuous with the sampling.
  const double reach = 0.5 * spacing.norm();
  if (d_centre >= reach) return 0.0;
  if (d_centre <= -reach) return 1.0;
  constexpr int kSub = 4;
  const Vec3 sub = spacing / kSub;
  double inside = 0.0;
  for (int c = 0; c < kSub; ++c)
    for (int b = 0; b < kSub; ++b)
      for (int a = 0; a < kSub; ++a) {
        const Vec3 x = centre + Vec3((a + 0.5 - 0.5 * kSub) * sub[0], (b + 0.5 - 0.5 * kSub) * sub[1],
                                     (c + 0.5 - 0.5 * kSub) * sub[2]);
        const double d = distance(x, normal);
        double width = normal.cwiseAbs().dot(sub);   // the sub-cell's extent along the normal
        if (!(width > 0.0)) width = sub.maxCoeff();  // no normal on the surface itself
        inside += std::clamp(0.5 - d / width, 0.0, 1.0);
      }
  return inside / (kSub * kSub * kSub);
}

double cell_openness(double f) {
  const double t = std::clamp(f / kToolSeal, 0.0, 1.0);
  return 1.0 - t * t * (3.0 - 2.0 * t);
}

ToolCells tool_cells(const FluidGridSpec& g, const CellWindow& own, std::span<const ToolShape> tools,
                     bool displaces) {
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
        const Vec3 centre =
            g.lo + Vec3((i + 0.5) * g.spacing[0], (j + 0.5) * g.spacing[1], (k + 0.5) * g.spacing[2]);
        double now = 0.0, before = 0.0, most = 0.0;
        for (const ToolShape& t : tools) {
          const double f_now = cell_tool_fraction(t.distance, centre, g.spacing);
          const double f_before = displaces && t.previous_distance
                                      ? cell_tool_fraction(t.previous_distance, centre, g.spacing)
                                      : f_now;
          now += f_now;
          before += f_before;
          if (std::abs(f_now - f_before) > most) {
            most = std::abs(f_now - f_before);
            x.v[e] = t.velocity_at(centre);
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
