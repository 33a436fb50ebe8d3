// OscillationWatch: the period-two signature of an unstable pore-water exchange (a
// pressure change that flips sign and grows at every exchange) raises the alarm at its
// cell; a decaying one, bounded noise and a steady drift do not.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "kerf/core/error.hpp"
#include "kerf/coupling/oscillation_watch.hpp"

namespace kerf {
namespace {

constexpr double kAmbient = 1.0e5;

TEST(OscillationWatch, GrowingSawtoothRaisesTheAlarmAtItsCell) {
  constexpr std::size_t cells = 50, bad = 17;
  std::vector<double> p(cells, kAmbient), ambient(cells, kAmbient);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 100.0);
  OscillationWatch watch;
  double last = 0.0, now = 0.0;
  int flips = 0;
  bool raised = false;
  for (int k = 0; k < 60 && !raised; ++k) {
    for (std::size_t c = 0; c < cells; ++c) p[c] = kAmbient + noise(rng);
    p[bad] = kAmbient + 1000.0 * std::pow(-1.3, k);  // amplification -1.3 per exchange
    const auto alarm = watch.observe(p, ambient);
    if (k >= 1) {
      last = now;
      now = p[bad] - (kAmbient + 1000.0 * std::pow(-1.3, k - 1));
      flips = k >= 2 && now * last < 0.0 && std::abs(now) > std::abs(last) ? flips + 1 : 0;
    }
    const bool due =
        flips >= OscillationWatch::kFlipsNeeded && std::abs(now) > OscillationWatch::kSwingShare * kAmbient;
    ASSERT_EQ(alarm.has_value(), due) << "exchange " << k;
    if (alarm) {
      raised = true;
      EXPECT_EQ(alarm->cell, bad);
      EXPECT_EQ(alarm->flips, flips);
      EXPECT_NEAR(alarm->change, now, 1e-6 * std::abs(now));
      EXPECT_EQ(alarm->ambient, kAmbient);
    }
  }
  EXPECT_TRUE(raised) << "a sawtooth growing by 1.3 per exchange for 60 exchanges was not seen";
}

TEST(OscillationWatch, DecayingSawtoothNoiseAndDriftPass) {
  constexpr std::size_t cells = 100;
  std::vector<double> p(cells), ambient(cells, kAmbient);
  std::mt19937 rng(5);
  // Noise as large as the swing share itself, for 10^4 exchanges: independent draws
  // flip sign often, but rarely grow 16 times in a row.
  std::normal_distribution<double> noise(0.0, OscillationWatch::kSwingShare * kAmbient);
  OscillationWatch watch;
  for (int k = 0; k < 10000; ++k) {
    for (std::size_t c = 0; c < cells; ++c) p[c] = kAmbient + noise(rng);
    p[0] = kAmbient + 5.0e4 * std::pow(-0.95, k);  // a large oscillation that decays
    p[1] = kAmbient - 10.0 * k;                    // a steady drift far past the share
    ASSERT_FALSE(watch.observe(p, ambient).has_value()) << "exchange " << k;
  }
  EXPECT_GT(watch.longest_run(), 3);  // the noise did flip and grow a few times in a row
  EXPECT_LT(watch.longest_run(), OscillationWatch::kFlipsNeeded);
}

TEST(OscillationWatch, ANewCellCountStartsAfresh) {
  OscillationWatch watch;
  std::vector<double> p(4, kAmbient), ambient(4, kAmbient);
  bool before = false, right_after = false, later = false;
  for (int k = 0; k < 50; ++k) {
    if (k == 25) {  // the grid changed: the history no longer matches the cells
      p.resize(5, kAmbient);
      ambient.resize(5, kAmbient);
    }
    for (double& v : p) v = kAmbient + 1000.0 * std::pow(-1.3, k);
    const bool alarm = watch.observe(p, ambient).has_value();
    if (k < 25)
      before = before || alarm;
    else if (k <= 25 + OscillationWatch::kFlipsNeeded)
      right_after = right_after || alarm;
    else
      later = later || alarm;
  }
  EXPECT_TRUE(before);
  EXPECT_FALSE(right_after) << "the flips before the change were counted after it";
  EXPECT_TRUE(later);
  EXPECT_THROW(OscillationWatch(1, 0.2), Error);
  EXPECT_THROW(watch.observe(p, std::vector<double>(2, kAmbient)), Error);
}

TEST(OscillationWatch, ARestoredWatchGoesOnAsTheOneItWasTakenFrom) {
  constexpr std::size_t cells = 8;
  constexpr int restart = 12;
  std::vector<double> p(cells), previous(cells), ambient(cells, kAmbient);
  OscillationWatch whole, restored;
  int whole_alarm = -1, restored_alarm = -1;
  for (int k = 0; k < 60; ++k) {
    for (std::size_t c = 0; c < cells; ++c)
      p[c] = kAmbient + 100.0 * std::sin(0.7 * k + static_cast<double>(c));
    p[5] = kAmbient + 1000.0 * std::pow(-1.3, k);
    if (k == restart) {  // a checkpoint: the last pressures are the grid's, the rest the watch's
      ASSERT_TRUE(whole.started());
      restored.restore(previous, whole.last_change(), whole.flips(), whole.longest_by_cell());
      EXPECT_EQ(restored.longest_run(), whole.longest_run());
    }
    if (whole.observe(p, ambient) && whole_alarm < 0) whole_alarm = k;
    if (k >= restart && restored.observe(p, ambient) && restored_alarm < 0) restored_alarm = k;
    previous = p;
  }
  ASSERT_GT(whole_alarm, restart + 1)
      << "the alarm must come well after the restart for the test to mean anything";
  EXPECT_LT(whole_alarm - restart, OscillationWatch::kFlipsNeeded)
      << "a fresh watch would have caught it too";
  EXPECT_EQ(restored_alarm, whole_alarm);
  EXPECT_EQ(restored.longest_run(), whole.longest_run());
  OscillationWatch fresh;
  EXPECT_FALSE(fresh.started());
  EXPECT_THROW(
      fresh.restore(p, std::vector<double>(cells - 1), std::vector<int>(cells), std::vector<int>(cells)),
      Error);
}

}  // namespace
}  // namespace kerf
