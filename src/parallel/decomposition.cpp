#include "kerf/parallel/decomposition.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <unordered_map>

#include "kerf/core/error.hpp"
#include "kerf/parallel/partitioner.hpp"
#include "kerf/particles/pack.hpp"

namespace kerf {

namespace {

void put_records(ByteWriter& w, const HistoryRecords& rec, const std::vector<std::size_t>& which) {
  w.put<std::uint64_t>(which.size());
  for (const std::size_t k : which) {
    w.put(rec.keys[k]);
    for (const double v : rec.value(k)) w.put(v);
  }
}

void get_records(ByteReader& r, HistoryRecords& rec) {
  const auto n = r.get<std::uint64_t>();
  std::vector<double> h(static_cast<std::size_t>(rec.stride));
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto key = r.get<std::pair<std::int64_t, std::int64_t>>();
    for (auto& v : h) v = r.get<double>();
    rec.add(key.first, key.second, h.data());
  }
}

bool image_less(const Int3& a, const Int3& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

}  // namespace

Decomposition::Decomposition(const Comm& comm, const Box& box, double min_bin_size, int block_bins)
    : comm_(comm), map_(BinGrid(box, min_bin_size), block_bins) {
  build_bin_targets();
}

void Decomposition::bin_owned(ParticleStore& p) {
  const std::size_t n = p.n_owned();
  owned_bin_.resize(n);
  const BinGrid& g = grid();
  for (std::size_t i = 0; i < n; ++i) {
    Int3 wrap{};
    owned_bin_[i] = g.index(g.locate(p.bin_point(i), wrap));
    p.image[i] = wrap;
  }
}

std::vector<std::int64_t> Decomposition::block_weights(const ParticleStore& p, std::int64_t per_particle,
                                                       const std::vector<std::int64_t>& extra) const {
  std::vector<std::int64_t> w(static_cast<std::size_t>(map_.n_blocks()), 0);
  const BinGrid& g = grid();
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    Int3 wrap{};
    const int b = map_.block_of_bin(g.locate(p.bin_point(i), wrap));
    w[static_cast<std::size_t>(b)] += per_particle + (i < extra.size() ? extra[i] : 0);
  }
  comm_.sum_in_place(w);
  return w;
}

void Decomposition::repartition(const std::vector<std::int64_t>& weights) {
  std::vector<int> owner;
  comm_.on_root([&] { owner = partition_blocks(map_, weights, comm_.size()); });
  comm_.broadcast(owner);
  map_.assign(std::move(owner));
  build_bin_targets();
}

void Decomposition::build_bin_targets() {
  const BinGrid& g = grid();
  const auto& dims = g.dims();
  const auto& periodic = g.box().periodic;
  const int me = comm_.rank();
  target_start_.assign(static_cast<std::size_t>(g.n_bins()) + 1, 0);
  targets_.clear();
  neighbor_ranks_.clear();
  std::vector<Target> row;
  for (int b = 0; b < g.n_bins(); ++b) {
    row.clear();
    const auto c = g.coord(b);
    if (map_.owner_of_bin(c) == me) {
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (dx == 0 && dy == 0 && dz == 0) continue;
            std::array<int, 3> nb{c[0] + dx, c[1] + dy, c[2] + dz};
            Int3 shift{0, 0, 0};
            bool inside = true;
            for (int d = 0; d < 3; ++d) {
              if (nb[d] < 0) {
                if (!periodic[d]) {
                  inside = false;
                  break;
                }
                nb[d] += dims[d];
                shift[d] = 1;  // the neighbor across lo sees this bin beyond hi
              } else if (nb[d] >= dims[d]) {
                if (!periodic[d]) {
                  inside = false;
                  break;
                }
                nb[d] -= dims[d];
                shift[d] = -1;
              }
            }
            if (!inside) continue;
            const int r = map_.owner_of_bin(nb);
            if (r == me && shift == Int3{0, 0, 0}) continue;
            row.push_back({r, shift});
          }
      std::sort(row.begin(), row.end(), [](const Target& a, const Target& b2) {
        return a.rank != b2.rank ? a.rank < b2.rank : image_less(a.shift, b2.shift);
      });
      row.erase(std::unique(row.begin(), row.end(),
                            [](const Target& a, const Target& b2) {
                              return a.rank == b2.rank && a.shift == b2.shift;
                            }),
                row.end());
      targets_.insert(targets_.end(), row.begin(), row.end());
      for (const Target& t : row)
        if (t.rank != me) neighbor_ranks_.push_back(t.rank);
    }
    target_start_[static_cast<std::size_t>(b) + 1] = static_cast<std::uint32_t>(targets_.size());
  }
  std::sort(neighbor_ranks_.begin(), neighbor_ranks_.end());
  neighbor_ranks_.erase(std::unique(neighbor_ranks_.begin(), neighbor_ranks_.end()), neighbor_ranks_.end());
}

