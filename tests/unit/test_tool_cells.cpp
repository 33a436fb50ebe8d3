// Tool fractions of grid cells and the water a moving tool displaces (tool_cells.hpp).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kerf/coupling/tool_cells.hpp"

namespace kerf {
namespace {

// Exact signed distance of an axis-aligned box.
DistanceFunction box(const Vec3& lo, const Vec3& hi) {
  return [lo, hi](const Vec3& x, Vec3& normal) {
    const Vec3 q = (x - 0.5 * (lo + hi)).cwiseAbs() - 0.5 * (hi - lo);
    const Vec3 out = q.cwiseMax(0.0);
    int axis = 0;
    q.maxCoeff(&axis);
    normal = Vec3::Zero();
    normal[axis] = 1.0;
    return out.norm() + std::min(q.maxCoeff(), 0.0);
  };
}

// The box of box() turned by `angle` about the z axis through `axis_point`.
DistanceFunction turned_box(const Vec3& lo, const Vec3& hi, const Vec3& axis_point, double angle) {
  const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
  return [r, axis_point, body = box(lo, hi)](const Vec3& x, Vec3& normal) {
    Vec3 n;
    const double d = body(axis_point + r.transpose() * (x - axis_point), n);
    normal = r * n;
    return d;
  };
}

// The half-space n . x < c as a distance function.
DistanceFunction half_space(const Vec3& n, double c) {
  const Vec3 u = n.normalized();
  return [u, c](const Vec3& x, Vec3& normal) {
    normal = u;
    return u.dot(x) - c;
  };
}

// A grid of 4 mm cells, periodic across (y) as the cases' slabs are, and the window of
// all its cells.
FluidGridSpec grid_of(int nx, int ny, int nz) {
  FluidGridSpec g;
  g.cells = {nx, ny, nz};
  g.spacing = Vec3(0.004, 0.004, 0.004);
  g.periodic = {false, true, false};
  return g;
}

CellWindow whole_of(const FluidGridSpec& g) {
  CellWindow w;
  w.n = g.cells;
  return w;
}

// Fraction of the cell behind the plane by 48^3 midpoints: the reference (to ~0.5%).
double fine_fraction(const Vec3& n, double c, const Vec3& centre, const Vec3& h) {
  constexpr int m = 48;
  const Vec3 u = n.normalized();
  int inside = 0;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        const Vec3 x = centre + Vec3(((i + 0.5) / m - 0.5) * h[0], ((j + 0.5) / m - 0.5) * h[1],
                                     ((k + 0.5) / m - 0.5) * h[2]);
        inside += u.dot(x) < c ? 1 : 0;
      }
  return static_cast<double>(inside) / (m * m * m);
}

TEST(ToolCells, PlaneParallelToAFaceIsExact) {
  const Vec3 h(0.004, 0.005, 0.006), centre(0.01, 0.02, 0.03);
  for (double s = -0.8; s <= 0.8; s += 0.01) {  // the plane's offset from the centre in cells
    const double x0 = centre[0] + s * h[0];
    const double expected = std::clamp(s + 0.5, 0.0, 1.0);
    EXPECT_NEAR(cell_tool_fraction(half_space(Vec3::UnitX(), x0), centre, h), expected, 1e-12) << s;
  }
}

TEST(ToolCells, ObliquePlaneWithinTwoPercentAndContinuous) {
  const Vec3 h(0.004, 0.004, 0.005), centre = Vec3::Zero();
  for (const Vec3& n : {Vec3(1, 1, 1), Vec3(1, 0.3, 0), Vec3(0.5, -1, 2)}) {
    const double reach = 0.6 * h.norm();
    double previous = 1.0, worst = 0.0, largest_step = 0.0;
    constexpr int steps = 200;
    for (int k = 0; k <= steps; ++k) {
      const double c = -reach + 2.0 * reach * k / steps;
      // n . x < c is the tool; f rises with c.
      const double f = cell_tool_fraction(half_space(n, c), centre, h);
      worst = std::max(worst, std::abs(f - fine_fraction(n, c, centre, h)));
      if (k > 0) largest_step = std::max(largest_step, std::abs(f - previous));
      previous = f;
    }
    EXPECT_LT(worst, 0.02) << n.transpose();
    // Continuity: the plane moves 1/200 of its sweep per step; a cube's fraction can change
    // by at most ~1.5 times the mean rate 1/200 for these normals, sampled or exact.
    EXPECT_LT(largest_step, 4.0 / steps) << n.transpose();
  }
}

// Share of a cell's lower face on `axis` behind the plane by 64^2 midpoints (the reference).
double fine_face_share(const Vec3& n, double c, const Vec3& centre, const Vec3& h, int axis) {
  constexpr int m = 64;
  const Vec3 u = n.normalized();
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  int inside = 0;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      Vec3 x = centre;
      x[axis] -= 0.5 * h[axis];
      x[a] += ((i + 0.5) / m - 0.5) * h[a];
      x[b] += ((j + 0.5) / m - 0.5) * h[b];
      inside += u.dot(x) < c ? 1 : 0;
    }
  return static_cast<double>(inside) / (m * m);
}

