#pragma once
// Named wall-clock accumulators for the step loop's phases (force, neighbor, comm, ...).
#include <array>
#include <chrono>
#include <string_view>

namespace kerf {

enum class Phase : int { Integrate, Neighbor, Comm, Force, Walls, Fluid, Output, Other, Count };
constexpr std::array<std::string_view, static_cast<int>(Phase::Count)> kPhaseNames = {
    "integrate", "neighbor", "comm", "force", "walls", "fluid", "output", "other"};

class PhaseTimers {
 public:
  using Clock = std::chrono::steady_clock;
  void add(Phase p, double seconds) { total_[static_cast<int>(p)] += seconds; }
  double get(Phase p) const { return total_[static_cast<int>(p)]; }
  /// Time spent computing (what load balancing should equalise), not waiting.
  double compute_seconds() const {
    return get(Phase::Integrate) + get(Phase::Neighbor) + get(Phase::Force) + get(Phase::Walls);
  }
  void reset() { total_.fill(0.0); }

 private:
  std::array<double, static_cast<int>(Phase::Count)> total_{};
};

/// Adds the lifetime of the scope to one phase.
class ScopedPhase {
 public:
  ScopedPhase(PhaseTimers& t, Phase p) : timers_(t), phase_(p), start_(PhaseTimers::Clock::now()) {}
  ~ScopedPhase() {
    timers_.add(phase_, std::chrono::duration<double>(PhaseTimers::Clock::now() - start_).count());
  }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  PhaseTimers& timers_;
  Phase phase_;
  PhaseTimers::Clock::time_point start_;
};

}  // namespace kerf
