#include "kerf/particles/history_records.hpp"

#include <algorithm>
#include <numeric>

namespace kerf {

void HistoryRecords::sort_unique() {
  const std::size_t n = keys.size();
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::sort(idx.begin(), idx.end(), [this](std::size_t a, std::size_t b) { return keys[a] < keys[b]; });
  HistoryRecords out;
  out.stride = stride;
  out.keys.reserve(n);
  out.values.reserve(values.size());
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = idx[k];
    if (!out.keys.empty() && out.keys.back() == keys[i]) continue;
    out.add(keys[i].first, keys[i].second, values.data() + i * static_cast<std::size_t>(stride));
  }
  *this = std::move(out);
}

}  // namespace kerf
