#pragma once
// Numbers in input-error messages: short, and the same format everywhere in setup.
#include <sstream>
#include <string>

namespace kerf {

inline std::string number_text(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace kerf
