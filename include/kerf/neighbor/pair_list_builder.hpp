#pragma once
// Builds the canonical Verlet pair list (see PairList) with linked cells: a pair is
// listed when its surfaces are closer than `skin` at x_list_ref, and at least one of the
// two is owned. Contact history from `records` is attached to the pairs that carry it.
#include "kerf/core/box.hpp"
#include "kerf/particles/history_records.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

struct PairListStats {
  std::size_t pairs = 0;
  std::size_t histories_attached = 0;
};

/// `grid` gives the cell size (>= largest contact distance + skin) and the box; ghosts
/// may lie up to one cell outside the box. `extra_range` widens the contact distance
/// (for laws that act before touching, e.g. cohesion).
PairListStats build_pair_list(const ParticleStore& p, const BinGrid& grid, double skin,
                              const HistoryRecords& records, PairList& list);

/// The inverse: every non-zero pair history of the list as records keyed by global ids.
void collect_pair_history(const ParticleStore& p, const PairList& list, HistoryRecords& records);

}  // namespace kerf
