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
// part is recomputed from their shapes now and one interval earlier: no state, and the
// same bits on any rank count.
#include <array>
#include <functional>
#include <span>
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
  /// Velocity of the tool's material at x.
  Vec3 velocity_at(const Vec3& x) const {
    return rotating ? Vec3(velocity + omega.cross(x - centre)) : velocity;
  }
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
};

/// Tool fraction in [0, 1] of the cell centred at `centre` with edge lengths `spacing`.
double cell_tool_fraction(const DistanceFunction& distance, const Vec3& centre, const Vec3& spacing);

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
ToolCells tool_cells(const FluidGridSpec& grid, const CellWindow& own, std::span<const ToolShape> tools,
                     bool displaces);
/// The grains' own strain over the interval in cell (i, j, k) (global indices, within
/// one ring of the owned cells): the volume fraction of water they draw in, q T.
using GrainStrain = std::function<double(int i, int j, int k)>;
/// Recomputes `displaced` with each closing cell handing over the tool volume entering it
/// net of the water its own grains draw in: a blade that pushes its grains out of the
/// cell at its own speed squeezes no water into the cell ahead. Empty `grain_strain`:
/// bare water, a closing cell handing over all the tool volume entering it.
void hand_over(const CellWindow& own, ToolCells& tc, const GrainStrain& grain_strain);

}  // namespace kerf
