#include "kerf/parallel/halo.hpp"

#include "kerf/particles/pack.hpp"

namespace kerf {

void HaloPlan::update(ParticleStore& p, const Comm& comm) {
  const std::size_t bytes = packed_size(p, kGhostUpdate);
  std::vector<MPI_Request> reqs;
  reqs.reserve(2 * links.size());
  for (auto& link : links) {
    link.recv_buf.resize(link.recv_slot.size() * bytes);
    reqs.emplace_back();
    MPI_Irecv(link.recv_buf.data(), static_cast<int>(link.recv_buf.size()), MPI_BYTE, link.rank, 11,
              comm.raw(), &reqs.back());
  }
  for (auto& link : links) {
    pack_particles(p, link.send, kGhostUpdate, link.send_buf);
    reqs.emplace_back();
    MPI_Isend(link.send_buf.data(), static_cast<int>(link.send_buf.size()), MPI_BYTE, link.rank, 11,
              comm.raw(), &reqs.back());
  }
  copy_particles(p, self_src, self_dst, kGhostUpdate);
  MPI_Waitall(static_cast<int>(reqs.size()), reqs.data(), MPI_STATUSES_IGNORE);
  for (auto& link : links) unpack_particles(p, link.recv_slot, kGhostUpdate, link.recv_buf.data());
}

std::size_t HaloPlan::n_ghosts_expected() const {
  std::size_t n = self_dst.size();
  for (const auto& link : links) n += link.recv_slot.size();
  return n;
}

}  // namespace kerf
