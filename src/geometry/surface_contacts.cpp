#include "kerf/geometry/surface_contacts.hpp"

#include <algorithm>

namespace kerf {

void build_surface_lists(const ParticleStore& p, const SurfaceSet& surfaces, const std::vector<Vec3>& offsets,
                         double skin, int stride, const HistoryRecords& records,
                         std::vector<SurfaceList>& lists) {
  lists.resize(surfaces.size());
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    SurfaceList& list = lists[s];
    list.stride = stride;
    list.particle.clear();
    Vec3 normal, point;
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      if (surfaces[s]->signed_distance(p.x_list_ref[i], offsets[s], normal, point) < p.radius[i] + skin)
        list.particle.push_back(static_cast<std::uint32_t>(i));
    list.history.assign(list.particle.size() * static_cast<std::size_t>(stride), 0.0);
  }
  // Records are sorted by (gid, surface); lists hold owned particles in gid order.
  if (records.size() == 0) return;
  for (std::size_t s = 0; s < surfaces.size(); ++s) {
    SurfaceList& list = lists[s];
    for (std::size_t k = 0; k < list.particle.size(); ++k) {
      const std::pair<std::int64_t, std::int64_t> key{p.gid[list.particle[k]], static_cast<std::int64_t>(s)};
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
    for (std::size_t k = 0; k < list.particle.size(); ++k) {
      const double* h = list.history.data() + k * static_cast<std::size_t>(list.stride);
      if (!is_zero_history(h, list.stride))
        records.add(p.gid[list.particle[k]], static_cast<std::int64_t>(s), h);
    }
  }
  records.sort_unique();
}

}  // namespace kerf
