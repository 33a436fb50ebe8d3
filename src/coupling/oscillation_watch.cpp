#include "kerf/coupling/oscillation_watch.hpp"

#include <algorithm>
#include <cmath>

#include "kerf/core/error.hpp"

namespace kerf {

OscillationWatch::OscillationWatch(int flips_needed, double swing_share)
    : flips_needed_(flips_needed), swing_share_(swing_share) {
  if (flips_needed < 2 || !(swing_share > 0.0))
    throw Error("OscillationWatch: flips_needed must be >= 2 and swing_share > 0");
}

std::optional<OscillationAlarm> OscillationWatch::observe(std::span<const double> pressure,
                                                          std::span<const double> ambient) {
  const std::size_t n = pressure.size();
  if (ambient.size() != n) throw Error("OscillationWatch: one ambient pressure a cell");
  if (last_pressure_.size() != n) {
    last_pressure_.assign(pressure.begin(), pressure.end());
    last_change_.assign(n, 0.0);
    flips_.assign(n, 0);
    longest_cell_.assign(n, 0);
    return std::nullopt;
  }
  std::optional<OscillationAlarm> alarm;
  double worst = 0.0;
  for (std::size_t c = 0; c < n; ++c) {
    const double change = pressure[c] - last_pressure_[c];
    const bool growing_flip = change * last_change_[c] < 0.0 && std::abs(change) > std::abs(last_change_[c]);
    flips_[c] = growing_flip ? flips_[c] + 1 : 0;
    longest_cell_[c] = std::max(longest_cell_[c], flips_[c]);
    longest_ = std::max(longest_, flips_[c]);
    const double swing = std::abs(change) / ambient[c];
    if (flips_[c] >= flips_needed_ && swing > swing_share_ && swing > worst) {
      worst = swing;
      alarm = OscillationAlarm{c, change, ambient[c], flips_[c]};
    }
    last_pressure_[c] = pressure[c];
    last_change_[c] = change;
  }
  return alarm;
}

void OscillationWatch::restore(std::span<const double> last_pressure, std::span<const double> last_change,
                               std::span<const int> flips, std::span<const int> longest_by_cell) {
  const std::size_t n = last_pressure.size();
  if (last_change.size() != n || flips.size() != n || longest_by_cell.size() != n)
    throw Error("OscillationWatch::restore: one last change, flip count and longest run a cell");
  last_pressure_.assign(last_pressure.begin(), last_pressure.end());
  last_change_.assign(last_change.begin(), last_change.end());
  flips_.assign(flips.begin(), flips.end());
  longest_cell_.assign(longest_by_cell.begin(), longest_by_cell.end());
  longest_ = longest_cell_.empty() ? 0 : *std::max_element(longest_cell_.begin(), longest_cell_.end());
}

}  // namespace kerf
