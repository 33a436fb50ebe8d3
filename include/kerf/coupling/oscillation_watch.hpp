#pragma once
// Runtime guard against an unstable pore-water exchange. The start-up stability limit
// (coupling_limit.hpp) is an estimate from the water's stiffness and the grains' drag; it
// leaves out what else couples the grains (bonds, a stiff skeleton), and on bonded rock it
// was not conservative: a bed blew apart hydraulically before the tool touched it. The
// explicit exchange fails in its period-two mode (amplification below -1): each cell's
// pressure change flips sign at every exchange and grows. The watch counts, per cell, the
// exchanges in a row whose change flips sign and exceeds the last one, and raises an
// alarm once a cell has done that `flips_needed` times and its swing exceeds a share of
// the cell's ambient pressure, which the changes of a stable run stay well below.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace kerf {

struct OscillationAlarm {
  std::size_t cell = 0;  ///< index into the observed span
  double change = 0.0;   ///< the last change of the cell's pressure [Pa]
  double ambient = 0.0;  ///< the cell's ambient pressure [Pa absolute]
  int flips = 0;         ///< growing sign flips in a row
};

class OscillationWatch {
 public:
  static constexpr int kFlipsNeeded = 16;
  static constexpr double kSwingShare = 0.05;  ///< of the ambient pressure

  explicit OscillationWatch(int flips_needed = kFlipsNeeded, double swing_share = kSwingShare);

  /// One exchange's pressures and the cells' ambient pressures, the cells in the same
  /// order each call (a change of their number starts the watch afresh). Returns the
  /// alarm of the cell with the largest swing over its ambient pressure, if any.
  std::optional<OscillationAlarm> observe(std::span<const double> pressure, std::span<const double> ambient);

  /// The most growing sign flips in a row any cell has shown so far.
  int longest_run() const { return longest_; }

  /// Whether a first exchange has been observed (before it there is no state to keep).
  bool started() const { return !last_pressure_.empty(); }
  /// Per cell, in the observed order: the last change, the growing flips in a row now,
  /// and the most in a row so far. With the last pressures (the grid's own, kept by a
  /// checkpoint), this is the whole state.
  std::span<const double> last_change() const { return last_change_; }
  std::span<const int> flips() const { return flips_; }
  std::span<const int> longest_by_cell() const { return longest_cell_; }
  /// Continues a watch from a checkpoint's state, cells in the observed order.
  void restore(std::span<const double> last_pressure, std::span<const double> last_change,
               std::span<const int> flips, std::span<const int> longest_by_cell);

 private:
  int flips_needed_;
  double swing_share_;
  std::vector<double> last_pressure_, last_change_;
  std::vector<int> flips_, longest_cell_;
  int longest_ = 0;
};

}  // namespace kerf