MigrationStats Decomposition::migrate(ParticleStore& p, HistoryRecords& pair_hist,
                                      HistoryRecords& surface_hist) {
  MigrationStats stats;
  p.clear_ghosts();
  bin_owned(p);
  const int me = comm_.rank();
  const int nranks = comm_.size();
  const std::size_t n = p.n_owned();
  const BinGrid& g = grid();

  if (nranks > 1) {
    std::vector<std::vector<std::uint32_t>> leaving(static_cast<std::size_t>(nranks));
    std::unordered_map<std::int64_t, int> dest_of;
    std::vector<std::uint8_t> keep(n, 1);
    for (std::size_t i = 0; i < n; ++i) {
      const int r = map_.owner_of_bin(g.coord(owned_bin_[i]));
      if (r == me) continue;
      leaving[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
      dest_of.emplace(p.gid[i], r);
      keep[i] = 0;
    }
    const bool any_leaving = comm_.any(!dest_of.empty());
    if (any_leaving) {
      std::vector<std::vector<std::size_t>> pair_out(static_cast<std::size_t>(nranks));
      std::vector<std::vector<std::size_t>> surf_out(static_cast<std::size_t>(nranks));
      if (!dest_of.empty()) {
        for (std::size_t k = 0; k < pair_hist.size(); ++k) {
          const auto [a, b] = pair_hist.keys[k];
          const auto ia = dest_of.find(a), ib = dest_of.find(b);
          if (ia != dest_of.end()) pair_out[static_cast<std::size_t>(ia->second)].push_back(k);
          if (ib != dest_of.end() && (ia == dest_of.end() || ib->second != ia->second))
            pair_out[static_cast<std::size_t>(ib->second)].push_back(k);
        }
        for (std::size_t k = 0; k < surface_hist.size(); ++k) {
          const auto it = dest_of.find(surface_hist.keys[k].first);
          if (it != dest_of.end()) surf_out[static_cast<std::size_t>(it->second)].push_back(k);
        }
      }
      std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(nranks));
      std::vector<std::byte> packed;
      for (int r = 0; r < nranks; ++r) {
        const auto& idx = leaving[static_cast<std::size_t>(r)];
        if (idx.empty()) continue;
        ByteWriter w(out[static_cast<std::size_t>(r)]);
        w.put<std::uint64_t>(idx.size());
        pack_particles(p, idx, kMigrate, packed);
        w.put_bytes(packed);
        put_records(w, pair_hist, pair_out[static_cast<std::size_t>(r)]);
        put_records(w, surface_hist, surf_out[static_cast<std::size_t>(r)]);
        stats.sent += static_cast<std::int64_t>(idx.size());
      }
      const auto in = comm_.all_to_all(out);
      p.compact_owned(keep);
      for (int r = 0; r < nranks; ++r) {
        const auto& buf = in[static_cast<std::size_t>(r)];
        if (buf.empty()) continue;
        ByteReader rd(buf.data(), buf.size());
        const auto count = rd.get<std::uint64_t>();
        const auto bytes = rd.get_vector<std::byte>();
        const std::size_t first = p.n_owned();
        p.resize(first + count);
        p.set_n_owned(first + count);
        std::vector<std::uint32_t> slots(count);
        std::iota(slots.begin(), slots.end(), static_cast<std::uint32_t>(first));
        unpack_particles(p, slots, kMigrate, bytes.data());
        get_records(rd, pair_hist);
        get_records(rd, surface_hist);
        stats.received += static_cast<std::int64_t>(count);
      }
    }
  }

  // Owned particles in gid order: the order the pair lists and every gather rely on.
  std::vector<std::size_t> order(p.n_owned());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (!std::is_sorted(order.begin(), order.end(),
                      [&](std::size_t a, std::size_t b) { return p.gid[a] < p.gid[b]; })) {
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.gid[a] < p.gid[b]; });
    p.permute_owned(order);
  }
  bin_owned(p);
  pair_hist.sort_unique();
  surface_hist.sort_unique();
  return stats;
}

