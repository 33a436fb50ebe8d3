#include <H5public.h>
#include <metis.h>
#include <mpi.h>
#include <petscversion.h>
#include <vtkVersion.h>

#include <Eigen/Core>
#include <cstdio>
#include <sstream>

#include "commands.hpp"
#include "kerf/contact/contact_models.hpp"
#include "kerf/core/error.hpp"
#include "kerf/core/loaded_libraries.hpp"
#include "kerf/core/version.hpp"
#include "kerf/setup/deck_schema.hpp"

namespace kerf {

namespace {

std::string blas_line() {
  std::string line;
  for (const std::string& path : loaded_blas()) line += (line.empty() ? "" : ", ") + path;
  return line.empty() ? "none loaded" : line;
}

}  // namespace

int info_command(bool deck_reference) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank != 0) return kExitOk;
  if (deck_reference) {
    std::fputs(schema::to_markdown(run_deck_schema(), "kerf deck reference").c_str(), stdout);
    return kExitOk;
  }
  char mpi[MPI_MAX_LIBRARY_VERSION_STRING];
  int len = 0;
  MPI_Get_library_version(mpi, &len);
  std::string mpi_line(mpi, static_cast<std::size_t>(len));
  if (const auto nl = mpi_line.find_first_of("\n,"); nl != std::string::npos) mpi_line.resize(nl);
  std::ostringstream s;
  s << "kerf " << version() << " (" << git_describe() << ")\n"
    << "build       " << build_type() << ", " << compiler() << ", C++20, -ffp-contract=off\n"
    << "MPI         " << mpi_line << "\n"
    << "PETSc       " << PETSC_VERSION_MAJOR << "." << PETSC_VERSION_MINOR << "." << PETSC_VERSION_SUBMINOR
    << "\n"
    << "BLAS        " << blas_line() << "\n"
    << "HDF5        " << H5_VERS_MAJOR << "." << H5_VERS_MINOR << "." << H5_VERS_RELEASE << " (parallel)\n"
    << "METIS       " << METIS_VER_MAJOR << "." << METIS_VER_MINOR << "." << METIS_VER_SUBMINOR << "\n"
    << "VTK         " << vtkVersion::GetVTKVersion() << "\n"
    << "Eigen       " << EIGEN_WORLD_VERSION << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION
    << "\n"
    << "contact     ";
  for (const auto& m : kContactModels) s << m.name << " ";
  s << "\n";
  std::fputs(s.str().c_str(), stdout);
  return kExitOk;
}

}  // namespace kerf
