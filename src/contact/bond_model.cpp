#include "kerf/contact/bond_model.hpp"

#include <cmath>
#include <numbers>

#include "kerf/core/hash.hpp"

namespace kerf {

namespace {

double truncated(double mean, double sd, double z) {
  z = std::clamp(z, -3.0, 3.0);
  return std::max(mean + sd * z, 1e-3 * mean);
}

}  // namespace

int BondModel::set_of(const Vec3& xa, const Vec3& xb) const {
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const JointSet& j = joints[k];
    const double da = j.normal.dot(xa - j.origin) / j.spacing;
    const double db = j.normal.dot(xb - j.origin) / j.spacing;
    // Plane m lies between the centres if floor() of their plane coordinates differ;
    // only planes 0 .. count-1 exist.
    const double lo = std::min(da, db), hi = std::max(da, db);
    const double first = std::ceil(lo);
    if (first <= hi && first <= static_cast<double>(j.count - 1) && std::floor(hi) >= 0.0)
      return static_cast<int>(k) + 1;
  }
  return 0;
}

void BondModel::sample_strengths(int set, std::int64_t a, std::int64_t b, double& tensile,
                                 double& shear) const {
  const BondProperties& pr = properties(set);
  std::uint64_t h = splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(a)));
  h = splitmix64(h ^ static_cast<std::uint64_t>(b));
  const double u1 = unit_open(splitmix64(h + 1)), u2 = unit_open(splitmix64(h + 2));
  // Box-Muller: two independent standard normal deviates.
  const double rad = std::sqrt(-2.0 * std::log(u1)), ang = 2.0 * std::numbers::pi * u2;
  tensile = truncated(pr.tensile_mean, pr.tensile_sd, rad * std::cos(ang));
  shear = truncated(pr.shear_mean, pr.shear_sd, rad * std::sin(ang));
}

std::vector<double> BondModel::set_friction() const {
  std::vector<double> out(1 + joints.size(), -1.0);
  bool any = false;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    out[k + 1] = joints[k].friction;
    any = any || joints[k].friction >= 0.0;
  }
  return any ? out : std::vector<double>{};
}

void BondModel::derive_constants() {
  constants.clear();
  for (int s = 0; s <= static_cast<int>(joints.size()); ++s) {
    const BondProperties& pr = properties(s);
    constants.push_back({pr.radius_multiplier, pr.modulus, 1.0 / pr.stiffness_ratio,
                         type == BondType::Parallel ? 1.0 : 0.0,
                         std::tan(pr.friction_angle * std::numbers::pi / 180.0)});
  }
}

double BondModel::max_axial_stiffness(double r) const {
  double k = 0.0;
  for (int s = 0; s <= static_cast<int>(joints.size()); ++s) {
    const ParallelBondParams pb = params(s, r, r);
    k = std::max(k, pb.normal_stiffness * pb.area());
  }
  return k;
}

}  // namespace kerf