// A face is covered or not by a plane parallel to it; an oblique plane covers the share
// of the face behind it, within 2%, and moves it continuously.
TEST(ToolCells, FaceShareIsTheFacesPartBehindTheSurface) {
  const Vec3 h(0.004, 0.005, 0.006), centre(0.01, 0.02, 0.03);
  for (int axis = 0; axis < 3; ++axis) {
    const double face = centre[axis] - 0.5 * h[axis];
    Vec3 n = Vec3::Zero();
    n[axis] = 1.0;
    EXPECT_EQ(face_tool_share(half_space(n, face + 1e-9), centre, h, axis), 1.0);
    EXPECT_EQ(face_tool_share(half_space(n, face - 1e-9), centre, h, axis), 0.0);
    EXPECT_EQ(face_tool_share(half_space(-n, -face + 1e-9), centre, h, axis), 1.0);  // the tool above
    // A plane across the face, parallel to another axis: the share is the offset's.
    Vec3 across = Vec3::Zero();
    across[(axis + 1) % 3] = 1.0;
    for (double s = -0.4; s <= 0.4; s += 0.05) {
      const double x0 = centre[(axis + 1) % 3] + s * h[(axis + 1) % 3];
      EXPECT_NEAR(face_tool_share(half_space(across, x0), centre, h, axis), s + 0.5, 1e-12)
          << axis << " " << s;
    }
  }
  for (const Vec3& n : {Vec3(1, 1, 1), Vec3(1, 0.3, 0), Vec3(0.5, -1, 2)})
    for (int axis = 0; axis < 3; ++axis) {
      double previous = 0.0, worst = 0.0, largest_step = 0.0;
      constexpr int steps = 200;
      const double reach = 0.6 * h.norm();
      for (int k = 0; k <= steps; ++k) {
        const double c = -reach + 2.0 * reach * k / steps + n.normalized().dot(centre);
        const double share = face_tool_share(half_space(n, c), centre, h, axis);
        worst = std::max(worst, std::abs(share - fine_face_share(n, c, centre, h, axis)));
        if (k > 0) largest_step = std::max(largest_step, std::abs(share - previous));
        previous = share;
      }
      EXPECT_LT(worst, 0.02) << n.transpose() << " axis " << axis;
      EXPECT_LT(largest_step, 0.1) << n.transpose() << " axis " << axis;
    }
}

