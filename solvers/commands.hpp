#pragma once
// The subcommands of the kerf program. Each returns the process exit code.
#include <cstdint>
#include <string>
#include <vector>

namespace kerf {

struct RunOptions {
  std::string deck;
  std::vector<std::string> overrides;  ///< --set key.path=value
  std::string out;                     ///< output folder
  std::string restart;                 ///< "", "auto" or a checkpoint file
  bool quiet = false;
  std::int64_t warmup = 0;  ///< steps left out of the reported throughput
  std::string petsc_args;   ///< PETSc options given on the command line (-fluid_...)
};

struct PrepareOptions {
  std::string deck;
  std::vector<std::string> overrides;
  std::string out;  ///< the bed file (.h5) to write
};

int run_command(const RunOptions& opts);
int prepare_command(const PrepareOptions& opts);
int info_command(bool deck_reference);

}  // namespace kerf
