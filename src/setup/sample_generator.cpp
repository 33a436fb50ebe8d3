#include "kerf/setup/sample_generator.hpp"

#include <cmath>
#include <numbers>
#include <random>
#include <unordered_map>

#include "kerf/core/error.hpp"

namespace kerf {

std::int64_t sphere_count_for_porosity(const GenerateSpec& spec) {
  const Vec3 len = spec.hi - spec.lo;
  const double volume = len.x() * len.y() * len.z();
  const double a = spec.radius_min, b = spec.radius_max;
  // E[r^3] for r uniform in [a, b].
  const double mean_r3 = b > a ? (b * b * b * b - a * a * a * a) / (4.0 * (b - a)) : a * a * a;
  const double mean_volume = 4.0 / 3.0 * std::numbers::pi * mean_r3;
  return static_cast<std::int64_t>(std::llround((1.0 - spec.porosity) * volume / mean_volume));
}

std::vector<SphereRecord> place_spheres(const GenerateSpec& spec, double scale, std::int64_t count) {
  const std::int64_t n = count >= 0 ? count : sphere_count_for_porosity(spec);
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Vec3 len = spec.hi - spec.lo;
  // Hash grid of cell size 2 * scaled r_max: overlap candidates are in the 27 cells.
  const double cell = 2.0 * scale * spec.radius_max;
  auto key = [&](const Vec3& x) {
    const auto c = ((x - spec.lo) / cell).array().floor().cast<std::int64_t>();
    return (c[2] * 1000003LL + c[1]) * 1000003LL + c[0];
  };
  std::unordered_multimap<std::int64_t, std::size_t> grid;
  std::vector<SphereRecord> out;
  out.reserve(static_cast<std::size_t>(n));
  const std::int64_t max_tries = 200 * n + 1000;
  std::int64_t tries = 0;
  while (static_cast<std::int64_t>(out.size()) < n) {
    if (++tries > max_tries)
      throw InputError("particles.generate", "could only place " + std::to_string(out.size()) + " of " +
                                                 std::to_string(n) + " spheres at the start size");
    const double r = spec.radius_min + (spec.radius_max - spec.radius_min) * unit(rng);
    const double rs = scale * r;
    Vec3 x;
    bool fits = true;
    for (int d = 0; d < 3; ++d) {
      if (len[d] <= 2.0 * rs) {
        fits = false;
        break;
      }
      x[d] = spec.lo[d] + rs + (len[d] - 2.0 * rs) * unit(rng);
    }
    if (!fits) continue;
    const auto c = ((x - spec.lo) / cell).array().floor().cast<std::int64_t>();
    for (std::int64_t dz = -1; dz <= 1 && fits; ++dz)
      for (std::int64_t dy = -1; dy <= 1 && fits; ++dy)
        for (std::int64_t dx = -1; dx <= 1 && fits; ++dx) {
          const std::int64_t k = ((c[2] + dz) * 1000003LL + (c[1] + dy)) * 1000003LL + (c[0] + dx);
          const auto range = grid.equal_range(k);
          for (auto it = range.first; it != range.second; ++it) {
            const SphereRecord& o = out[it->second];
            const double reach = rs + scale * o.radius;
            if ((o.x - x).squaredNorm() < reach * reach) {
              fits = false;
              break;
            }
          }
        }
    if (!fits) continue;
    grid.emplace(key(x), out.size());
    out.push_back({x, r, -1});
  }
  return out;
}

}  // namespace kerf