// The faces of a turned plate: the shares taken from the cells' fractions where both
// cells of a face are wholly in or out of the tool are those of measuring every face, on
// one window and on two (ranks) alike.
TEST(ToolCells, FaceSharesSkipOnlyFacesBetweenSaturatedCells) {
  const FluidGridSpec g = grid_of(10, 3, 8);
  ToolShape plate;
  plate.distance =
      turned_box(Vec3(0.012, -0.01, 0.004), Vec3(0.0145, 0.03, 0.03), Vec3(0.013, 0.0, 0.004), 0.5);
  const ToolShape tools[] = {plate};
  const CellWindow whole = whole_of(g);
  const ToolCells tc = tool_cells(g, whole, tools, false);
  const std::array<std::vector<double>, 3> share = face_tool_shares(g, whole, tools, tc);
  int partial = 0, covered = 0;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 10; ++i) {
        const Vec3 centre = g.centre(i, j, k);
        for (int d = 0; d < 3; ++d) {
          const double s = share[static_cast<std::size_t>(d)][whole.index(i, j, k)];
          EXPECT_EQ(s, face_tool_share(plate.distance, centre, g.spacing, d)) << i << " " << j << " " << k;
          partial += s > 0.0 && s < 1.0 ? 1 : 0;
          covered += s == 1.0 ? 1 : 0;
        }
      }
  EXPECT_GT(partial, 10);
  EXPECT_GT(covered, 5);
  CellWindow left = whole, right = whole;
  left.n[0] = 4;
  right.lo[0] = 4;
  right.n[0] = 6;
  for (const CellWindow& w : {left, right}) {
    const std::array<std::vector<double>, 3> part =
        face_tool_shares(g, w, tools, tool_cells(g, w, tools, false));
    for (int k = 0; k < w.n[2]; ++k)
      for (int j = 0; j < w.n[1]; ++j)
        for (int i = 0; i < w.n[0]; ++i)
          for (std::size_t d = 0; d < 3; ++d)
            EXPECT_EQ(part[d][w.index(i, j, k)], share[d][whole.index(w.lo[0] + i, j, k)]);
  }
}

TEST(ToolCells, DisplacedWaterIsConservedAndClosedCellsTakeNone) {
  const FluidGridSpec g = grid_of(6, 5, 7);
  const CellWindow own = whole_of(g);
  // A box 7 mm thick moved 0.3 mm along a skew direction over the interval.
  const Vec3 lo(0.005, -0.01, 0.009), hi(0.012, 0.03, 0.016), shift(0.0003, 0.0, 0.0001);
  ToolShape tool;
  tool.distance = box(lo + shift, hi + shift);
  tool.previous_distance = box(lo, hi);
  tool.velocity = shift / 1e-3;  // over an interval of 1 ms
  const ToolShape tools[] = {tool};
  ToolCells tc = tool_cells(g, own, tools, true);
  hand_over(own, tc, GrainStrain{});
  ToolShape before;
  before.distance = box(lo, hi);
  const ToolShape earlier[] = {before};
  const ToolCells tb = tool_cells(g, own, earlier, false);
  // A rigid box inside the grid displaces as much water ahead as it leaves behind: the
  // net change is ~0, so the hand-over is checked on it and on the gross change.
  double swept = 0.0, gross = 0.0, received = 0.0;
  int closed = 0;
  for (std::size_t a = 0; a < own.size(); ++a) {
    swept += tc.fraction[a] - tb.fraction[a];
    gross += std::abs(tc.fraction[a] - tb.fraction[a]);
    received += tc.displaced[a];
    if (tc.openness[a] == 0.0) {
      ++closed;
      EXPECT_EQ(tc.displaced[a], 0.0);
    }
  }
  EXPECT_GT(closed, 0);
  EXPECT_GT(gross, 0.5);  // cells' worth: the test moves water
  EXPECT_NEAR(received, swept, 1e-12 * gross);
}

