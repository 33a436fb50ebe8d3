#include "kerf/geometry/surface_contacts.hpp"

#include <algorithm>

namespace kerf {

namespace {

/// The mesh's list: particles with a triangle within radius + skin at the list pose,
/// each with those triangles as candidates and kMeshSlots free slots.
void build_mesh_list(const ParticleStore& p, const TriangleMesh& mesh, const Pose& pose, double skin,
                     SurfaceList& list) {
  list.slots = kMeshSlots;
  list.cand_start.assign(1, 0);
  list.cand.clear();
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const std::size_t before = list.cand.size();
    mesh.triangles_near(pose.to_rest(p.x_list_ref[i]), p.radius[i] + skin, list.cand);
    if (list.cand.size() == before) continue;
    list.particle.push_back(static_cast<std::uint32_t>(i));
    list.cand_start.push_back(static_cast<std::uint32_t>(list.cand.size()));
  }
  list.feature.assign(list.particle.size() * kMeshSlots, -1);
  list.history.assign(list.particle.size() * kMeshSlots * static_cast<std::size_t>(list.stride), 0.0);
}

/// Puts a mesh particle's records (gid, s + stride * (feature + 1)) into its slots.
void restore_mesh_slots(std::int64_t gid, std::int64_t s, const HistoryRecords& records, SurfaceList& list,
                        std::size_t k) {
  auto it = std::lower_bound(records.keys.begin(), records.keys.end(),
                             std::pair<std::int64_t, std::int64_t>{gid, 0});
  int slot = 0;
  for (; it != records.keys.end() && it->first == gid && slot < list.slots; ++it) {
    if (it->second < kSurfaceKeyStride || it->second % kSurfaceKeyStride != s) continue;
    list.feature[k * static_cast<std::size_t>(list.slots) + static_cast<std::size_t>(slot)] =
        static_cast<std::int32_t>(it->second / kSurfaceKeyStride - 1);
    const auto src = records.value(static_cast<std::size_t>(it - records.keys.begin()));
    std::copy(src.begin(), src.end(), list.slot_hist(k, slot));
    ++slot;
  }
}

}  // namespace

void build_surface_lists(const ParticleStore& p, const SurfaceSet& surfaces, const std::vector<Pose>& poses,
                         double skin, int stride, const HistoryRecords& records,
                         std::vector<SurfaceList>& lists) {
  lists.resize(surfaces.size());
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    SurfaceList& list = lists[s];
    list.stride = stride;
    list.particle.clear();
    if (const TriangleMesh* mesh = surfaces[s]->mesh()) {
      build_mesh_list(p, *mesh, poses[s], skin, list);
      continue;
    }
    list.slots = 1;
    Vec3 normal, point;
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      if (surfaces[s]->signed_distance_at(p.x_list_ref[i], poses[s], normal, point) < p.radius[i] + skin)
        list.particle.push_back(static_cast<std::uint32_t>(i));
    list.history.assign(list.particle.size() * static_cast<std::size_t>(stride), 0.0);
  }
  // Records are sorted by (gid, surface key); lists hold owned particles in gid order.
  if (records.size() == 0) return;
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    SurfaceList& list = lists[s];
    const bool mesh = surfaces[s]->mesh() != nullptr;
    for (std::size_t k = 0; k < list.particle.size(); ++k) {
      const std::int64_t gid = p.gid[list.particle[k]];
      if (mesh) {
        restore_mesh_slots(gid, static_cast<std::int64_t>(s), records, list, k);
        continue;
      }
      const std::pair<std::int64_t, std::int64_t> key{gid, static_cast<std::int64_t>(s)};
      const auto it = std::lower_bound(records.keys.begin(), records.keys.end(), key);
      if (it == records.keys.end() || *it != key) continue;
      const auto src = records.value(static_cast<std::size_t>(it - records.keys.begin()));
      std::copy(src.begin(), src.end(), list.hist(k));
    }
  }
}

void collect_surface_history(const ParticleStore& p, const std::vector<SurfaceList>& lists,
                             HistoryRecords& records) {
  records.clear();
  records.stride = lists.empty() ? records.stride : lists.front().stride;
  for (std::size_t s = 0; s < lists.size(); ++s) {
    const SurfaceList& list = lists[s];
    const auto stride = static_cast<std::size_t>(list.stride);
    const auto slots = static_cast<std::size_t>(list.slots);
    const bool mesh = !list.feature.empty();
    for (std::size_t k = 0; k < list.particle.size(); ++k)
      for (std::size_t slot = 0; slot < slots; ++slot) {
        const double* h = list.history.data() + (k * slots + slot) * stride;
        if (is_zero_history(h, list.stride)) continue;
        std::int64_t key = static_cast<std::int64_t>(s);
        if (mesh) {
          const std::int32_t f = list.feature[k * slots + slot];
          if (f < 0) continue;
          key += kSurfaceKeyStride * (static_cast<std::int64_t>(f) + 1);
        }
        records.add(p.gid[list.particle[k]], key, h);
      }
  }
  records.sort_unique();
}

void match_mesh_slots(const TriangleMesh& mesh, std::span<const MeshContact> found, std::int32_t* feature,
                      double* history, int stride, std::vector<int>& slot) {
  slot.assign(found.size(), -1);
  bool claimed[kMeshSlots] = {};
  // The same feature as last step.
  for (std::size_t c = 0; c < found.size(); ++c)
    for (int s = 0; s < kMeshSlots; ++s)
      if (!claimed[s] && feature[s] == found[c].feature) {
        slot[c] = s;
        claimed[s] = true;
        break;
      }
  // A neighbouring feature: the contact slid on to it. Of several, the lowest feature
  // id, so that the choice depends on the slots' contents, not their order (a list
  // rebuild or a restart packs the slots anew).
  for (std::size_t c = 0; c < found.size(); ++c) {
    if (slot[c] >= 0) continue;
    int best = -1;
    for (int s = 0; s < kMeshSlots; ++s)
      if (!claimed[s] && feature[s] >= 0 && mesh.features_adjacent(feature[s], found[c].feature) &&
          (best < 0 || feature[s] < feature[best]))
        best = s;
    if (best < 0) continue;
    slot[c] = best;
    claimed[best] = true;
    feature[best] = found[c].feature;
  }
  // Contacts that ended free their slots; new ones take free slots with no history.
  for (int s = 0; s < kMeshSlots; ++s)
    if (!claimed[s] && feature[s] >= 0) {
      feature[s] = -1;
      std::fill(history + s * stride, history + (s + 1) * stride, 0.0);
    }
  for (std::size_t c = 0; c < found.size(); ++c) {
    if (slot[c] >= 0) continue;
    for (int s = 0; s < kMeshSlots; ++s)
      if (!claimed[s]) {
        slot[c] = s;
        claimed[s] = true;
        feature[s] = found[c].feature;
        break;
      }
  }
}

}  // namespace kerf
