// Unit tests of the contact laws as pure functions of one contact's kinematics: Hertz-Mindlin
// and linear spring-dashpot forces, the shared tangential spring, the material mixing rules
// of PairTable, the restitution damping coefficient, the critical time references and the
// law registry. References are the formulas of ../shared/PHYSICS.md and
// ../shared/bench/bench_spec.md section 2, recomputed here, not the code's output.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "kerf/contact/contact_models.hpp"
#include "kerf/contact/hertz_mindlin.hpp"
#include "kerf/contact/linear_spring.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/contact/tangential_spring.hpp"
#include "kerf/core/error.hpp"

namespace kerf {
namespace {

constexpr double kPi = std::numbers::pi;
// Relative tolerance for a formula evaluated with a different but equivalent sequence of
// floating-point operations: a few ulps.
constexpr double kRel = 1e-12;

/// beta of PHYSICS.md, written out here so the law is checked against the formula.
double beta_ref(double e) {
  const double le = std::log(e);
  return le / std::sqrt(le * le + kPi * kPi);
}

Material material(const std::string& name, double E, double nu, double e, double mu, double kn = 0.0,
                  double kt = 0.0) {
  Material m;
  m.name = name;
  m.density = 2650.0;
  m.youngs_modulus = E;
  m.poisson_ratio = nu;
  m.restitution = e;
  m.friction = mu;
  m.normal_stiffness = kn;
  m.tangential_stiffness = kt;
  return m;
}

/// A one-material table (the bench material unless told otherwise).
PairTable single_table(double e = 0.5, double mu = 0.5, double kn = 0.0) {
  MaterialTable mats;
  mats.add(material("m", 5e8, 0.3, e, mu, kn));
  return PairTable(mats, {});
}

ContactKinematics kinematics(double overlap, double r_eff, double m_eff, const Vec3& v_rel,
                             const Vec3& n = Vec3::UnitZ()) {
  return ContactKinematics{n, overlap, r_eff, m_eff, v_rel};
}

// --- Hertz-Mindlin ---------------------------------------------------------------------

TEST(HertzMindlin, NormalForceAtRestIsHertz) {
  const double E = 5e8, nu = 0.3;
  const double e_star = E / (2.0 * (1.0 - nu * nu));  // identical materials
  const PairTable table = single_table();
  for (const double r_eff : {2e-4, 5e-3}) {
    for (const double overlap : {1e-7, 3e-6, 1e-5}) {
      double h[3] = {0.0, 0.0, 0.0};
      const ContactForce f =
          HertzMindlin::compute(table(0, 0), kinematics(overlap, r_eff, 1e-6, Vec3::Zero()), 1e-6, h);
      const double ref = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(overlap, 1.5);
      EXPECT_NEAR(f.normal, ref, kRel * ref) << "R* " << r_eff << ", overlap " << overlap;
      // No relative motion: no tangential force and the spring stays unstretched.
      EXPECT_EQ(f.tangential.norm(), 0.0);
      EXPECT_EQ(h[0] * h[0] + h[1] * h[1] + h[2] * h[2], 0.0);
    }
  }
}

TEST(HertzMindlin, DampingOpposesNormalVelocity) {
  const double E = 5e8, nu = 0.3, e = 0.5, r_eff = 2.5e-4, m_eff = 3e-7, overlap = 4e-6;
  const double e_star = E / (2.0 * (1.0 - nu * nu));
  const PairTable table = single_table(e);
  const double elastic = 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(overlap, 1.5);
  const double s_n = 2.0 * e_star * std::sqrt(r_eff * overlap);
  const double gamma_n = -2.0 * std::sqrt(5.0 / 6.0) * beta_ref(e) * std::sqrt(s_n * m_eff);
  ASSERT_GT(gamma_n, 0.0);
  // n points from b to a, so v_n = v_rel.n < 0 while the bodies approach.
  for (const double v_n : {-0.3, 0.3}) {
    double h[3] = {0.0, 0.0, 0.0};
    const ContactForce f =
        HertzMindlin::compute(table(0, 0), kinematics(overlap, r_eff, m_eff, Vec3(0, 0, v_n)), 1e-7, h);
    const double ref = elastic - gamma_n * v_n;
    EXPECT_NEAR(f.normal, ref, kRel * elastic) << "v_n " << v_n;
    // Damping resists the motion: more repulsion on approach, less on separation.
    if (v_n < 0.0)
      EXPECT_GT(f.normal, elastic);
    else
      EXPECT_LT(f.normal, elastic);
  }
  // e = 1 is undamped: the normal force is elastic even while moving.
  const PairTable elastic_table = single_table(1.0);
  double h[3] = {0.0, 0.0, 0.0};
  const ContactForce f = HertzMindlin::compute(elastic_table(0, 0),
                                               kinematics(overlap, r_eff, m_eff, Vec3(0, 0, -0.3)), 1e-7, h);
  EXPECT_NEAR(f.normal, elastic, kRel * elastic);
}

TEST(HertzMindlin, TangentialStickIsMindlinSpringPlusDashpot) {
  const double E = 5e8, nu = 0.3, e = 0.5, r_eff = 2.5e-4, m_eff = 3e-7, overlap = 4e-6, dt = 1e-6;
  const double g_star = E / (4.0 * (2.0 - nu) * (1.0 + nu));  // bench_spec.md, identical materials
  const PairTable table = single_table(e, 0.5);
  const Vec3 v_t(1e-3, -2e-3, 0.0);  // small: far below the Coulomb cap
  double h[3] = {0.0, 0.0, 0.0};
  const ContactForce f = HertzMindlin::compute(table(0, 0), kinematics(overlap, r_eff, m_eff, v_t), dt, h);
  const double k_t = 8.0 * g_star * std::sqrt(r_eff * overlap);
  const double gamma_t = -2.0 * std::sqrt(5.0 / 6.0) * beta_ref(e) * std::sqrt(k_t * m_eff);
  const Vec3 xi = v_t * dt;
  const Vec3 ref = -k_t * xi - gamma_t * v_t;
  ASSERT_LT(ref.norm(), 0.5 * std::abs(f.normal));  // really the sticking regime
  EXPECT_LT((f.tangential - ref).norm(), kRel * ref.norm());
  EXPECT_LT((Vec3(h[0], h[1], h[2]) - xi).norm(), kRel * xi.norm());
}

TEST(HertzMindlin, SlidingForceIsCoulombLimit) {
  const double mu = 0.3, r_eff = 2.5e-4, m_eff = 3e-7, overlap = 4e-6, dt = 1e-6;
  const PairTable table = single_table(0.5, mu);
  // A stretched spring far past the cap, plus approach and tangential motion: the cap
  // applies to the damped normal force and no tangential damping is added while sliding.
  double h[3] = {2e-5, 1e-5, 0.0};
  const Vec3 v_rel(0.2, 0.1, -0.05);
  const ContactForce f = HertzMindlin::compute(table(0, 0), kinematics(overlap, r_eff, m_eff, v_rel), dt, h);
  const double cap = mu * std::abs(f.normal);
  EXPECT_NEAR(f.tangential.norm(), cap, kRel * cap);
  EXPECT_NEAR(f.tangential.z(), 0.0, kRel * cap);  // in the tangent plane
}

TEST(HertzMindlin, NormalEnergyIsPotentialOfNormalForce) {
  const PairTable table = single_table(1.0);
  const double r_eff = 1e-3, overlap = 5e-6, step = 1e-9;
  double h[3] = {0.0, 0.0, 0.0};
  const double force =
      HertzMindlin::compute(table(0, 0), kinematics(overlap, r_eff, 1.0, Vec3::Zero()), 1.0, h).normal;
  // Central difference of the energy: O(step^2) error, relative ~1e-8 here.
  const double de = (HertzMindlin::normal_energy(table(0, 0), r_eff, overlap + step) -
                     HertzMindlin::normal_energy(table(0, 0), r_eff, overlap - step)) /
                    (2.0 * step);
  EXPECT_NEAR(de, force, 1e-6 * force);
}

// --- linear spring-dashpot --------------------------------------------------------------

TEST(LinearSpring, NormalForceIsKnTimesOverlapPlusDashpot) {
  const double kn = 2e5, e = 0.4, m_eff = 2e-4, overlap = 3e-5;
  const PairTable table = single_table(e, 0.5, kn);
  double h[3] = {0.0, 0.0, 0.0};
  const ContactForce at_rest =
      LinearSpring::compute(table(0, 0), kinematics(overlap, 1e-3, m_eff, Vec3::Zero()), 1e-6, h);
  EXPECT_NEAR(at_rest.normal, kn * overlap, kRel * kn * overlap);
  EXPECT_EQ(at_rest.tangential.norm(), 0.0);

  const double c_n = 2.0 * (-beta_ref(e)) * std::sqrt(m_eff * kn);
  for (const double v_n : {-0.5, 0.5}) {
    const ContactForce f =
        LinearSpring::compute(table(0, 0), kinematics(overlap, 1e-3, m_eff, Vec3(0, 0, v_n)), 1e-6, h);
    EXPECT_NEAR(f.normal, kn * overlap - c_n * v_n, kRel * kn * overlap) << "v_n " << v_n;
    if (v_n < 0.0)
      EXPECT_GT(f.normal, kn * overlap);
    else
      EXPECT_LT(f.normal, kn * overlap);
  }
}

TEST(LinearSpring, NormalEnergyIsPotentialOfNormalForce) {
  const PairTable table = single_table(1.0, 0.5, 3e5);
  const double overlap = 2e-5;
  // Quadratic energy: the central difference is exact up to rounding.
  const double step = 1e-8;
  const double de = (LinearSpring::normal_energy(table(0, 0), 1e-3, overlap + step) -
                     LinearSpring::normal_energy(table(0, 0), 1e-3, overlap - step)) /
                    (2.0 * step);
  EXPECT_NEAR(de, 3e5 * overlap, 1e-6 * 3e5 * overlap);
}

// --- tangential spring ------------------------------------------------------------------

TEST(TangentialSpring, CapsAtCoulombAndRescalesHistory) {
  const double k_t = 1e4, gamma_t = 50.0, cap = 0.2, dt = 1e-5;
  const Vec3 n = Vec3::UnitZ();
  const Vec3 v_t(0.1, 0.0, 0.0);
  double xi[3] = {1e-4, 3e-4, 0.0};  // spring force k_t |xi| ~ 3.2 N >> cap
  const Vec3 stretched = Vec3(xi[0], xi[1], xi[2]) + v_t * dt;
  const Vec3 f = tangential_spring(xi, n, v_t, k_t, gamma_t, cap, dt);
  // Sliding: |F_t| = cap exactly, opposite to the stretch, no damping term.
  EXPECT_NEAR(f.norm(), cap, kRel * cap);
  EXPECT_LT((f - (-cap) * stretched.normalized()).norm(), kRel * cap);
  // The spring is reset to the length that gives the cap: xi = -F_t / k_t.
  const Vec3 xi_new(xi[0], xi[1], xi[2]);
  EXPECT_NEAR(xi_new.norm(), cap / k_t, kRel * cap / k_t);
  EXPECT_LT((xi_new - (-f / k_t)).norm(), kRel * cap / k_t);
}

TEST(TangentialSpring, BelowCapIsSpringPlusDashpot) {
  const double k_t = 1e4, gamma_t = 5.0, cap = 10.0, dt = 1e-5;
  const Vec3 n = Vec3::UnitX();
  const Vec3 v_t(0.0, 0.2, -0.1);
  double xi[3] = {0.0, 1e-5, 2e-5};
  const Vec3 s = Vec3(xi[0], xi[1], xi[2]) + v_t * dt;
  const Vec3 f = tangential_spring(xi, n, v_t, k_t, gamma_t, cap, dt);
  const Vec3 ref = -k_t * s - gamma_t * v_t;
  EXPECT_LT((f - ref).norm(), kRel * ref.norm());
  EXPECT_LT((Vec3(xi[0], xi[1], xi[2]) - s).norm(), kRel * s.norm());
}

TEST(TangentialSpring, HistoryProjectedOntoCurrentTangentPlane) {
  // The contact normal has turned since the spring was stretched: the part of xi along
  // the new normal is dropped (bench_spec.md: the projection keeps no magnitude).
  const Vec3 n = Vec3(1.0, 2.0, 2.0) / 3.0;
  const Vec3 old(4e-6, -1e-6, 3e-6);
  double xi[3] = {old.x(), old.y(), old.z()};
  const double k_t = 2e4;
  const Vec3 f = tangential_spring(xi, n, Vec3::Zero(), k_t, 0.0, 1e3, 1e-6);
  const Vec3 projected = old - old.dot(n) * n;
  const Vec3 xi_new(xi[0], xi[1], xi[2]);
  EXPECT_NEAR(xi_new.dot(n), 0.0, kRel * old.norm());
  EXPECT_LT((xi_new - projected).norm(), kRel * old.norm());
  EXPECT_LT(xi_new.norm(), old.norm());
  EXPECT_LT((f - (-k_t) * projected).norm(), kRel * k_t * old.norm());
}

// --- mixing rules -----------------------------------------------------------------------

TEST(PairTable, MixingRulesForUnlikeMaterials) {
  const Material a = material("a", 7e10, 0.22, 0.8, 0.6, 3e5, 0.0);  // k_t defaults to 2/7 k_n
  const Material b = material("b", 2e8, 0.45, 0.3, 0.2, 1e5, 4e4);
  MaterialTable mats;
  mats.add(a);
  mats.add(b);
  const PairTable table(mats, {});
  ASSERT_EQ(table.size(), 2);

  const double e_star = 1.0 / ((1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                               (1 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  const double ga = a.youngs_modulus / (2 * (1 + a.poisson_ratio));
  const double gb = b.youngs_modulus / (2 * (1 + b.poisson_ratio));
  const double g_star = 1.0 / ((2 - a.poisson_ratio) / ga + (2 - b.poisson_ratio) / gb);
  const double kt_a = 3e5 * 2.0 / 7.0;
  for (const auto& [i, j] : {std::pair{0, 1}, std::pair{1, 0}}) {
    const PairCoeffs& c = table(i, j);
    EXPECT_NEAR(c.e_star, e_star, kRel * e_star);
    EXPECT_NEAR(c.g_star, g_star, kRel * g_star);
    EXPECT_EQ(c.restitution, 0.3);  // min(e_a, e_b)
    EXPECT_EQ(c.friction, 0.2);     // min(mu_a, mu_b)
    EXPECT_NEAR(c.kn, 2 * 3e5 * 1e5 / (3e5 + 1e5), kRel * 1e5);
    EXPECT_NEAR(c.kt, 2 * kt_a * 4e4 / (kt_a + 4e4), kRel * 4e4);
    // Derived damping coefficients follow the mixed restitution.
    EXPECT_NEAR(c.beta, beta_ref(0.3), 1e-14);
    EXPECT_NEAR(c.damp_hertz, -2 * std::sqrt(5.0 / 6.0) * beta_ref(0.3), 1e-14);
    EXPECT_NEAR(c.zeta, -beta_ref(0.3), 1e-14);
    EXPECT_NEAR(c.sqrt_st_over_sn, std::sqrt(4 * g_star / e_star), kRel);
  }
  // Like pairs: the harmonic mean of a stiffness with itself is that stiffness.
  EXPECT_NEAR(table(0, 0).kn, 3e5, kRel * 3e5);
  EXPECT_NEAR(table(0, 0).kt, kt_a, kRel * kt_a);
  EXPECT_NEAR(table(1, 1).kt, 4e4, kRel * 4e4);
}

TEST(PairTable, IdenticalMaterialsMatchBenchSpecValues) {
  // bench_spec.md section 2 quotes E*, G* and beta for E = 5e8, nu = 0.3, e = 0.5 (8 digits).
  const PairTable table = single_table(0.5);
  EXPECT_NEAR(table(0, 0).e_star, 2.7472527e8, 1e-7 * 2.7472527e8);
  EXPECT_NEAR(table(0, 0).g_star, 5.6561086e7, 1e-7 * 5.6561086e7);
  EXPECT_NEAR(table(0, 0).beta, -0.21545376, 1e-8);
}

TEST(PairTable, OverridesApplySymmetricallyToOnePairOnly) {
  MaterialTable mats;
  mats.add(material("a", 1e9, 0.3, 0.7, 0.5, 1e5));
  mats.add(material("b", 2e9, 0.25, 0.6, 0.4, 2e5));
  mats.add(material("c", 3e9, 0.2, 0.5, 0.3, 3e5));
  PairOverride o;
  o.material_a = 2;
  o.material_b = 0;
  o.restitution = 0.9;
  o.friction = 0.05;
  o.normal_stiffness = 7e5;
  o.tangential_stiffness = 6e5;
  const PairTable plain(mats, {});
  const PairTable table(mats, {o});
  for (const auto& [i, j] : {std::pair{0, 2}, std::pair{2, 0}}) {
    const PairCoeffs& c = table(i, j);
    EXPECT_EQ(c.restitution, 0.9) << i << "," << j;
    EXPECT_EQ(c.friction, 0.05);
    EXPECT_EQ(c.kn, 7e5);
    EXPECT_EQ(c.kt, 6e5);
    // Damping is derived after the override, from the overridden restitution.
    EXPECT_NEAR(c.beta, beta_ref(0.9), 1e-14);
    EXPECT_NEAR(c.zeta, -beta_ref(0.9), 1e-14);
    // Elastic moduli are not overridable and keep the mixed value.
    EXPECT_EQ(c.e_star, plain(i, j).e_star);
  }
  // Every other pair keeps its mixed coefficients.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if ((i == 0 && j == 2) || (i == 2 && j == 0)) continue;
      EXPECT_EQ(table(i, j).restitution, plain(i, j).restitution) << i << "," << j;
      EXPECT_EQ(table(i, j).friction, plain(i, j).friction) << i << "," << j;
      EXPECT_EQ(table(i, j).kn, plain(i, j).kn) << i << "," << j;
    }
}

TEST(DampingBeta, ZeroForElasticMonotonicAndInvertsRestitution) {
  EXPECT_EQ(damping_beta(1.0), 0.0);
  double prev = -1.0;
  for (int k = 1; k <= 100; ++k) {
    const double e = 0.01 * k;
    const double beta = damping_beta(e);
    EXPECT_GT(beta, prev) << "e " << e;  // strictly increasing in e
    EXPECT_LE(beta, 0.0);
    EXPECT_GT(beta, -1.0);
    prev = beta;
    // zeta = -beta is the damping ratio of a linear oscillator with restitution e:
    // e = exp(-pi zeta / sqrt(1 - zeta^2)) (PHYSICS.md).
    const double zeta = -beta;
    EXPECT_NEAR(std::exp(-kPi * zeta / std::sqrt(1 - zeta * zeta)), e, 1e-12 * e + 1e-15);
  }
}

// --- critical time step references ------------------------------------------------------

TEST(ReferenceTime, HertzIsRayleighTime) {
  // The bench material and its smallest sphere (bench_spec.md sections 1-2).
  Material m = material("bench", 5e8, 0.3, 0.5, 0.5);
  m.density = 2650.0;
  const double r = 0.45e-3;
  const double g = 5e8 / (2 * 1.3);
  const double t_r = kPi * r * std::sqrt(2650.0 / g) / (0.1631 * 0.3 + 0.8766);
  const double t = HertzMindlin::reference_time(m, r, 1.0, 0.0);
  EXPECT_NEAR(t, t_r, kRel * t_r);
  // bench_spec.md: its dt = 1e-6 s is 0.18 of this Rayleigh time (quoted to 2 digits).
  EXPECT_NEAR(1e-6 / t, 0.18, 0.005);
  // Linear in the radius.
  EXPECT_NEAR(HertzMindlin::reference_time(m, 2 * r, 1.0, 0.0), 2 * t, kRel * t);
}

TEST(ReferenceTime, HertzCohesiveTimeIsTheStiffnessAtSeveralPullOffs) {
  // Chen's clay grains with the calibrated DMT surface energy.
  auto table = [](double gamma) {
    MaterialTable mats;
    Material m = material("clay", 5e7, 0.3, 0.3, 0.577);
    m.surface_energy = gamma;
    mats.add(m);
    return PairTable(mats, {});
  };
  const double r = 0.5e-3, r_eff = 0.5 * r, mass = 2650.0 * 4.0 / 3.0 * kPi * r * r * r;
  const PairCoeffs c = table(19.05)(0, 0);
  const double t = HertzMindlin::cohesive_reference_time(c, r_eff, mass);
  // The stiffness m / t^2 is 2 E* sqrt(R* delta): at that delta the Hertz force is the
  // factor's pull-offs.
  const double k = mass / (t * t);
  const double overlap = (k / (2.0 * c.e_star)) * (k / (2.0 * c.e_star)) / r_eff;
  const double f = (4.0 / 3.0) * c.e_star * std::sqrt(r_eff) * std::pow(overlap, 1.5);
  EXPECT_NEAR(f, HertzMindlin::kCohesiveLoadFactor * 2.0 * kPi * 19.05 * r_eff, 1e-9 * f);
  // This clay's overlap there is about 8% of the radius (the settled layer's deepest: 8.5%),
  // and its time under the Rayleigh time: at 0.2 of the latter the layer never rests.
  EXPECT_NEAR(overlap / r, 0.081, 0.002);
  const double t_rayleigh =
      HertzMindlin::reference_time(material("clay", 5e7, 0.3, 0.3, 0.577), r, mass, 0.0);
  EXPECT_LT(HertzMindlin::kCohesiveMaxDtFraction * t, 0.2 * t_rayleigh);
  // delta ~ Gamma^(2/3), k ~ sqrt(delta): t ~ Gamma^(-1/6).
  EXPECT_NEAR(HertzMindlin::cohesive_reference_time(table(64.0 * 19.05)(0, 0), r_eff, mass), 0.5 * t,
              1e-12 * t);
  EXPECT_TRUE(std::isinf(HertzMindlin::cohesive_reference_time(table(0.0)(0, 0), r_eff, mass)));
}

TEST(ReferenceTime, LinearIsSqrtMassOverStiffness) {
  const Material m = material("lin", 0.0, 0.3, 0.5, 0.5, 1e5);
  const double mass = 4e-4, kn = 2.5e5;
  EXPECT_NEAR(LinearSpring::reference_time(m, 1e-3, mass, kn), std::sqrt(mass / kn),
              kRel * std::sqrt(mass / kn));
}

// --- registry ---------------------------------------------------------------------------

TEST(ContactModels, LookupByNameRoundTrips) {
  EXPECT_EQ(contact_model_from_name("hertz_mindlin"), ContactModel::HertzMindlin);
  EXPECT_EQ(contact_model_from_name("linear"), ContactModel::Linear);
  std::set<std::string_view> names;
  for (const ContactModelInfo& info : kContactModels) {
    EXPECT_TRUE(names.insert(info.name).second) << "duplicate name " << info.name;
    EXPECT_EQ(contact_model_from_name(std::string(info.name)), info.model);
    EXPECT_EQ(contact_model_name(info.model), info.name);
    EXPECT_FALSE(info.doc.empty());
    // The dispatcher hands out the law the table row names.
    const std::string_view dispatched =
        dispatch_contact_model(info.model, [](auto law) { return std::string_view(decltype(law)::kName); });
    EXPECT_EQ(dispatched, info.name);
  }
  EXPECT_THROW(contact_model_from_name("hertz"), Error);
  EXPECT_THROW(contact_model_from_name(""), Error);
}

}  // namespace
}  // namespace kerf
