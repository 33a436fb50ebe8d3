#include "kerf/geometry/grain_crushing.hpp"

#include <cmath>
#include <limits>

#include "kerf/geometry/triangle_mesh.hpp"

namespace kerf {

bool can_crush(const ParticleStore& p, std::size_t i, std::span<const CrushingLaw> laws) {
  if (i >= p.n_owned()) return false;
  if ((p.flags[i] & (kFlagFixed | kFlagClump | kFlagCrushed)) != 0) return false;
  return laws[static_cast<std::size_t>(p.material[i])].crushes();
}

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

/// sigma d^2 of each owned grain, sigma its own strength, or infinity where it cannot
/// crush: worked out once a pass, not once a contact.
std::vector<double> crushing_forces(const ParticleStore& p, std::span<const CrushingLaw> laws) {
  std::vector<double> limit(p.n_owned(), kNever);
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    if (can_crush(p, i, laws)) {
      const double d = 2.0 * p.radius[i];
      limit[i] = laws[static_cast<std::size_t>(p.material[i])].grain_strength(p.gid[i], d) * d * d;
    }
  return limit;
}

/// The limit of particle i: its own if it is owned, never for a ghost (its owner judges it).
double limit_of(const std::vector<double>& limit, std::size_t i) {
  return i < limit.size() ? limit[i] : kNever;
}

void judge_pairs(const ParticleStore& p, const PairList& list, const PairTable& table, const Box& box,
                 const std::vector<double>& limit, ElasticNormalForce force,
                 std::vector<std::uint8_t>& mark) {
  const Vec3 box_length = box.length();
  const bool periodic = box.any_periodic();
  for (std::size_t k = 0; k < list.order.size(); ++k) {
    const std::uint32_t i = list.order[k];
    const double limit_i = limit_of(limit, i);
    for (std::uint32_t e = list.row_start[k]; e < list.row_start[k + 1]; ++e) {
      const std::uint32_t j = list.partner[e];
      const double limit_j = limit_of(limit, j);
      if (limit_i == kNever && limit_j == kNever) continue;
      // The separation as the force loop forms it (pair_forces.hpp).
      Vec3 d = p.x[i] - p.x[j];
      if (periodic && p.image[i] != p.image[j])
        for (int a = 0; a < 3; ++a)
          d[a] += static_cast<double>(p.image[i][a] - p.image[j][a]) * box_length[a];
      const double rsum = p.radius[i] + p.radius[j];
      const double dist2 = d.squaredNorm();
      if (!(dist2 < rsum * rsum)) continue;
      const double overlap = rsum - std::sqrt(dist2);
      const double r_eff = p.radius[i] * p.radius[j] / rsum;
      const double fn = force(table(p.material[i], p.material[j]), r_eff, overlap);
      if (fn >= limit_i) mark[i] = 1;
      if (fn >= limit_j) mark[j] = 1;
    }
  }
}

void judge_surfaces(const ParticleStore& p, const SurfaceSet& surfaces, const std::vector<SurfaceList>& lists,
                    const PairTable& table, const std::vector<double>& limit, ElasticNormalForce force,
                    std::vector<std::uint8_t>& mark) {
  MeshScratch scratch;
  std::vector<MeshContact> found;
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    const Surface& surf = *surfaces[s];
    const SurfaceList& list = lists[s];
    const TriangleMesh* mesh = surf.mesh();
    const Pose pose = surf.pose();
    for (std::size_t k = 0; k < list.particle.size(); ++k) {
      const std::uint32_t i = list.particle[k];
      if (limit[i] == kNever || mark[i]) continue;  // surface lists hold owned grains only
      const double r = p.radius[i];
      const PairCoeffs& c = table.surface(p.material[i], surf.material());
      if (mesh != nullptr) {
        const std::span<const std::uint32_t> cand(list.cand.data() + list.cand_start[k],
                                                  list.cand_start[k + 1] - list.cand_start[k]);
        mesh->contacts(pose.to_rest(p.x[i]), r, cand, scratch, found);
        for (const MeshContact& m : found)
          if (force(c, r, r - m.distance) >= limit[i]) mark[i] = 1;
        continue;
      }
      Vec3 normal, point;
      const double dist = surf.signed_distance(p.x[i], normal, point);
      if (dist < r && force(c, r, r - dist) >= limit[i]) mark[i] = 1;
    }
  }
}

}  // namespace

void find_crushed_grains(const ParticleStore& p, const PairList& pairs, const PairTable& table,
                         const Box& box, const SurfaceSet& surfaces,
                         const std::vector<SurfaceList>& surface_lists, std::span<const CrushingLaw> laws,
                         ElasticNormalForce force, std::vector<std::uint32_t>& crushed) {
  crushed.clear();
  const std::vector<double> limit = crushing_forces(p, laws);
  std::vector<std::uint8_t> mark(p.n_owned(), 0);
  judge_pairs(p, pairs, table, box, limit, force, mark);
  judge_surfaces(p, surfaces, surface_lists, table, limit, force, mark);
  for (std::size_t i = 0; i < mark.size(); ++i)
    if (mark[i]) crushed.push_back(static_cast<std::uint32_t>(i));
}

}  // namespace kerf
