#pragma once
// Halo (ghost) plan, built once per list rebuild and reused every step (the Cabana halo
// idea): which owned particles go to which neighbor rank, with which periodic shift,
// and where each received copy lands in the ghost range.
#include <cstdint>
#include <vector>

#include "kerf/parallel/comm.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

struct HaloPlan {
  struct Link {
    int rank = -1;
    std::vector<std::uint32_t> send;       ///< owned local indices to send, in order
    std::vector<std::uint32_t> recv_slot;  ///< ghost local index of each received copy
    std::vector<std::byte> send_buf, recv_buf;
  };
  std::vector<Link> links;  ///< one per neighbor rank, ascending rank
  /// Periodic images of own particles: ghost local index <- owned local index.
  std::vector<std::uint32_t> self_src, self_dst;

  /// Copies the kGhostUpdate fields of every sent particle onto its ghosts.
  void update(ParticleStore& p, const Comm& comm);
  std::size_t n_ghosts_expected() const;
};

}  // namespace kerf
