#pragma once
// ParaView output written with the VTK library: per output step one parallel particle
// file (.pvtp + one .vtp piece per rank) and one surface file (.vtp, rank 0), and a
// .pvd collection per stream so ParaView opens the whole run at once:
//   OUT/vtk/particles.pvd, OUT/vtk/particles_<step>.pvtp, OUT/vtk/particles_<step>_<rank>.vtp
//   OUT/vtk/surfaces.pvd,  OUT/vtk/surfaces_<step>.vtp
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "kerf/core/vec3.hpp"
#include "kerf/parallel/comm.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

/// One named triangulated surface at the current pose, for output.
struct SurfaceMesh {
  std::string name;
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
  Vec3 force = Vec3::Zero();  ///< written as cell data on every triangle of the surface
};

class VtkOutput {
 public:
  VtkOutput() = default;
  /// If resume_after_step >= 0, existing .pvd entries after that step are dropped (the
  /// files of later steps are left, they are overwritten as the run goes on).
  VtkOutput(const Comm& comm, const std::filesystem::path& dir, std::int64_t resume_after_step);

  /// Collective. Writes the owned particles (points at x; arrays radius, gid, material,
  /// velocity, omega, force, rank) and adds the step to particles.pvd.
  void write_particles(std::int64_t step, double time, ParticleStore& particles);
  /// Rank 0 writes (others return). Adds the step to surfaces.pvd.
  void write_surfaces(std::int64_t step, double time, const std::vector<SurfaceMesh>& surfaces);

 private:
  Comm comm_;
  std::filesystem::path dir_;
};

}  // namespace kerf