// A plate 1.5 mm thick pushed 0.4 mm along x over the interval, its front face entering
// the cells of column x = 5 by 0.3 mm, where they close without sealing. The grid is
// also split in two windows as two ranks would hold it, the closing cells on one and
// the cells they hand water to on the other.
TEST(ToolCells, HandOverIsNetOfTheGrainsStrain) {
  const FluidGridSpec g = grid_of(8, 3, 6);
  const Vec3 lo(0.0184, -0.01, 0.0045), hi(0.0199, 0.03, 0.0185), shift(0.0004, 0.0, 0.0);
  ToolShape plate;
  plate.distance = box(lo + shift, hi + shift);
  plate.previous_distance = box(lo, hi);
  plate.velocity = shift / 1e-3;
  const ToolShape tools[] = {plate};
  const CellWindow whole = whole_of(g);
  ToolCells bare = tool_cells(g, whole, tools, true);
  hand_over(whole, bare, GrainStrain{});
  // The tool's displacement of each cell, by global index: grains moving with the tool
  // draw in exactly that.
  std::vector<double> df_of(whole.size(), 0.0);
  const ToolCells::Rings& x = bare.rings;
  int closing = 0;
  for (std::size_t e = 0; e < x.window.size(); ++e) {
    if (!x.exists[e]) continue;
    df_of[whole.index(x.cell[e][0], x.cell[e][1], x.cell[e][2])] = x.df[e];
  }
  for (std::size_t a = 0; a < whole.size(); ++a)
    if (bare.openness[a] > 0.0 && bare.openness[a] < 1.0) ++closing;
  ASSERT_GT(closing, 0);
  const GrainStrain with_tool = [&](int i, int j, int k) { return df_of[whole.index(i, j, k)]; };
  const GrainStrain none = [](int, int, int) { return 0.0; };

  // No grains: the same bits as the bare hand-over.
  ToolCells still = bare;
  hand_over(whole, still, none);
  EXPECT_EQ(still.displaced, bare.displaced);
  // Grains that leave each cell as fast as the tool enters it: no cell receives water
  // from a neighbour, each keeps its open part of its own displacement.
  ToolCells moving = bare;
  hand_over(whole, moving, with_tool);
  double handed = 0.0;
  for (std::size_t a = 0; a < whole.size(); ++a) {
    const std::size_t e = x.window.index(static_cast<int>(a % 8) + 2, static_cast<int>(a / 8 % 3) + 2,
                                         static_cast<int>(a / 24) + 2);
    EXPECT_DOUBLE_EQ(moving.displaced[a], bare.openness[a] > 0.0 ? bare.openness[a] * x.df[e] : 0.0) << a;
    handed += std::abs(bare.displaced[a] - moving.displaced[a]);
  }
  EXPECT_GT(handed, 0.1);  // cells' worth: the bare hand-over moved water ahead of the plate
  // Half the grains' strain: half the hand-over, in every cell.
  const GrainStrain half = [&](int i, int j, int k) { return 0.5 * with_tool(i, j, k); };
  ToolCells halfway = bare;
  hand_over(whole, halfway, half);
  for (std::size_t a = 0; a < whole.size(); ++a)
    EXPECT_NEAR(halfway.displaced[a], 0.5 * (bare.displaced[a] + moving.displaced[a]), 1e-15) << a;
  // Two windows (ranks) split along x: each owned cell receives the same bits.
  CellWindow left = whole, right = whole;
  left.n[0] = 6;
  right.lo[0] = 6;
  right.n[0] = 2;
  for (const CellWindow& w : {left, right}) {
    ToolCells part = tool_cells(g, w, tools, true);
    hand_over(w, part, half);
    for (int k = 0; k < w.n[2]; ++k)
      for (int j = 0; j < w.n[1]; ++j)
        for (int i = 0; i < w.n[0]; ++i)
          EXPECT_EQ(part.displaced[w.index(i, j, k)], halfway.displaced[whole.index(w.lo[0] + i, j, k)]);
  }
}

