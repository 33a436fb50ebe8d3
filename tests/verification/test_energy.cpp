// Case 5: undamped, frictionless systems keep their total energy (kinetic plus the
// elastic energy of the contacts) to second order in the time step (doc/verification.md).
//  - A compressed FCC lattice whose contacts never open: smooth dynamics, so velocity
//    Verlet has a bounded energy error that shrinks 4x when dt halves, and no drift.
//  - A dilute gas: every first touch of a Hertz contact (unbounded curvature of the
//    force at zero overlap) costs Verlet a little energy, so the drift grows with the
//    number of collisions; it still shrinks at least 4x when dt halves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

#include "kerf/contact/pair_forces.hpp"
#include "scene.hpp"

namespace kerf::test {
namespace {

std::vector<Sphere> fcc_lattice(int cells, double r, double squeeze, double speed, std::uint64_t seed,
                                double& box) {
  const double a = 2.0 * r * (1.0 - squeeze);  // nearest-neighbor distance
  const double c = a * std::sqrt(2.0);         // cubic cell edge
  box = cells * c;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 basis[4] = {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)};
  std::vector<Sphere> out;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (const Vec3& b : basis)
          out.push_back(
              {(Vec3(i + 0.25, j + 0.25, k + 0.25) + b) * c, r, Vec3(u(rng), u(rng), u(rng)) * speed});
  return out;
}

std::vector<Sphere> gas(int n, double L, double r, double speed, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Sphere> out;
  while (static_cast<int>(out.size()) < n) {
    const Vec3 x(L * u(rng), L * u(rng), L * u(rng));
    bool free = true;
    for (const auto& s : out) {
      Vec3 d = s.x - x;
      for (int a = 0; a < 3; ++a) d[a] -= L * std::round(d[a] / L);
      if (d.norm() < 2.2 * r) {
        free = false;
        break;
      }
    }
    if (!free) continue;
    out.push_back(
        {x, r * (0.9 + 0.2 * u(rng)), Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * (2.0 * speed)});
  }
  return out;
}

double total_energy(Simulation& sim) {
  double e = 0.0;
  const auto& p = sim.particles;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    e += 0.5 * p.mass[i] * p.v[i].squaredNorm() + 0.5 / p.inv_inertia[i] * p.omega[i].squaredNorm();
  return e + pair_normal_energy<HertzMindlin>(p, sim.pair_list, sim.pairs, sim.box.length());
}

std::string periodic_deck(double L, double fraction) {
  std::ostringstream deck;
  deck.precision(17);
  deck << "domain: {lo: [0, 0, 0], hi: [" << L << ", " << L << ", " << L
       << "], periodic: [true, true, true]}\n"
       << "gravity: [0, 0, 0]\n"
       << "time: {steps: 1, dt_fraction: " << fraction << "}\n"
       << "materials: {m: {density: 2500, youngs_modulus: 1e8, poisson_ratio: 0.3, restitution: 1.0, "
          "friction: 0.0}}\n"
       << "particles: {material: m}\n";
  return deck.str();
}

struct EnergyError {
  double drift = 0.0;  ///< |mean over the last 2% - mean over the first 2%| / E0
  double peak = 0.0;   ///< largest |E - E0| / E0 of any sample
};

EnergyError energy_error(const std::string& deck, const std::vector<Sphere>& spheres, std::int64_t steps,
                         int sample_every) {
  Scene scene(deck, spheres);
  const double e0 = total_energy(scene.sim());
  const std::int64_t window = steps / 50;
  EnergyError err;
  double first = 0.0, last = 0.0, n_first = 0.0, n_last = 0.0;
  for (std::int64_t k = 1; k <= steps; ++k) {
    scene.run(1);
    if (k % sample_every != 0) continue;
    const double e = total_energy(scene.sim());
    err.peak = std::max(err.peak, std::abs(e - e0) / e0);
    if (k <= window) {
      first += e;
      n_first += 1.0;
    }
    if (k > steps - window) {
      last += e;
      n_last += 1.0;
    }
  }
  err.drift = std::abs(last / n_last - first / n_first) / e0;
  return err;
}

TEST(EnergyConservation, LatticeBoundedSecondOrderNoDrift) {
  double L = 0.0;
  const auto spheres = fcc_lattice(4, 1e-3, 1e-3, 0.004, 7, L);
  const EnergyError err = energy_error(periodic_deck(L, 0.2), spheres, 100000, 5);
  const EnergyError half = energy_error(periodic_deck(L, 0.1), spheres, 200000, 10);
  std::printf("lattice: drift %.3e peak %.3e at 0.2 T_R; drift %.3e peak %.3e at 0.1 T_R\n", err.drift,
              err.peak, half.drift, half.peak);
  EXPECT_LT(err.drift, 1e-4);
  EXPECT_LT(err.peak, 1e-4);
  const double ratio = err.peak / half.peak;
  EXPECT_GT(ratio, 3.0);
  EXPECT_LT(ratio, 5.0);
}

TEST(EnergyConservation, GasDriftSmallAndAtLeastSecondOrder) {
  const double L = 0.02;
  const auto spheres = gas(250, L, 1e-3, 0.2, 42);
  const EnergyError err = energy_error(periodic_deck(L, 0.2), spheres, 100000, 2);
  const EnergyError half = energy_error(periodic_deck(L, 0.1), spheres, 200000, 4);
  std::printf("gas: drift %.3e peak %.3e at 0.2 T_R; drift %.3e peak %.3e at 0.1 T_R\n", err.drift, err.peak,
              half.drift, half.peak);
  EXPECT_LT(err.drift, 1e-3);
  EXPECT_GT(err.peak / half.peak, 3.0);
}

}  // namespace
}  // namespace kerf::test
