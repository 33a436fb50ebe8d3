#pragma once
// Tools in the pore-pressure grid (doc/pore_water.md "Tools in the grid"). A tool
// occupies a volume fraction f of each cell. Over a coupling interval the change of f
// is the water the tool displaces, so f must be continuous in the tool's pose: each of
// 4 x 4 x 4 sub-cells counts the part of itself behind the locally flat surface, a
// linear ramp of the signed distance at its centre over the sub-cell's extent along
// the normal (exact for a plane parallel to a cell face).
//
// An impermeable tool thinner than a cell must still stop the water, yet the water it
// pushes out of the cell it is entering must get out. A cell therefore closes as its
// tool fraction grows (its openness r falls smoothly from 1 at f = 0 to 0 at
// kToolSeal), and the part 1 - r of the water displaced in it goes to those of its six
// neighbours the tool moves towards (water it pushes) or away from (water it draws), in
// proportion to their openness and to the tool's velocity along each: the water of a
// closing cell must not cross a thin plate. What is handed over is net of the grains'
// own strain in the closing cell, whose source fades with its openness too. The tools'
// part is recomputed from their shapes now and one interval earlier: the same bits on
// any rank count. A cell far from a tool's surface is wholly in or out of it until the
// tool has moved the cell's slack; a ToolCellCache remembers that, so such cells are not
// measured again (the bits stay the same: they would give the same 0 or 1), and it keeps
// each cell's fraction now for the next exchange, whose earlier pose this one is.
#include <array>
#include <cmath>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

#include "kerf/core/vec3.hpp"
#include "kerf/fluid/pressure_grid.hpp"

