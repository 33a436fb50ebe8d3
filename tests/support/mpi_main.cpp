// GoogleTest main for tests that run the step loop (which needs MPI, even on one rank).
#include <gtest/gtest.h>
#include <mpi.h>

#include "kerf/core/log.hpp"

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  kerf::log::set_rank(rank);
  kerf::log::set_quiet(true);
  ::testing::InitGoogleTest(&argc, argv);
  if (rank != 0) ::testing::GTEST_FLAG(output) = "";
  const int code = RUN_ALL_TESTS();
  MPI_Finalize();
  return code;
}
