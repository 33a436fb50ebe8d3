#pragma once
// Built-in tool shapes as closed triangle meshes, wound outwards, in each tool's own
// frame; place() puts one into the world (doc/deck.md, tools of type mesh_blade, pick,
// pdc_cutter, cutter_head and saw_disc). Angles are in radians here.
#include <array>
#include <vector>

#include "kerf/core/vec3.hpp"

namespace kerf {

struct MeshData {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// The BladeTool's cuboid plate as a mesh (the same 8 corners, in world coordinates).
MeshData blade_mesh(const Vec3& edge, double width, double height, double thickness, double angle);

enum class PickTip { Cone, Wedge };
/// A point-attack pick or chisel: tip at the origin, body along +z. Cone: a cone of apex
/// angle `tip_angle` on a round shank of `diameter`. Wedge: a chisel edge along y of width
/// `diameter`, faces at `tip_angle` to each other, on a square shank.
MeshData pick_mesh(PickTip tip, double diameter, double tip_angle, double shank_length, int segments);

/// A PDC cutter: a cylinder of `diameter` and `thickness` whose cutting face looks along
/// +x, raked back by `back_rake` (face normal (cos b, 0, -sin b): the body rises behind
/// the face), with an optional chamfer of radial `chamfer_width` at `chamfer_angle` to
/// the face. The origin is the cutting tip: the lowest point of the face's outer rim and
/// of the whole cutter.
MeshData pdc_mesh(double diameter, double thickness, double back_rake, double chamfer_width,
                  double chamfer_angle, int segments);

/// A cutter head: `blades` flat blades on a ring of outer `radius` about +z. Blade k's
/// cutting edge runs along z (from 0 to blade_length) at radius `radius`, azimuth 2 pi k /
/// blades; its working face looks along the direction a positive rotation about +z moves
/// it, at `cutting_angle` to the tangent, and it reaches inwards by blade_height. The
/// ring (an annulus of ring_width) lies in z in [-ring_thickness, 0].
MeshData cutter_head_mesh(int blades, double radius, double blade_length, double blade_height,
                          double blade_thickness, double cutting_angle, double ring_width,
                          double ring_thickness, int segments);

/// A diamond saw disc about +z: a disc of `diameter` and `thickness` centred at the
/// origin, with `segments` blocks on its rim (tangential segment_width, radial
/// segment_height beyond the rim, axial segment_thickness).
MeshData saw_disc_mesh(double diameter, double thickness, int segments, double segment_width,
                       double segment_height, double segment_thickness, int sides);

/// Rotations about x, then y, then z by the angles of `degrees`.
Mat3 orientation_matrix(const Vec3& degrees);
/// x -> position + rotation * (scale * x) for every vertex.
void place(MeshData& mesh, const Vec3& position, const Mat3& rotation, double scale = 1.0);

}  // namespace kerf
