#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace kerf {

/// The paths of the shared objects this process has loaded whose file name begins with
/// `stem` (e.g. "libblas.so"), in load order: the BLAS a run's PETSc actually called, for
/// run.json, since the system's libblas.so.3 may be any of several implementations.
std::vector<std::string> loaded_libraries(std::string_view stem);

/// The BLAS and LAPACK libraries loaded (libblas, libopenblas, liblapack), in load order.
std::vector<std::string> loaded_blas();

}  // namespace kerf
