#pragma once
// Numbers in messages (input errors, run stops): short, and the same format everywhere.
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