void Decomposition::build_ghosts(ParticleStore& p) {
  p.clear_ghosts();
  const int me = comm_.rank();
  const std::size_t n = p.n_owned();
  halo_ = HaloPlan{};

  // One link per neighbor rank (ascending; bin adjacency is symmetric, so both sides
  // agree on the set even when one has nothing to send), send lists in gid order.
  std::vector<int> link_of_rank(static_cast<std::size_t>(comm_.size()), -1);
  for (const int r : neighbor_ranks_) {
    link_of_rank[static_cast<std::size_t>(r)] = static_cast<int>(halo_.links.size());
    halo_.links.emplace_back();
    halo_.links.back().rank = r;
  }
  std::vector<std::vector<Int3>> link_shift(halo_.links.size());
  std::vector<Int3> self_shift;
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(owned_bin_[i]);
    for (std::uint32_t t = target_start_[b]; t < target_start_[b + 1]; ++t) {
      const Target& tg = targets_[t];
      if (tg.rank == me) {
        halo_.self_src.push_back(static_cast<std::uint32_t>(i));
        self_shift.push_back(tg.shift);
        continue;
      }
      const auto l = static_cast<std::size_t>(link_of_rank[static_cast<std::size_t>(tg.rank)]);
      halo_.links[l].send.push_back(static_cast<std::uint32_t>(i));
      link_shift[l].push_back(tg.shift);
    }
  }

  // Exchange counts, then the ghost-build fields plus the shift of each copy.
  const std::size_t nl = halo_.links.size();
  std::vector<std::uint64_t> send_count(nl), recv_count(nl);
  std::vector<MPI_Request> reqs;
  for (std::size_t l = 0; l < nl; ++l) {
    send_count[l] = halo_.links[l].send.size();
    reqs.emplace_back();
    MPI_Irecv(&recv_count[l], 1, MPI_UINT64_T, halo_.links[l].rank, 21, comm_.raw(), &reqs.back());
    reqs.emplace_back();
    MPI_Isend(&send_count[l], 1, MPI_UINT64_T, halo_.links[l].rank, 21, comm_.raw(), &reqs.back());
  }
  MPI_Waitall(static_cast<int>(reqs.size()), reqs.data(), MPI_STATUSES_IGNORE);
  reqs.clear();
  const std::size_t bytes = packed_size(p, kGhostBuild) + sizeof(Int3);
  std::vector<std::vector<std::byte>> send_buf(nl), recv_buf(nl);
  std::vector<std::byte> packed;
  for (std::size_t l = 0; l < nl; ++l) {
    recv_buf[l].resize(recv_count[l] * bytes);
    reqs.emplace_back();
    MPI_Irecv(recv_buf[l].data(), static_cast<int>(recv_buf[l].size()), MPI_BYTE, halo_.links[l].rank, 22,
              comm_.raw(), &reqs.back());
  }
  for (std::size_t l = 0; l < nl; ++l) {
    pack_particles(p, halo_.links[l].send, kGhostBuild, packed);
    send_buf[l] = packed;
    const auto* s = reinterpret_cast<const std::byte*>(link_shift[l].data());
    send_buf[l].insert(send_buf[l].end(), s, s + link_shift[l].size() * sizeof(Int3));
    reqs.emplace_back();
    MPI_Isend(send_buf[l].data(), static_cast<int>(send_buf[l].size()), MPI_BYTE, halo_.links[l].rank, 22,
              comm_.raw(), &reqs.back());
  }
  MPI_Waitall(static_cast<int>(reqs.size()), reqs.data(), MPI_STATUSES_IGNORE);

  // Ghosts in arrival order first: links by rank, then own periodic images.
  std::size_t n_ghost = halo_.self_src.size();
  for (std::size_t l = 0; l < nl; ++l) n_ghost += recv_count[l];
  p.resize(n + n_ghost);
  std::size_t next = n;
  std::vector<std::uint32_t> slots;
  for (std::size_t l = 0; l < nl; ++l) {
    const std::size_t cnt = recv_count[l];
    slots.resize(cnt);
    std::iota(slots.begin(), slots.end(), static_cast<std::uint32_t>(next));
    unpack_particles(p, slots, kGhostBuild, recv_buf[l].data());
    const auto* shifts =
        reinterpret_cast<const Int3*>(recv_buf[l].data() + cnt * packed_size(p, kGhostBuild));
    for (std::size_t k = 0; k < cnt; ++k) {
      Int3 sh;
      std::memcpy(&sh, shifts + k, sizeof(Int3));
      for (int d = 0; d < 3; ++d) p.image[next + k][d] += sh[d];
    }
    halo_.links[l].recv_slot = slots;
    next += cnt;
  }
  for (std::size_t k = 0; k < halo_.self_src.size(); ++k) {
    p.copy_entry(halo_.self_src[k], next);
    for (int d = 0; d < 3; ++d) p.image[next][d] += self_shift[k][d];
    halo_.self_dst.push_back(static_cast<std::uint32_t>(next));
    ++next;
  }

  // Sort the ghost range by (gid, image); remap every slot to its sorted position.
  std::vector<std::uint32_t> ghost(n_ghost);
  std::iota(ghost.begin(), ghost.end(), static_cast<std::uint32_t>(n));
  std::sort(ghost.begin(), ghost.end(), [&](std::uint32_t a, std::uint32_t b) {
    if (p.gid[a] != p.gid[b]) return p.gid[a] < p.gid[b];
    return image_less(p.image[a], p.image[b]);
  });
  std::vector<std::uint32_t> new_slot(n + n_ghost);
  for (std::size_t k = 0; k < n_ghost; ++k) new_slot[ghost[k]] = static_cast<std::uint32_t>(n + k);
  p.for_each_field([&](const FieldInfo&, auto& column) {
    const std::vector old(column.begin() + static_cast<std::ptrdiff_t>(n), column.end());
    for (std::size_t k = 0; k < n_ghost; ++k) column[n + k] = old[ghost[k] - n];
  });
  for (auto& link : halo_.links)
    for (auto& s : link.recv_slot) s = new_slot[s];
  for (auto& s : halo_.self_dst) s = new_slot[s];
}

}  // namespace kerf
