#pragma once
// Reading initial spheres from CSV files and giving them global ids.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "kerf/core/box.hpp"

namespace kerf {

struct SphereRecord {
  Vec3 x = Vec3::Zero();
  double radius = 0.0;
  std::int64_t gid = -1;
  Vec3 v = Vec3::Zero();
  bool has_velocity = false;
};

/// CSV with a header naming at least x, y, z and radius (any order, extra columns
/// ignored); optional vx, vy, vz give initial velocities. InputError (at `key_path`) for a missing file, a
/// bad header, a line that is not numeric, or a radius <= 0, naming the line.
std::vector<SphereRecord> read_sphere_csv(const std::filesystem::path& file, const std::string& key_path);

/// Global ids 0..n-1 in layered cell order over the box (cells of about a diameter,
/// thinnest layers slowest): particles near in space get near ids, which keeps the
/// id-ordered force loop cache friendly.
void assign_spatial_ids(std::vector<SphereRecord>& spheres, const Box& box);

}  // namespace kerf
