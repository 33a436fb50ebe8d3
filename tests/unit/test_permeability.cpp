// Kozeny-Carman permeability: the formula, monotonic growth with porosity, and the
// open-water cap that keeps cells without solid well conditioned.
#include <gtest/gtest.h>

#include "kerf/fluid/permeability.hpp"

namespace kerf {
namespace {

TEST(KozenyCarman, MatchesFormulaForAPacking) {
  const KozenyCarman kc{1.0e-3, 0.8, 1.0e-6};
  // n = 0.4: (0.8e-3)^2 0.064 / (180 0.36) = 6.3209876...e-10 m^2
  EXPECT_NEAR(kc(0.4), 0.64e-6 * 0.064 / (180.0 * 0.36), 1e-22);
}

TEST(KozenyCarman, GrowsWithPorosityAndIsCappedInOpenWater) {
  const KozenyCarman kc{2.0e-3, 1.0, 1.0e-7};
  double last = 0.0;
  for (double n = 0.3; n < 0.68; n += 0.05) {  // below the cap
    EXPECT_GT(kc(n), last) << n;
    last = kc(n);
  }
  EXPECT_DOUBLE_EQ(kc(1.0), 1.0e-7);
  EXPECT_DOUBLE_EQ(kc(0.999), 1.0e-7);
  EXPECT_EQ(kc(0.0), 0.0);
  EXPECT_DOUBLE_EQ(kc(1.5), 1.0e-7);  // out-of-range porosity clamps
}

}  // namespace
}  // namespace kerf
