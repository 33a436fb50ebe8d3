#include "kerf/setup/bond_setup.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "kerf/contact/bond_forces.hpp"
#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"
#include "kerf/core/number_text.hpp"
#include "kerf/neighbor/pair_list_builder.hpp"

namespace kerf {

namespace {

std::string fmt(double v) { return number_text(v, 6); }

BondProperties read_properties(const DeckView& v, const BondProperties* base) {
  BondProperties pr = base != nullptr ? *base : BondProperties{};
  if (base == nullptr) {
    pr.radius_multiplier = v.real("radius_multiplier");
    pr.modulus = v.real("modulus");
    pr.stiffness_ratio = v.real("stiffness_ratio");
  } else {
    if (v.real("modulus") > 0.0) pr.modulus = v.real("modulus");
    if (v.real("stiffness_ratio") > 0.0) pr.stiffness_ratio = v.real("stiffness_ratio");
  }
  pr.tensile_mean = v.real("tensile_strength");
  pr.tensile_sd = v.real("tensile_strength_sd");
  pr.shear_mean = v.real("shear_strength");
  pr.shear_sd = v.real("shear_strength_sd");
  if (v.real("friction_angle") >= 0.0) pr.friction_angle = v.real("friction_angle");
  for (const char* which : {"tensile_strength", "shear_strength"}) {
    const double mean = v.real(which), sd = v.real(std::string(which) + "_sd");
    if (!(mean > 0.0))
      throw InputError(v.key_path(which), "bonds need a strength > 0 [Pa] (got " + fmt(mean) + ")");
    if (sd > mean)
      throw InputError(v.key_path(std::string(which) + "_sd"),
                       fmt(sd) + " is larger than the mean " + fmt(mean) +
                           ": the scatter must not exceed the mean strength");
  }
  return pr;
}

Vec3 joint_normal(const DeckView& j) {
  const bool by_vector = j.has("normal"), by_angles = j.has("dip") || j.has("dip_direction");
  if (by_vector && by_angles)
    throw InputError(j.key_path("normal"),
                     "give the joint plane by normal or by dip and dip_direction, not both");
  if (by_vector) {
    const Vec3 n = j.vec3("normal");
    if (!(n.norm() > 0.0) || !n.allFinite())
      throw InputError(j.key_path("normal"), "a joint normal must be a non-zero vector (got [" + fmt(n.x()) +
                                                 ", " + fmt(n.y()) + ", " + fmt(n.z()) + "])");
    return n.normalized();
  }
  if (!(j.has("dip") && j.has("dip_direction")))
    throw InputError(j.key_path("dip"), "a joint set needs normal, or both dip and dip_direction [deg]");
  // Upward normal of a plane dipping `dip` towards azimuth `dip_direction` (x east, y north, z up).
  const double dip = j.real("dip") * std::numbers::pi / 180.0;
  const double dd = j.real("dip_direction") * std::numbers::pi / 180.0;
  return Vec3(std::sin(dip) * std::sin(dd), std::sin(dip) * std::cos(dd), std::cos(dip));
}

}  // namespace

void configure_bonds(const Deck& deck, Simulation& sim) {
  const DeckView b = deck.root().sub("bonds");
  BondRun& run = sim.bonds;
  const std::string model = b.str("model");
  run.model.enabled = model != "none";
  if (!run.model.enabled) return;
  run.model.type = model == "contact" ? BondType::Contact : BondType::Parallel;
  run.model.gap_ratio = b.real("gap_ratio");
  run.model.seed = static_cast<std::uint64_t>(b.integer("seed"));
  run.model.damping = b.real("damping");
  if (!(b.real("modulus") > 0.0))
    throw InputError(b.key_path("modulus"), "bonds.model " + model + " needs a bond modulus > 0 [Pa]");
  run.model.intact = read_properties(b, nullptr);

  run.model.bondable.assign(static_cast<std::size_t>(sim.materials.size()), 0);
  std::vector<std::string> names = b.strings("materials");
  if (names.empty()) names.push_back(deck.root().sub("particles").str("material"));
  for (const std::string& n : names) {
    const int id = sim.materials.id(n);
    if (id < 0) throw InputError(b.key_path("materials"), "unknown material '" + n + "'");
    run.model.bondable[static_cast<std::size_t>(id)] = 1;
  }

  int k = 0;
  for (const DeckView& j : b.items("joints")) {
    JointSet set;
    set.name = j.str_or("name", "joint" + std::to_string(k++));
    set.normal = joint_normal(j);
    set.origin = j.vec3("origin");
    set.spacing = j.real("spacing");
    set.count = static_cast<int>(j.integer("count"));
    set.properties = read_properties(j, &run.model.intact);
    set.friction = j.real("friction");
    if (set.friction < 0.0 && set.friction != -1.0)
      throw InputError(j.key_path("friction"), "a friction coefficient >= 0, or -1 for the materials' (got " +
                                                   fmt(set.friction) + ")");
    run.model.joints.push_back(set);
  }
  const auto regions = b.items("damage_regions");
  if (regions.size() > static_cast<std::size_t>(BondSlot::kMaxRegions))
    throw InputError(b.key_path("damage_regions"), std::to_string(regions.size()) + " regions: at most " +
                                                       std::to_string(BondSlot::kMaxRegions) +
                                                       " are allowed");
  for (const DeckView& r : regions) {
    DamageRegion reg;
    reg.name = r.str("name");
    reg.lo = r.vec3("lo");
    reg.hi = r.vec3("hi");
    for (int d = 0; d < 3; ++d)
      if (!(reg.hi[d] > reg.lo[d])) throw InputError(r.key_path("hi"), "must exceed lo in every component");
    run.regions.push_back(reg);
  }
  sim.pair_history_stride = sim.contact_history + BondSlot::kSize;
  run.model.derive_constants();
  run.set_friction = run.model.set_friction();
  run.install_pending = true;

  // Contact history from sample preparation (made without bonds) gets the wider line.
  if (!sim.pair_list.order.empty()) {
    collect_pair_history(sim.particles, sim.pair_list, sim.pair_records);
    sim.pair_list.clear();
  }
  HistoryRecords& rec = sim.pair_records;
  if (rec.stride != sim.pair_history_stride) {
    std::vector<double> wide(rec.size() * static_cast<std::size_t>(sim.pair_history_stride), 0.0);
    for (std::size_t r = 0; r < rec.size(); ++r) {
      const auto line = rec.value(r);
      std::copy(line.begin(), line.end(),
                wide.begin() + static_cast<std::ptrdiff_t>(r) * sim.pair_history_stride);
    }
    rec.values = std::move(wide);
    rec.stride = sim.pair_history_stride;
  }
}

void finalize_bonds(const Deck& deck, Simulation& sim) {
  BondRun& run = sim.bonds;
  if (!run.model.enabled) return;
  const double reach = run.model.gap_ratio * 2.0 * sim.max_radius;
  // The default skin follows the mean grain, which in a graded bed is a fine one, while
  // the coarse pairs' bonds reach farther: it grows to hold them with the margin under
  // which a stretched bond breaks (kBondMaxGapPerSkin), or a bond made at the widest gap
  // would break at the first step.
  const bool default_skin = !(deck.root().sub("contact").real("skin") > 0.0);
  if (default_skin && reach > kBondMaxGapPerSkin * sim.skin) {
    sim.skin = reach / kBondMaxGapPerSkin;
    log::info("contact.skin: " + fmt(sim.skin) + " m, so that bonds spanning gaps up to " + fmt(reach) +
              " m (bonds.gap_ratio of the largest pair) stay in the lists");
  }
  if (reach > sim.skin)
    throw InputError(deck.root().sub("bonds").key_path("gap_ratio"),
                     fmt(run.model.gap_ratio) + " lets bonds span gaps up to " + fmt(reach) +
                         " m, more than contact.skin = " + fmt(sim.skin) +
                         " m: lower gap_ratio or raise contact.skin to at least " + fmt(reach));
}

double bond_reference_time(const Simulation& sim) {
  const BondRun& run = sim.bonds;
  if (!run.model.enabled) return std::numeric_limits<double>::infinity();
  const auto& p = sim.particles;
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    if (!run.model.bondable[static_cast<std::size_t>(p.material[i])]) continue;
    t = std::min(t, std::sqrt(p.mass[i] / run.model.max_axial_stiffness(p.radius[i])));
  }
  return sim.comm.min(t);
}

}  // namespace kerf
