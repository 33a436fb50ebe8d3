#pragma once
#include <string>

namespace kerf {

std::string version();       ///< "0.1.0"
std::string git_describe();  ///< `git describe` at configure time
std::string build_type();
std::string compiler();

}  // namespace kerf
