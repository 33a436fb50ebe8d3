// A contact evaluated in any lane of a full batch gives the same bits as the same
// contact alone (the one-contact form): what makes the batched pair loop independent of
// batch boundaries, which differ between rank counts.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "kerf/contact/hertz_mindlin.hpp"
#include "kerf/contact/linear_spring.hpp"

namespace kerf {
namespace {

PairTable mixed_table() {
  MaterialTable m;
  // Cohesion and rolling friction are read only by the kernels with those features.
  Material sand{"sand", 2650, 5e7, 0.3, 0.3, 0.5, 1e4, 0.0, 2e4, 1e4, 0.3, 0.0, 0.0, {}};
  Material steel{"steel", 7850, 2e9, 0.28, 0.6, 0.4, 3e4, 1e4, 0.0, 0.0, 0.1, 0.0, 0.0, {}};
  sand.surface_energy = 0.05;  // the DMT pull-off on top of the linear cohesion
  m.add(sand);
  m.add(steel);
  return PairTable(m, {});
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <class Law, ContactFeatures F = ContactFeatures{}>
void check_lanes_match_single() {
  const PairTable table = mixed_table();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int W = kContactLanes;
  ContactBatch<W> b;
  ContactKinematics kin[W];
  int pair[W][2];
  constexpr int kHist = Law::kHistorySize + kRollingHistory;
  double hist[W][kHist];
  b.n = W;
  for (int l = 0; l < W; ++l) {
    kin[l].n = Vec3(u(rng), u(rng), u(rng)).normalized();
    kin[l].overlap = 1e-6 * (1.2 + u(rng));
    kin[l].r_eff = 4e-4 * (1.5 + u(rng));
    kin[l].m_eff = 3e-6 * (1.5 + u(rng));
    // Large tangential velocities in some lanes, so both sticking and sliding occur.
    kin[l].v_rel = Vec3(u(rng), u(rng), u(rng)) * (l % 3 == 0 ? 5.0 : 0.01);
    // Fast spins in other lanes, so the rolling torque both saturates and does not.
    kin[l].omega_rel = Vec3(u(rng), u(rng), u(rng)) * (l % 4 == 1 ? 1e5 : 1.0);
    pair[l][0] = l % 2;
    pair[l][1] = (l / 2) % 2;
    for (double& h : hist[l]) h = 1e-7 * u(rng);
    b.nx[l] = kin[l].n.x();
    b.ny[l] = kin[l].n.y();
    b.nz[l] = kin[l].n.z();
    b.overlap[l] = kin[l].overlap;
    b.r_eff[l] = kin[l].r_eff;
    b.m_eff[l] = kin[l].m_eff;
    b.vx[l] = kin[l].v_rel.x();
    b.vy[l] = kin[l].v_rel.y();
    b.vz[l] = kin[l].v_rel.z();
    b.set_coeffs(l, table(pair[l][0], pair[l][1]));
    b.template set_features<F>(l, table(pair[l][0], pair[l][1]), hist[l] + Law::kHistorySize);
    b.wx[l] = kin[l].omega_rel.x();
    b.wy[l] = kin[l].omega_rel.y();
    b.wz[l] = kin[l].omega_rel.z();
    b.hx[l] = hist[l][0];
    b.hy[l] = hist[l][1];
    b.hz[l] = hist[l][2];
  }
  Law::template compute_batch<F>(b, 1e-6);
  int sliding = 0, rolling = 0;
  for (int l = 0; l < W; ++l) {
    double h[kHist];
    std::memcpy(h, hist[l], sizeof h);
    const ContactForce one = Law::template compute<F>(table(pair[l][0], pair[l][1]), kin[l], 1e-6, h);
    EXPECT_TRUE(same_bits(one.normal, b.fn[l])) << "lane " << l;
    EXPECT_TRUE(same_bits(one.tangential.x(), b.tx[l])) << "lane " << l;
    EXPECT_TRUE(same_bits(one.tangential.y(), b.ty[l])) << "lane " << l;
    EXPECT_TRUE(same_bits(one.tangential.z(), b.tz[l])) << "lane " << l;
    EXPECT_TRUE(same_bits(h[0], b.hx[l]) && same_bits(h[1], b.hy[l]) && same_bits(h[2], b.hz[l]))
        << "lane " << l;
    if constexpr (F.rolling) {
      EXPECT_TRUE(same_bits(one.rolling.x(), b.rx[l]) && same_bits(one.rolling.y(), b.ry[l]) &&
                  same_bits(one.rolling.z(), b.rz[l]))
          << "lane " << l;
      EXPECT_TRUE(same_bits(h[3], b.rx[l]) && same_bits(h[4], b.ry[l]) && same_bits(h[5], b.rz[l]));
      // The cap uses the law's force without cohesion.
      const PairCoeffs& c = table(pair[l][0], pair[l][1]);
      const double law_fn =
          std::abs(one.normal + (c.cohesion_pi * kin[l].overlap + c.pull_off_2pi) * kin[l].r_eff);
      const double cap = c.rolling_friction * kin[l].r_eff * law_fn;
      if (std::abs(one.rolling.norm() - cap) < 1e-9 * cap) ++rolling;
    }
    const PairCoeffs& pc = table(pair[l][0], pair[l][1]);
    const double fn_law =
        F.cohesion ? one.normal + (pc.cohesion_pi * kin[l].overlap + pc.pull_off_2pi) * kin[l].r_eff
                   : one.normal;
    const double cap = table(pair[l][0], pair[l][1]).friction * std::abs(fn_law);
    if (std::abs(one.tangential.norm() - cap) < 1e-9 * cap) ++sliding;
  }
  // The sample must exercise both branches of the Coulomb cap (and the rolling cap).
  EXPECT_GT(sliding, 0);
  EXPECT_LT(sliding, W);
  if constexpr (F.rolling) {
    EXPECT_GT(rolling, 0);
    EXPECT_LT(rolling, W);
  }
}

TEST(ContactBatch, HertzMindlinLanesMatchOneContact) { check_lanes_match_single<HertzMindlin>(); }
TEST(ContactBatch, LinearSpringLanesMatchOneContact) { check_lanes_match_single<LinearSpring>(); }
TEST(ContactBatch, HertzMindlinWithCohesionAndRollingLanesMatchOneContact) {
  check_lanes_match_single<HertzMindlin, ContactFeatures{true, true}>();
}
TEST(ContactBatch, LinearSpringWithCohesionAndRollingLanesMatchOneContact) {
  check_lanes_match_single<LinearSpring, ContactFeatures{true, true}>();
}
TEST(ContactBatch, HertzMindlinWithRollingLanesMatchOneContact) {
  check_lanes_match_single<HertzMindlin, ContactFeatures{false, true}>();
}

}  // namespace
}  // namespace kerf
