#pragma once
// Deck -> pore water of a run (doc/physics.md "Pore water", doc/deck.md "fluid").
// Needs the particles (mean diameter, bed porosity, cut depth), so it runs after they are
// loaded and before anything is written; every input error is raised here.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "kerf/core/deck.hpp"
#include "kerf/fluid/pressure_grid.hpp"
#include "kerf/io/checkpoint.hpp"
#include "kerf/setup/simulation.hpp"

namespace kerf {

/// fluid.coupling_interval 0 takes the stability limit, but no more than this many steps.
inline constexpr std::int64_t kCouplingIntervalFromLimitCap = 10;
/// In a bonded bed the start-up estimate, whose only spring is the water, was measured
/// 1.4-1.75 times the true limit (doc/pore_water.md, "Bonded rock: the limit measured"):
/// the advised interval, and coupling_interval 0's choice, is this share of it.
inline constexpr double kBondedCouplingShare = 0.5;

/// Resolves fluid.mode (auto picks drained or darcy from the regime estimate), builds
/// the coupled pressure grid for darcy and checks the coupling stability limit.
/// `petsc_args`: PETSc options from the command line (they win over fluid.petsc_options).
/// `restart`: a checkpoint to take the pressure from (empty for a fresh run).
void configure_fluid(const Deck& deck, Simulation& sim, const std::string& petsc_args,
                     const std::filesystem::path& restart);

/// The tools of a run as the coupling sees them, at their current pose; with
/// `interval_steps` > 0 also at their pose that many steps ago (the water they displaced
/// since), at the time the engine's clock had then to the bit.
std::vector<ToolShape> tool_shapes(const Simulation& sim, std::int64_t interval_steps = 0);

/// This rank's owned cells of the pore grid as a checkpoint block named `name` (values 0).
GridBlock owned_grid_block(const PressureGrid& grid, const std::string& name);

/// The checkpoint's grid fields of the oscillation watch: each cell's last pressure
/// change, its growing flips in a row and the most in a row so far.
inline constexpr const char* kOscillationWatchFields[3] = {"oscillation_last_change", "oscillation_flips",
                                                           "oscillation_longest_flips"};

}  // namespace kerf
