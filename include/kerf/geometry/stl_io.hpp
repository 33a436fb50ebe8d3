#pragma once
// STL files: read (ASCII and binary, told apart by the size a binary file must have) and
// written (for exporting generated tools and the round-trip test). STL stores every
// triangle with its own three corners; reading welds identical corners into shared
// vertices, so that neighbouring triangles share their edges.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "kerf/core/vec3.hpp"

namespace kerf {

struct StlData {
  std::vector<Vec3> vertices;                 ///< welded: each distinct corner once
  std::vector<std::array<int, 3>> triangles;  ///< in file order, winding as in the file
  std::vector<Vec3> normals;                  ///< the facet normals the file gives
  bool binary = false;
  std::size_t corners = 0;  ///< corners read (3 per facet) before welding
};

/// Reads an STL file. Throws Error with a message naming the file and what is wrong
/// (missing, truncated, a token out of place with its line).
StlData read_stl(const std::filesystem::path& file);

/// Merges vertices with identical coordinates; `triangles` are renumbered.
void weld_vertices(std::vector<Vec3>& vertices, std::vector<std::array<int, 3>>& triangles);

/// Writes a mesh as STL (facet normals from the winding). ASCII numbers carry 17
/// significant digits (a double survives the round trip); binary stores 32-bit floats.
void write_stl(const std::filesystem::path& file, const std::vector<Vec3>& vertices,
               const std::vector<std::array<int, 3>>& triangles, bool binary,
               const std::string& name = "kerf");

}  // namespace kerf
