#include "kerf/core/version.hpp"

namespace kerf {

std::string version() { return KERF_VERSION; }
namespace {
std::string& git_stamp() {
  static std::string stamp = KERF_GIT_DESCRIBE;
  return stamp;
}
}  // namespace

std::string git_describe() { return git_stamp(); }
void set_git_describe(const std::string& describe) { git_stamp() = describe; }
std::string build_type() { return KERF_BUILD_TYPE; }
std::string compiler() { return KERF_CXX_COMPILER; }

}  // namespace kerf