// A cache kept over 400 exchanges of a plate turning on an arm and a block hauled across
// the grid gives the bits of measuring every cell afresh, while it skips most of them and
// takes the earlier pose's fractions near the surface from the exchange before.
TEST(ToolCells, CacheSkipsCellsAndKeepsTheBits) {
  const FluidGridSpec g = grid_of(14, 3, 12);
  const CellWindow own = whole_of(g);
  const Vec3 axis(0.028, 0.0, 0.024), plate_lo(0.028, -0.01, 0.004), plate_hi(0.03, 0.03, 0.02);
  const double rate = 100.0, interval = 5e-5;  // 5 mrad an exchange
  const Vec3 haul(2.0, 0.0, 0.0), block_lo(0.0, -0.01, 0.0), block_hi(0.006, 0.03, 0.01);
  ToolCellCache cache;
  std::vector<std::vector<char>> ever_near(2);
  for (int e = 1; e <= 400; ++e) {
    // The earlier pose at the last exchange's time to the bit, as the engine's clock gives it.
    const double t = e * interval, t_before = (e - 1) * interval;
    ToolShape plate;
    plate.distance = turned_box(plate_lo, plate_hi, axis, rate * t);
    plate.previous_distance = turned_box(plate_lo, plate_hi, axis, rate * t_before);
    plate.rotating = true;
    plate.omega = Vec3(0.0, 0.0, rate);
    plate.centre = axis;
    plate.max_speed = rate * (plate_hi - axis).norm();  // the corner farthest from the axis (0.021 m)
    ToolShape block;
    block.distance = box(block_lo + haul * t, block_hi + haul * t);
    block.previous_distance = box(block_lo + haul * t_before, block_hi + haul * t_before);
    block.velocity = haul;
    block.max_speed = haul.norm();
    for (ToolShape* s : {&plate, &block}) {
      s->time = t;
      s->previous_time = t_before;
    }
    const ToolShape tools[] = {plate, block};
    const ToolCells fresh = tool_cells(g, own, tools, true);
    const ToolCells kept = tool_cells(g, own, tools, true, &cache);
    ASSERT_EQ(kept.fraction, fresh.fraction) << "exchange " << e;
    ASSERT_EQ(kept.openness, fresh.openness) << "exchange " << e;
    ASSERT_EQ(kept.rings.df, fresh.rings.df) << "exchange " << e;
    for (std::size_t c = 0; c < fresh.rings.v.size(); ++c) ASSERT_EQ(kept.rings.v[c], fresh.rings.v[c]) << c;
    for (std::size_t k = 0; k < 2; ++k) {
      ever_near[k].resize(cache.cells[k].size(), 0);
      for (std::size_t c = 0; c < cache.cells[k].size(); ++c)
        if (cache.cells[k][c].block != 0) ever_near[k][c] = 1;
    }
  }
  // The plate turns 2 rad and the block moves 40 mm: both cross many cells, yet most are kept.
  EXPECT_GT(cache.kept, 4 * cache.measured);
  EXPECT_GT(cache.samples_kept, 0u);
  // Near the surface the earlier pose is the last exchange's: measured once, not twice.
  EXPECT_GT(cache.reused, cache.measured / 4);
  // The samples' blocks follow the surface: fewer than the cells it ever came near.
  for (std::size_t k = 0; k < 2; ++k) {
    const auto near = static_cast<std::size_t>(std::count(ever_near[k].begin(), ever_near[k].end(), 1));
    EXPECT_LT(cache.samples[k].size() / kToolCellSamples, near) << "tool " << k;
  }
}