namespace kerf {

/// Signed distance from x to a surface (negative inside the solid), and its unit normal.
using DistanceFunction = std::function<double(const Vec3& x, Vec3& normal)>;

/// A tool as the coupling sees it, at its current pose.
struct ToolShape {
  DistanceFunction distance;  ///< now
  /// The same at the pose one coupling interval earlier: what the tool swept since is the
  /// water it displaced. Empty: no displacement (the set-up's coarse-graining).
  DistanceFunction previous_distance;
  double signed_distance(const Vec3& x) const {
    Vec3 normal;
    return distance(x, normal);
  }
  Vec3 velocity = Vec3::Zero();
  Vec3 omega = Vec3::Zero();   ///< spin of a rotating tool [1/s]
  Vec3 centre = Vec3::Zero();  ///< a point on its axis now
  bool rotating = false;
  double max_speed = 0.0;  ///< fastest point of the tool [m/s]
  /// Whether the tool moves as its kinematics say (not held by a servo): then no point of
  /// it moves faster than max_speed.
  bool prescribed = true;
  double time = 0.0;           ///< the moment `distance` describes [s]
  double previous_time = 0.0;  ///< the moment `previous_distance` describes [s]
  /// How much earlier previous_distance's pose is [s] (0 without one).
  double interval() const { return previous_distance ? std::abs(time - previous_time) : 0.0; }
  /// Velocity of the tool's material at x.
  Vec3 velocity_at(const Vec3& x) const {
    return rotating ? Vec3(velocity + omega.cross(x - centre)) : velocity;
  }
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
};

/// Tool fraction in [0, 1] of the cell centred at `centre` with edge lengths `spacing`.
double cell_tool_fraction(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing);
/// The same, given the signed distance at the centre.
double cell_tool_fraction(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing,
                          double centre_distance);
/// How far from a tool's surface a cell's centre must be for the cell to lie wholly on
/// one side: half the cell's diagonal.
inline double tool_fraction_reach(const Vec3& spacing) { return 0.5 * spacing.norm(); }

/// Sub-cell samples per cell (4 a side).
inline constexpr std::size_t kToolCellSamples = 64;

/// Tool share in [0, 1] of the lower face on `axis` of the cell centred at `centre` (the
/// square at centre - spacing[axis] / 2 e_axis): each of 4 x 4 patches of the face counts
/// the part of itself behind the locally flat surface (a ramp of the signed distance at
/// its centre over its extent along the normal, which lies in the face). A plane
/// parallel to the face covers all of it or none of it.
double face_tool_share(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing, int axis);

/// What tool_cells keeps between exchanges to skip what a tool cannot have changed: per
/// tool and cell, and per sub-cell sample of the cells near its surface, when it was last
/// measured, by how much it was then farther from the surface than needed to lie wholly
/// in or out (negative: not that far), and its fraction then (0 or 1 when the slack is
/// not negative). A surface point moves at most max_speed |t - t0|, and the signed
/// distance is 1-Lipschitz in the point (its normal a unit vector), so while that is
/// below the slack the cell or sample keeps its fraction. A tool's earlier pose is, from
/// one exchange to the next, the pose the last exchange measured it at (previous_time
/// equal to that exchange's time): a cell measured then gives that fraction as its
/// earlier one. The cache empties itself when the window or the tools change.
struct ToolCellCache {
  /// A cell's or a sample's last measurement.
  struct Measured {
    double time = 0.0;
    double slack = -1.0;
    double fraction = 0.0;
  };
  struct Cell : Measured {
    std::size_t block = 0;  ///< its samples' block in `samples`, from 1 (0: none)
    bool measured = false;  ///< time and fraction are a measurement (not the defaults)
  };
  CellWindow window;
  std::vector<double> max_speed;               ///< per tool, as the entries were measured
  std::vector<std::vector<Cell>> cells;        ///< [tool][cell of window]
  std::vector<std::vector<Measured>> samples;  ///< [tool][(block - 1) * kToolCellSamples + sample]
  /// [tool]: blocks of cells that have since left the surface, for the next to come near
  /// it (so the blocks follow the surface, not all the cells it ever swept).
  std::vector<std::vector<std::size_t>> free_blocks;
  std::size_t measured = 0;      ///< cells measured, all tools together (for tests)
  std::size_t kept = 0;          ///< cells whose fraction the cache gave
  std::size_t samples_kept = 0;  ///< samples whose part the cache gave
  std::size_t reused = 0;        ///< earlier fractions that were the last exchange's now
};

/// Patches of a face (4 a side) that face_tool_share samples.
inline constexpr std::size_t kToolFacePatches = 16;

/// What face_tool_shares keeps between exchanges, as ToolCellCache does for the sub-cell
/// samples: per tool, the patches of each face its surface crosses (keyed by the face,
/// the cell's global index times 3 plus the axis), each with the slack by which it was
/// farther from the surface than half its diagonal when last measured. While the tool has
/// moved less than that slack, the patch is wholly in or out as it was and is not measured
/// again (the same bits). A face the surface no longer crosses gives its patches back. A
/// servo-held tool is measured every time. The cache empties itself when the tools change.
struct FaceShareCache {
  /// A crossed face's patches, and the exchange that last found the surface crossing it.
  struct Face {
    std::array<ToolCellCache::Measured, kToolFacePatches> patches;
    std::size_t exchange = 0;
  };
  std::vector<double> max_speed;                             ///< per tool, as the entries were measured
  std::vector<std::unordered_map<std::size_t, Face>> faces;  ///< [tool]: face -> its patches
  std::size_t exchanges = 0;                                 ///< calls so far
  std::size_t patches_measured = 0;                          ///< patches sampled (for tests)
  std::size_t patches_kept = 0;                              ///< patches whose part the cache gave
};

/// Tool fraction at which a cell is closed: impermeable, no source of its own.
inline constexpr double kToolSeal = 0.1;
/// Openness of a cell with tool fraction f: 1 - smoothstep(f / kToolSeal).
double cell_openness(double f);

/// The tools in the owned cells of a grid, each vector indexed like `own`.
struct ToolCells {
  std::vector<double> fraction;   ///< f now, all tools together (at most 1)
  std::vector<double> openness;   ///< r(f)
  std::vector<double> displaced;  ///< tool volume fraction that entered over the interval,
                                  ///< as the cell's water receives it (after hand-over)
  /// What the hand-over needs on the owned cells and two rings around them (a cell takes
  /// water from its neighbours in proportion to its openness among theirs).
  struct Rings {
    CellWindow window;
    std::vector<double> f, df, r;
    std::vector<Vec3> v;                   ///< velocity of the tool that displaced the most
    std::vector<std::array<int, 3>> cell;  ///< global (wrapped) indices; only where `exists`
    std::vector<char> exists;              ///< inside the grid (or wrapped on a periodic axis)
  } rings;
};
/// Fractions, openness and what the hand-over needs; `displaced` stays zero until
/// hand_over() fills it. `displaces`: whether the tools' previous_distance gives a
/// displacement.
/// A `cache` (kept by the caller from one exchange to the next) skips the cells no tool
/// can have reached since it last measured them; the result is the same to the bit.
ToolCells tool_cells(const FluidGridSpec& grid, const CellWindow& own, std::span<const ToolShape> tools,
                     bool displaces, ToolCellCache* cache = nullptr);
/// The tools' share of the lower face on each axis of every owned cell, all tools
/// together (at most 1), each vector indexed like `own`: the grains cross a face through
/// its open part only (doc/pore_water.md "The faces a tool covers"). A face between two
/// cells that `tc` found both wholly out of the tools, or both wholly in, is 0 or 1
/// without being measured; the lower face of a closed axis's first cell is measured
/// unless its cell is wholly in or out. A `cache` (kept by the caller from one exchange to
/// the next) skips the patches no tool can have reached since; the result is the same to
/// the bit.
std::array<std::vector<double>, 3> face_tool_shares(const FluidGridSpec& grid, const CellWindow& own,
                                                    std::span<const ToolShape> tools, const ToolCells& tc,
                                                    FaceShareCache* cache = nullptr);
/// The grains' own strain over the interval in cell (i, j, k) (global indices, within
/// one ring of the owned cells): the volume fraction of water they draw in, q T.
using GrainStrain = std::function<double(int i, int j, int k)>;
/// Recomputes `displaced` with each closing cell handing over the tool volume entering it
/// net of the water its own grains draw in: a blade that pushes its grains out of the
/// cell at its own speed squeezes no water into the cell ahead. Empty `grain_strain`:
/// bare water, a closing cell handing over all the tool volume entering it.
void hand_over(const CellWindow& own, ToolCells& tc, const GrainStrain& grain_strain);

}  // namespace kerf
