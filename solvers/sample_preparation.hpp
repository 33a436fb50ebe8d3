#pragma once
// Sample preparation on the step loop: place spheres small and without overlap, grow them
// to full size in a closed region without friction, then settle under gravity with the
// deck's friction. The settled bed is saved as an HDF5 bed file.
#include <filesystem>

#include "kerf/core/deck.hpp"
#include "kerf/setup/simulation.hpp"

namespace kerf {

struct PreparedBed {
  std::int64_t particles = 0;
  double porosity = 0.0;  ///< measured in the interior of the region
  double wall_seconds = 0.0;
};

/// Fills sim.particles with a settled bed per particles.generate (collective). The
/// Simulation must be configured (materials, walls) but hold no particles.
PreparedBed prepare_bed(const Deck& deck, Simulation& sim);

/// Writes the owned particles as a bed file (a checkpoint at rest, no history) with the
/// generation settings so a later run can tell whether it may reuse it.
void save_bed(Simulation& sim, const std::filesystem::path& file, const std::string& settings);
/// The generation settings stored in a bed file ("" if none or unreadable).
std::string bed_settings(const std::filesystem::path& file);

}  // namespace kerf
