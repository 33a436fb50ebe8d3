#pragma once
// Random sphere placement for sample preparation: the particle count that fills a
// region at a target porosity, placed without overlap at a reduced size (random
// sequential addition), ready to be grown to full size and settled by the step loop.
#include <cstdint>
#include <vector>

#include "kerf/setup/particle_input.hpp"

namespace kerf {

struct GenerateSpec {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  double radius_min = 0.0, radius_max = 0.0;
  double porosity = 0.4;
  std::uint64_t seed = 1;
};

/// Number of spheres with radii uniform in [rmin, rmax] whose volume is (1 - n) V.
std::int64_t sphere_count_for_porosity(const GenerateSpec& spec);

/// Places `count` spheres (default: sphere_count_for_porosity(spec)) with final radii in the region,
/// at positions where spheres of radius `scale * radius` do not overlap each other or the
/// region faces. Deterministic for a seed. InputError if the count cannot be placed.
std::vector<SphereRecord> place_spheres(const GenerateSpec& spec, double scale, std::int64_t count = -1);

}  // namespace kerf
