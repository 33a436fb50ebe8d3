#pragma once
// Rigid clumps of overlapping spheres: the mass properties of the union (each point of an
// overlap counted once) and the built-in shapes. A clump shape is stored as a template in
// its principal frame, scaled to a unit bounding radius, and sized per particle.
#include <vector>

#include "kerf/core/vec3.hpp"

namespace kerf {

struct SphereUnion {
  std::vector<Vec3> centres;
  std::vector<double> radii;
};

/// Volume, centroid and inertia tensor about the centroid of a union of spheres, per
/// unit density.
struct MassProperties {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};

/// Integrates over the union in columns along z on an n x n grid of the bounding box's
/// x-y extent: along each column the union of the spheres' chords is formed exactly, so
/// the z integrals are exact and only the x-y quadrature (midpoint) has an error, which
/// falls as n^-1.5 at the silhouette (doc/physics.md "Clumps").
MassProperties union_mass_properties(const SphereUnion& shape, int n = 400);

/// A clump shape in its principal frame: member centres relative to the centre of mass,
/// scaled so that the bounding sphere about the centre of mass has radius 1.
struct ClumpTemplate {
  std::vector<Vec3> offsets;
  std::vector<double> radii;
  double volume = 0.0;          ///< of the union, per unit bounding radius cubed
  Vec3 inertia = Vec3::Zero();  ///< principal moments per unit density and bounding radius^5
};

ClumpTemplate clump_template(const SphereUnion& shape, int n = 400);

/// Four equal spheres at the corners of a regular tetrahedron whose edge (the centre
/// distance) is `spacing` times the sphere diameter: spacing < 1 overlaps them.
SphereUnion tetrahedral_clump(double spacing);

}  // namespace kerf
