#pragma once
// HDF5 checkpoints with parallel I/O (one shared file, each rank writes its slice).
// Everything needed to continue bit-identically: the kCheckpoint particle fields, pair
// and surface contact history, step, time and list-build time. Readable on any rank
// count and by h5py (layout in doc/output.md). Written to "<file>.tmp" and renamed when
// complete, so a run killed mid-write never corrupts the last good checkpoint.
#include <array>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "kerf/parallel/comm.hpp"
#include "kerf/particles/history_records.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

/// A tool's wear counts (kerf/geometry/mesh_wear.hpp) as two int64 words per triangle,
/// high then low bits: the exact fixed-point values, so a restart continues bit-exactly.
struct ToolWearWords {
  std::int64_t surface = 0;
  std::vector<std::int64_t> words;  ///< 2 per triangle
};

struct CheckpointMeta {
  std::int64_t step = 0;
  double time = 0.0;
  double dt = 0.0;
  double list_time = 0.0;  ///< time of the last list build (tool poses of the lists)
  std::int64_t next_gid = 0;
  std::int64_t removed = 0;        ///< particles that left the domain so far
  std::int64_t crushed = 0;        ///< grains crushed so far (attribute absent before 2026-12-24: 0)
  double crushed_volume = 0.0;     ///< their solid volume [m^3]
  std::int64_t rebuilds = 0;       ///< list rebuilds so far (a series.csv column)
  std::int64_t n_particles = 0;    ///< global count (filled by write/read)
  int ranks = 1;                   ///< rank count that wrote it (filled by write)
  int pair_history_stride = 0;     ///< filled by read
  int surface_history_stride = 0;  ///< filled by read
  std::string deck_yaml;           ///< the resolved deck, for reference
  std::string version;
  /// Bonds made at installation, in all and per damage region (absent: -1 and empty).
  std::int64_t bonds_initial = -1;
  std::vector<std::int64_t> region_bonds_initial;
  /// Bonds broken so far, in all and per damage region (absent: -1 and empty; written
  /// since 2026-12-24).
  std::int64_t bonds_broken = -1;
  std::vector<std::int64_t> region_bonds_broken;
  /// Servo walls' state (pose, velocity, pose at the last list build, speed bias: 10 doubles each;
  /// attribute servo_state, absent without servo walls).
  std::vector<double> servo_state;
  /// Work done by each surface so far [J] (series.csv <name>_work; absent: empty).
  std::vector<double> surface_work;
  /// Wear maps of the tools with wear, summed over ranks (dataset /wear/surface_<k>).
  std::vector<ToolWearWords> tool_wear;
};

/// This rank's block of a field on a structured grid of dims cells: cells lo .. lo + n - 1
/// per axis, values i fastest (stored as /grid/<name>, shape dims[2] x dims[1] x dims[0]).
struct GridBlock {
  std::string name;
  std::array<std::int64_t, 3> dims{0, 0, 0}, lo{0, 0, 0}, n{0, 0, 0};
  std::vector<double> values;
  /// Where cell (i, j, k) of the whole grid is in `values`.
  std::size_t offset(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return static_cast<std::size_t>((i - lo[0]) + n[0] * ((j - lo[1]) + n[1] * (k - lo[2])));
  }
};

/// Collective. Writes the owned particles of every rank, `pair_history` records whose
/// first gid this rank owns (so each pair is stored once) and all `surface_history`.
void write_checkpoint(const Comm& comm, const std::filesystem::path& file, CheckpointMeta meta,
                      ParticleStore& particles, const HistoryRecords& pair_history,
                      const HistoryRecords& surface_history, std::span<const GridBlock> grids = {});

/// Collective. Fills block.values for block.lo / block.n from /grid/<block.name>; false if
/// the checkpoint has no such field; throws if its dims differ from block.dims. With
/// block.dims all zero it reads the whole stored field (and sets dims, lo and n).
bool read_grid_block(const Comm& comm, const std::filesystem::path& file, GridBlock& block);

/// Collective. Each rank reads an equal contiguous share of the particles into its owned
/// range (ghosts cleared; mass, inv_mass, inv_inertia left for the caller to derive) and
/// the history records that involve a particle of its share.
CheckpointMeta read_checkpoint(const Comm& comm, const std::filesystem::path& file, ParticleStore& particles,
                               HistoryRecords& pair_history, HistoryRecords& surface_history);

/// Collective over `comm`. Only the attributes (step, time, deck, ...), no particles.
CheckpointMeta read_checkpoint_meta(const Comm& comm, const std::filesystem::path& file);

/// Checkpoints in `dir` are named ckpt_<step, 12 digits>.h5.
std::filesystem::path checkpoint_path(const std::filesystem::path& dir, std::int64_t step);
/// The newest complete checkpoint in dir (highest step), or empty if none.
std::filesystem::path latest_checkpoint(const std::filesystem::path& dir);
/// Deletes all but the newest `keep` complete checkpoints (rank 0 only).
void prune_checkpoints(const std::filesystem::path& dir, int keep);

}  // namespace kerf
