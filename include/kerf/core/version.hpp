#pragma once
#include <string>

namespace kerf {

std::string version();       ///< "0.1.0"
std::string git_describe();  ///< `git describe` of the build (configure time unless set)
/// The kerf executable sets the commit it was built from, at start-up.
void set_git_describe(const std::string& describe);
std::string build_type();
std::string compiler();

}  // namespace kerf
