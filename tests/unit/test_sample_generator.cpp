// Random sphere placement (setup/sample_generator): the particle count of a porosity and
// a graded bed's fine band.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kerf/setup/sample_generator.hpp"

namespace kerf {
namespace {

GenerateSpec bed() {
  GenerateSpec s;
  s.lo = Vec3(0, 0, 0);
  s.hi = Vec3(0.04, 0.02, 0.03);
  s.radius_min = 1.8e-3;
  s.radius_max = 2.2e-3;
  s.porosity = 0.4;
  s.seed = 5;
  return s;
}

/// The bed with 1 mm grains in its upper half (z >= 15 mm).
GenerateSpec graded_bed() {
  GenerateSpec s = bed();
  s.fine.on = true;
  s.fine.lo = Vec3(0, 0, 0.015);
  s.fine.hi = Vec3(0.04, 0.02, 0.03);
  s.fine.radius_min = 0.9e-3;
  s.fine.radius_max = 1.1e-3;
  return s;
}

double mean_volume(double a, double b) {
  return 4.0 / 3.0 * std::numbers::pi * (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));
}

TEST(SampleGenerator, CountFillsTheRegionAtThePorosity) {
  const GenerateSpec s = bed();
  const double expected = 0.6 * 0.04 * 0.02 * 0.03 / mean_volume(1.8e-3, 2.2e-3);
  EXPECT_NEAR(static_cast<double>(sphere_count_for_porosity(s)), expected, 0.5);
  EXPECT_EQ(sphere_counts_for_porosity(s)[0], 0);
}

TEST(SampleGenerator, FineBandHoldsTheFineGrainsAndOnlyThem) {
  const GenerateSpec s = graded_bed();
  const auto counts = sphere_counts_for_porosity(s);
  // Each part fills its own volume at the porosity with its own radii.
  EXPECT_NEAR(static_cast<double>(counts[0]), 0.6 * 0.04 * 0.02 * 0.015 / mean_volume(0.9e-3, 1.1e-3), 0.5);
  EXPECT_NEAR(static_cast<double>(counts[1]), 0.6 * 0.04 * 0.02 * 0.015 / mean_volume(1.8e-3, 2.2e-3), 0.5);
  const double scale = 0.5;
  const auto spheres = place_spheres(s, scale);
  ASSERT_EQ(static_cast<std::int64_t>(spheres.size()), counts[0] + counts[1]);
  std::int64_t fine = 0;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const SphereRecord& a = spheres[i];
    const bool in_band = a.x.z() >= 0.015;
    if (a.radius <= 1.1e-3) {
      ++fine;
      EXPECT_GE(a.radius, 0.9e-3);
      EXPECT_TRUE(in_band) << "fine sphere " << i << " at z = " << a.x.z();
    } else {
      EXPECT_GE(a.radius, 1.8e-3);
      EXPECT_LE(a.radius, 2.2e-3);
      EXPECT_FALSE(in_band) << "coarse sphere " << i << " at z = " << a.x.z();
    }
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(a.x[d] - scale * a.radius, s.lo[d] - 1e-15);
      EXPECT_LE(a.x[d] + scale * a.radius, s.hi[d] + 1e-15);
    }
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((a.x - spheres[j].x).norm(), scale * (a.radius + spheres[j].radius) - 1e-15);
  }
  EXPECT_EQ(fine, counts[0]);
}

TEST(SampleGenerator, PlacementIsDeterministicForASeed) {
  const GenerateSpec s = graded_bed();
  const auto a = place_spheres(s, 0.5), b = place_spheres(s, 0.5);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].radius, b[i].radius);
  }
}

TEST(SampleGenerator, BandOfTheRegionsOwnGrainsStartsFromTheGradedBedsSpheres) {
  // The control of a graded bed: the same band, but the region's grains are the band's.
  const GenerateSpec graded = graded_bed();
  GenerateSpec fine = graded;
  fine.radius_min = graded.fine.radius_min;
  fine.radius_max = graded.fine.radius_max;
  const auto band = sphere_counts_for_porosity(graded)[0];
  ASSERT_EQ(sphere_counts_for_porosity(fine)[0], band);
  const auto g = place_spheres(graded, 0.5), f = place_spheres(fine, 0.5);
  ASSERT_GT(f.size(), g.size());  // the layer below holds more, smaller grains
  for (std::int64_t i = 0; i < band; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(f[k].x, g[k].x) << "band sphere " << i;
    EXPECT_EQ(f[k].radius, g[k].radius) << "band sphere " << i;
  }
  for (std::size_t k = static_cast<std::size_t>(band); k < f.size(); ++k) {
    EXPECT_LT(f[k].x.z(), 0.015);
    EXPECT_LE(f[k].radius, 1.1e-3);
  }
}

}  // namespace
}  // namespace kerf
