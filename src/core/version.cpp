#include "kerf/core/version.hpp"

namespace kerf {

std::string version() { return KERF_VERSION; }
std::string git_describe() { return KERF_GIT_DESCRIBE; }
std::string build_type() { return KERF_BUILD_TYPE; }
std::string compiler() { return KERF_CXX_COMPILER; }

}  // namespace kerf
