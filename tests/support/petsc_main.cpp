// GoogleTest main for tests of the pore-pressure grid and the coupling: PETSc starts MPI
// and reads its options (-fluid_ksp_type ...) from the command line.
#include <gtest/gtest.h>
#include <petscsys.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  PetscInitialize(&argc, &argv, nullptr, nullptr);
  const int result = RUN_ALL_TESTS();
  PetscFinalize();
  return result;
}
