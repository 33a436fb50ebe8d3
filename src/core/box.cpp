#include "kerf/core/box.hpp"

#include <string>

#include "kerf/core/error.hpp"

namespace kerf {

BinGrid::BinGrid(const Box& box, double min_size) : box_(box) {
  const Vec3 len = box.length();
  for (int d = 0; d < 3; ++d) {
    if (!(len[d] > 0.0)) throw Error("box has non-positive length on axis " + std::to_string(d));
    const int n = static_cast<int>(std::floor(len[d] / min_size));
    dims_[d] = n < 1 ? 1 : n;
    if (box.periodic[d] && dims_[d] < 3)
      throw InputError("domain", "periodic axis " + std::to_string(d) + " is " + std::to_string(len[d]) +
                                     " m long: needs at least 3 interaction ranges (" +
                                     std::to_string(3.0 * min_size) + " m)");
    size_[d] = len[d] / dims_[d];
    inv_size_[d] = 1.0 / size_[d];
  }
}

}  // namespace kerf
