#pragma once
// Numbers in messages (input errors, run stops): short, and the same format everywhere.
#include <sstream>
#include <string>

#include "kerf/core/vec3.hpp"

namespace kerf {

inline std::string number_text(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

/// "(x, y, z)", each with 6 digits.
inline std::string vec_text(const Vec3& v) {
  std::ostringstream s;
  s.precision(6);
  s << '(' << v.x() << ", " << v.y() << ", " << v.z() << ')';
  return s.str();
}

}  // namespace kerf
