#pragma once
// Spatial domain decomposition: bins -> blocks -> ranks (OwnerMap), migration of owned
// particles with their contact history when their bin changes owner, ghost builds and
// per-step ghost updates (HaloPlan). Knows nothing of contact laws or output.
#include <cstdint>
#include <vector>

#include "kerf/core/box.hpp"
#include "kerf/parallel/comm.hpp"
#include "kerf/parallel/halo.hpp"
#include "kerf/parallel/owner_map.hpp"
#include "kerf/particles/history_records.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

struct MigrationStats {
  std::int64_t sent = 0, received = 0;
};

class Decomposition {
 public:
  Decomposition() = default;
  Decomposition(const Comm& comm, const Box& box, double min_bin_size, int block_bins);

  const Comm& comm() const { return comm_; }
  const BinGrid& grid() const { return map_.grid(); }
  const OwnerMap& owner_map() const { return map_; }
  const Box& box() const { return map_.grid().box(); }
  const HaloPlan& halo() const { return halo_; }

  /// Bins of the owned particles from their bin points (x_list_ref; a clump member's
  /// body centre); sets their periodic image.
  void bin_owned(ParticleStore& p);
  const std::vector<int>& owned_bin() const { return owned_bin_; }

  /// Global weight per block: `per_particle` for each owned particle plus `extra[i]` (e.g.
  /// its pair count); summed over ranks.
  std::vector<std::int64_t> block_weights(const ParticleStore& p, std::int64_t per_particle,
                                          const std::vector<std::int64_t>& extra) const;
  /// New owner map from block weights (METIS on rank 0, broadcast). Call bin_owned() and
  /// migrate() afterwards.
  void repartition(const std::vector<std::int64_t>& weights);

  /// Sends every owned particle whose bin another rank owns to that rank, with the pair
  /// and surface history records that involve it. Leaves owned particles sorted by gid
  /// and ghosts cleared; records keep what this rank may still need (sorted, unique).
  MigrationStats migrate(ParticleStore& p, HistoryRecords& pair_hist, HistoryRecords& surface_hist);

  /// Builds the halo plan from the owned bins and fills the ghost range, sorted by
  /// (gid, image).
  void build_ghosts(ParticleStore& p);
  void update_ghosts(ParticleStore& p) { halo_.update(p, comm_); }

 private:
  void build_bin_targets();

  Comm comm_;
  OwnerMap map_;
  std::vector<int> owned_bin_;
  /// Per bin owned here: ranks (and shifts) whose bins touch it, CSR over all bins.
  struct Target {
    int rank;
    Int3 shift;
  };
  std::vector<std::uint32_t> target_start_;
  std::vector<Target> targets_;
  std::vector<int> neighbor_ranks_;  ///< ranks owning a bin next to one of ours
  HaloPlan halo_;
};

}  // namespace kerf
