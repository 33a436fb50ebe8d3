// kerf: discrete element simulation of underwater excavation.
//   kerf run case.yaml --out DIR [--set key=value ...] [--restart auto|FILE]
//   kerf prepare bed.yaml --out bed.h5 [--set key=value ...]
//   kerf info [--deck-reference]
#include <mpi.h>
#include <petscsys.h>

#include <CLI/CLI.hpp>
#include <cstdio>

#include "commands.hpp"
#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"
#include "kerf/core/version.hpp"
#include "kerf_build_git_describe.hpp"

namespace {

int dispatch(int argc, char** argv) {
  CLI::App app{"kerf: DEM simulation of underwater excavation"};
  app.require_subcommand(1);

  kerf::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "run a case deck");
  run_cmd->add_option("deck", run.deck, "case deck (YAML)")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("--out,-o", run.out, "output folder")->required();
  run_cmd->add_option("--set,-s", run.overrides, "override a deck key: path.to.key=value (repeatable)");
  run_cmd->add_option("--restart", run.restart,
                      "continue from a checkpoint file, or 'auto' for the newest in OUT/checkpoint");
  run_cmd->add_flag("--quiet,-q", run.quiet, "no progress lines");
  run_cmd->add_option("--warmup", run.warmup, "steps left out of the reported throughput (benchmarks)")
      ->check(CLI::NonNegativeNumber);
  // PETSc options for the pore-pressure solver (-fluid_ksp_type cg, -fluid_ksp_monitor, ...)
  // pass through to PETSc's options database.
  run_cmd->allow_extras();

  kerf::PrepareOptions prep;
  auto* prep_cmd = app.add_subcommand("prepare", "generate and settle a bed, save it as HDF5");
  prep_cmd->add_option("deck", prep.deck, "deck with particles.source: generate")
      ->required()
      ->check(CLI::ExistingFile);
  prep_cmd->add_option("--out,-o", prep.out, "bed file to write (.h5)")->required();
  prep_cmd->add_option("--set,-s", prep.overrides, "override a deck key: path.to.key=value");

  bool deck_reference = false;
  auto* info_cmd = app.add_subcommand("info", "version, build options and linked libraries");
  info_cmd->add_flag("--deck-reference", deck_reference, "print the deck reference (markdown)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (rank != 0) return e.get_exit_code() == 0 ? 0 : kerf::kExitInput;
    const int code = app.exit(e);
    return code == 0 ? 0 : kerf::kExitInput;
  }
  if (*run_cmd) {
    for (const std::string& extra : run_cmd->remaining()) {
      if (extra.rfind("-fluid_", 0) != 0 && (run.petsc_args.empty() || extra.rfind('-', 0) == 0))
        throw kerf::InputError(
            extra, "unknown argument; PETSc options of the pore-pressure solver start with -fluid_");
      run.petsc_args += (run.petsc_args.empty() ? "" : " ") + extra;
    }
    kerf::log::set_quiet(run.quiet);
    return kerf::run_command(run);
  }
  if (*prep_cmd) return kerf::prepare_command(prep);
  return kerf::info_command(deck_reference);
}

}  // namespace

int main(int argc, char** argv) {
  kerf::set_git_describe(KERF_BUILD_GIT_DESCRIBE);
  MPI_Init(&argc, &argv);
  // PETSc runs on the MPI kerf started; its options come from the deck and the run line.
  if (PetscInitializeNoArguments() != 0) {
    std::fprintf(stderr, "kerf: PETSc failed to initialise\n");
    MPI_Abort(MPI_COMM_WORLD, kerf::kExitInternal);
  }
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  kerf::log::set_rank(rank);
  int code = kerf::kExitOk;
  try {
    code = dispatch(argc, argv);
  } catch (const kerf::InputError& e) {
    if (rank == 0) std::fprintf(stderr, "kerf: input error:\n%s\n", e.what());
    code = kerf::kExitInput;
  } catch (const kerf::GuardError& e) {
    if (rank == 0) std::fprintf(stderr, "kerf: run stopped: %s\n", e.what());
    code = kerf::kExitGuard;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kerf: internal error (rank %d): %s\n", rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, kerf::kExitInternal);
  }
  PetscFinalize();
  MPI_Finalize();
  return code;
}