// The face shares of a turning plate and a hauled block over 400 exchanges: with the
// patch cache they are those of measuring every patch, bit for bit, and the cache keeps
// only the faces a surface crosses now. A servo-held tool is measured every time.
TEST(ToolCells, FaceShareCacheKeepsTheBits) {
  const FluidGridSpec g = grid_of(14, 3, 12);
  const CellWindow own = whole_of(g);
  const Vec3 axis(0.028, 0.0, 0.024), plate_lo(0.028, -0.01, 0.004), plate_hi(0.03, 0.03, 0.02);
  const double rate = 100.0, interval = 5e-5;
  const Vec3 haul(2.0, 0.0, 0.0), block_lo(0.0, -0.01, 0.0), block_hi(0.006, 0.03, 0.01);
  FaceShareCache cache, servo_cache;
  std::size_t most_crossed = 0;
  for (int e = 1; e <= 400; ++e) {
    const double t = e * interval;
    ToolShape plate;
    plate.distance = turned_box(plate_lo, plate_hi, axis, rate * t);
    plate.max_speed = rate * (plate_hi - axis).norm();
    ToolShape block;
    block.distance = box(block_lo + haul * t, block_hi + haul * t);
    block.max_speed = haul.norm();
    plate.time = block.time = t;
    const ToolShape tools[] = {plate, block};
    const ToolCells tc = tool_cells(g, own, tools, false);
    const auto fresh = face_tool_shares(g, own, tools, tc);
    const auto kept = face_tool_shares(g, own, tools, tc, &cache);
    for (std::size_t d = 0; d < 3; ++d) ASSERT_EQ(kept[d], fresh[d]) << "exchange " << e << " axis " << d;
    std::size_t crossed = 0;
    for (std::size_t k = 0; k < 2; ++k) {
      for (const auto& [face, patches] : cache.faces[k]) {
        // A cached face is one the surface crosses now: its centre within the face's reach.
        const int a = static_cast<int>(face % 3);
        const std::size_t c = face / 3;
        const int i = static_cast<int>(c % 14), j = static_cast<int>(c / 14 % 3),
                  l = static_cast<int>(c / 42);
        Vec3 centre = g.centre(i, j, l), normal;
        centre[a] -= 0.5 * g.spacing[a];
        Vec3 extent = g.spacing;
        extent[a] = 0.0;
        ASSERT_LT(std::abs(tools[k].distance(centre, normal)), 0.5 * extent.norm()) << "exchange " << e;
      }
      crossed += cache.faces[k].size();
    }
    most_crossed = std::max(most_crossed, crossed);
    ToolShape held = block;
    held.prescribed = false;
    const ToolShape servo[] = {held};
    const std::size_t before = servo_cache.patches_kept;
    const auto by_servo = face_tool_shares(g, own, servo, tool_cells(g, own, servo, false), &servo_cache);
    ASSERT_EQ(by_servo[0], face_tool_shares(g, own, servo, tool_cells(g, own, servo, false))[0]);
    ASSERT_EQ(servo_cache.patches_kept, before);
  }
  // Both tools cross many faces over the run, yet most patches of the crossed faces keep
  // their part from one exchange to the next.
  EXPECT_GT(cache.patches_kept, cache.patches_measured);
  EXPECT_GT(most_crossed, 0u);
  std::printf("face patches: %zu kept, %zu measured; at most %zu faces crossed at once\n", cache.patches_kept,
              cache.patches_measured, most_crossed);
}

// An earlier pose that is not the last exchange's (half an interval back) is measured,
// not taken from the cache.
TEST(ToolCells, CacheTakesTheEarlierPoseOnlyAtTheLastExchangesTime) {
  const FluidGridSpec g = grid_of(10, 2, 8);
  const CellWindow own = whole_of(g);
  const Vec3 haul(2.0, 0.0, 0.0), lo(0.0, -0.01, 0.0), hi(0.006, 0.03, 0.01);
  const double interval = 5e-5;
  for (const double back : {interval, 0.5 * interval}) {
    ToolCellCache cache;
    for (int e = 1; e <= 60; ++e) {
      const double t = e * interval, t_before = t - back;
      ToolShape block;
      block.distance = box(lo + haul * t, hi + haul * t);
      block.previous_distance = box(lo + haul * t_before, hi + haul * t_before);
      block.velocity = haul;
      block.max_speed = haul.norm();
      block.time = t;
      block.previous_time = t_before;
      const ToolShape tools[] = {block};
      ASSERT_EQ(tool_cells(g, own, tools, true, &cache).rings.df, tool_cells(g, own, tools, true).rings.df)
          << "exchange " << e << ", " << back << " s back";
    }
    if (back == interval)
      EXPECT_GT(cache.reused, 0u);
    else
      EXPECT_EQ(cache.reused, 0u);
  }
}

// A tool held by a servo moves as the engine integrates it, faster than any max_speed
// may say: the cache measures it every time.
TEST(ToolCells, CacheMeasuresAServoHeldToolEveryTime) {
  const FluidGridSpec g = grid_of(6, 2, 6);
  const CellWindow own = whole_of(g);
  ToolCellCache cache;
  for (int e = 0; e < 3; ++e) {
    ToolShape held;
    // It jumps 6 mm between exchanges with max_speed 0.
    held.distance = box(Vec3(0.002 + 0.006 * e, 0.0, 0.0), Vec3(0.006 + 0.006 * e, 0.008, 0.01));
    held.prescribed = false;
    held.time = e;
    const ToolShape tools[] = {held};
    EXPECT_EQ(tool_cells(g, own, tools, false, &cache).fraction, tool_cells(g, own, tools, false).fraction);
  }
  EXPECT_EQ(cache.kept, 0u);
}

}  // namespace
}  // namespace kerf
