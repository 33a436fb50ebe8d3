#pragma once
// Contact history detached from the pair lists: the form it takes between a list
// teardown and the next build, and when it travels to another rank or a checkpoint.
// Keys are global ids, so records survive rebuilds, migration and restarts on other
// rank counts. Pair keys are (lower gid, higher gid); surface keys are (gid, surface).
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace kerf {

struct HistoryRecords {
  int stride = 0;
  std::vector<std::pair<std::int64_t, std::int64_t>> keys;
  std::vector<double> values;  ///< stride per key

  std::size_t size() const { return keys.size(); }
  void clear() {
    keys.clear();
    values.clear();
  }
  void add(std::int64_t a, std::int64_t b, const double* h) {
    keys.emplace_back(a, b);
    values.insert(values.end(), h, h + stride);
  }
  std::span<const double> value(std::size_t k) const {
    return {values.data() + k * static_cast<std::size_t>(stride), static_cast<std::size_t>(stride)};
  }
  /// Sort by key and drop duplicate keys (copies of one pair from two ranks are equal).
  void sort_unique();
};

/// True if all stride values are zero: such a contact carries no state worth keeping.
inline bool is_zero_history(const double* h, int stride) {
  for (int k = 0; k < stride; ++k)
    if (h[k] != 0.0) return false;
  return true;
}

}  // namespace kerf
