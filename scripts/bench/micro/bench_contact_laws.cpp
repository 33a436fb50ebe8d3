// Cost of one contact-law evaluation (Hertz-Mindlin and linear spring-dashpot) on a
// spread of overlaps and relative velocities, history included.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "kerf/contact/hertz_mindlin.hpp"
#include "kerf/contact/linear_spring.hpp"

namespace {

struct Sample {
  kerf::ContactKinematics k;
  double history[3] = {0.0, 0.0, 0.0};
};

std::vector<Sample> make_samples(std::size_t n) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Sample> s(n);
  for (auto& x : s) {
    x.k.n = kerf::Vec3(u(rng), u(rng), u(rng)).normalized();
    x.k.overlap = 1e-6 * (1.5 + u(rng));
    x.k.r_eff = 5e-4;
    x.k.m_eff = 5e-6;
    x.k.v_rel = kerf::Vec3(u(rng), u(rng), u(rng)) * 0.1;
  }
  return s;
}

kerf::PairCoeffs coeffs() {
  kerf::MaterialTable m;
  kerf::Material sand;
  sand.name = "sand";
  sand.density = 2650;
  sand.youngs_modulus = 5e7;
  sand.restitution = 0.3;
  sand.normal_stiffness = 1e4;
  m.add(sand);
  return kerf::PairTable(m, {})(0, 0);
}

template <class Law>
void bench_law(benchmark::State& state) {
  auto samples = make_samples(4096);
  const kerf::PairCoeffs c = coeffs();
  for (auto _ : state) {
    for (auto& s : samples) {
      auto f = Law::compute(c, s.k, 1e-6, s.history);
      benchmark::DoNotOptimize(f);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples.size()));
}

BENCHMARK_TEMPLATE(bench_law, kerf::HertzMindlin);
BENCHMARK_TEMPLATE(bench_law, kerf::LinearSpring);

}  // namespace
