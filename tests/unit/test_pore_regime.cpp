// Pore-Peclet number and drainage regime: the consolidation coefficient by formula, the
// Peclet number's proportionality to speed and depth, and the regime thresholds 1, 10.
#include <gtest/gtest.h>

#include "kerf/fluid/regime.hpp"

namespace kerf {
namespace {

TEST(PoreRegime, ConsolidationCoefficientAndPeclet) {
  // Fine sand: kappa 1e-11 m^2, water, n 0.4, beta_f 4.5e-10 1/Pa, rigid skeleton.
  const PoreRegime r = pore_regime(1e-11, 1e-3, 0.4, 4.5e-10, 0.0, 0.2, 0.02);
  EXPECT_NEAR(r.consolidation, 1e-11 / (1e-3 * 0.4 * 4.5e-10), 1e-9 * r.consolidation);
  EXPECT_NEAR(r.peclet, 0.2 * 0.02 / r.consolidation, 1e-12 * r.peclet);
  // A compressible skeleton stores more water: D falls, xi rises.
  const PoreRegime soft = pore_regime(1e-11, 1e-3, 0.4, 4.5e-10, 1e-8, 0.2, 0.02);
  EXPECT_LT(soft.consolidation, r.consolidation);
  EXPECT_GT(soft.peclet, r.peclet);
  // Twice the speed or twice the depth: twice the Peclet number.
  EXPECT_NEAR(pore_regime(1e-11, 1e-3, 0.4, 4.5e-10, 0.0, 0.4, 0.02).peclet, 2.0 * r.peclet,
              1e-12 * r.peclet);
  EXPECT_NEAR(pore_regime(1e-11, 1e-3, 0.4, 4.5e-10, 0.0, 0.2, 0.04).peclet, 2.0 * r.peclet,
              1e-12 * r.peclet);
}

TEST(PoreRegime, ThresholdsAtOneAndTen) {
  // D = 1 m^2/s exactly (kappa = mu = S = 1), so xi = v h.
  const auto at = [](double xi) { return pore_regime(1.0, 1.0, 1.0, 1.0, 0.0, xi, 1.0).regime; };
  EXPECT_EQ(at(0.5), DrainageRegime::Drained);
  EXPECT_EQ(at(1.0), DrainageRegime::Transitional);
  EXPECT_EQ(at(10.0), DrainageRegime::Transitional);
  EXPECT_EQ(at(10.5), DrainageRegime::Undrained);
  EXPECT_EQ(regime_name(DrainageRegime::Undrained), "undrained");
}

}  // namespace
}  // namespace kerf
