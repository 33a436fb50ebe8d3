// Parallel checkpoint (and parallel VTK) tests, run under mpirun with 1-4 ranks.
//
// Every rank generates the same global particle set and history from the gids alone, and
// owns a different, uneven slice of it (rank 1 owns none), so any rank can check what it
// reads back no matter which rank wrote it.
//
//   mpirun -np 3 test_checkpoint_mpi                          same-run round trips
//   mpirun -np 3 test_checkpoint_mpi --write-for-restart DIR  writes DIR/ckpt_*.h5
//   mpirun -np 2 test_checkpoint_mpi --read-from DIR          reads it on another rank count
#include <gtest/gtest.h>
#include <mpi.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPPolyDataReader.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "kerf/core/log.hpp"
#include "kerf/io/checkpoint.hpp"
#include "kerf/io/vtk_output.hpp"

namespace kerf {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kParticles = 29;
constexpr std::int64_t kStep = 777;
fs::path g_write_dir;  // --write-for-restart
fs::path g_read_dir;   // --read-from

// --- the global data set, a function of the gid ----------------------------------------------

/// Rank 1 owns nothing; the others own blocks of growing size (a different count each).
int owner_of(std::int64_t gid, int ranks) {
  std::vector<int> holders;
  for (int r = 0; r < ranks; ++r)
    if (r != 1) holders.push_back(r);
  const auto weight = [](std::size_t k) { return static_cast<std::int64_t>(k + 1); };
  std::int64_t total_weight = 0;
  for (std::size_t k = 0; k < holders.size(); ++k) total_weight += weight(k);
  std::int64_t end = 0;
  for (std::size_t k = 0; k < holders.size(); ++k) {
    end += weight(k);
    if (gid < end * kParticles / total_weight) return holders[k];
  }
  return holders.back();
}

Vec3 vec_of(std::int64_t gid, double salt) {
  const double g = static_cast<double>(gid);
  return Vec3(g + salt, -g * salt, 1.0 / (g + salt));
}

void set_particle(ParticleStore& p, std::size_t k, std::int64_t gid) {
  p.gid[k] = gid;
  p.material[k] = static_cast<std::int32_t>(gid % 5);
  p.flags[k] = static_cast<std::uint8_t>(gid % 2);
  p.radius[k] = 1e-3 * static_cast<double>(gid + 1);
  p.x[k] = vec_of(gid, 0.1);
  p.v[k] = vec_of(gid, 0.2);
  p.omega[k] = vec_of(gid, 0.3);
  p.f[k] = vec_of(gid, 0.4);
  p.torque[k] = vec_of(gid, 0.5);
  p.x_list_ref[k] = vec_of(gid, 0.6);
  p.fluid_force[k] = vec_of(gid, 0.7);
  p.fluid_drag[k] = 0.8 * static_cast<double>(gid);
}

bool particle_matches(ParticleStore& p, std::size_t k) {
  ParticleStore expected;
  expected.resize(1);
  set_particle(expected, 0, p.gid[k]);
  bool same = true;
  p.for_each_field([&](const FieldInfo& info, auto& column) {
    if (!(info.flags & kCheckpoint)) return;
    expected.for_each_field([&](const FieldInfo& other, auto& reference) {
      if (other.name != info.name) return;
      if constexpr (std::is_same_v<decltype(column), decltype(reference)>)
        same = same && std::memcmp(static_cast<const void*>(&column[k]),
                                   static_cast<const void*>(&reference[0]), sizeof(column[k])) == 0;
    });
  });
  return same;
}

/// Pairs (g, g + 1) for all g, and (g, g + 3) for every third g.
std::vector<std::pair<std::int64_t, std::int64_t>> global_pairs(std::int64_t n) {
  std::vector<std::pair<std::int64_t, std::int64_t>> pairs;
  for (std::int64_t g = 0; g + 1 < n; ++g) {
    pairs.emplace_back(g, g + 1);
    if (g % 3 == 0 && g + 3 < n) pairs.emplace_back(g, g + 3);
  }
  return pairs;
}

std::vector<double> pair_values(std::int64_t a, std::int64_t b) {
  return {static_cast<double>(a) * 0.25, static_cast<double>(b) / 3.0, 1e-310};
}
std::vector<double> surface_values(std::int64_t gid, std::int64_t surface) {
  return {static_cast<double>(gid) + 0.5, static_cast<double>(surface)};
}

/// This rank's part in the writing run: owned particles in descending gid order, ghosts
/// with garbage values, and the history copies a real run would hold (pairs on both of
/// their ranks, surface records on the owner's).
struct RankData {
  ParticleStore particles;
  HistoryRecords pairs;
  HistoryRecords surfaces;
};

RankData make_rank_data(const Comm& comm, std::int64_t n) {
  RankData d;
  d.pairs.stride = 3;
  d.surfaces.stride = 2;
  std::vector<std::int64_t> owned, ghosts;
  for (std::int64_t g = n - 1; g >= 0; --g)
    (owner_of(g, comm.size()) == comm.rank() ? owned : ghosts).push_back(g);
  if (ghosts.size() > 3) ghosts.resize(3);
  d.particles.resize(owned.size() + ghosts.size());
  d.particles.set_n_owned(owned.size());
  for (std::size_t k = 0; k < owned.size(); ++k) set_particle(d.particles, k, owned[k]);
  for (std::size_t k = 0; k < ghosts.size(); ++k) {
    const std::size_t i = owned.size() + k;
    set_particle(d.particles, i, ghosts[k]);
    d.particles.x[i] = Vec3::Constant(-999.0);
  }
  const auto mine = [&](std::int64_t g) { return owner_of(g, comm.size()) == comm.rank(); };
  for (const auto& [a, b] : global_pairs(n))
    if (mine(a) || mine(b)) d.pairs.add(a, b, pair_values(a, b).data());
  for (const std::int64_t g : owned) d.surfaces.add(g, g % 2, surface_values(g, g % 2).data());
  return d;
}

CheckpointMeta make_meta() {
  CheckpointMeta meta;
  meta.step = kStep;
  meta.time = 0.125;
  meta.dt = 1e-6;
  meta.next_gid = kParticles;
  meta.deck_yaml = "case: mpi_test\n";
  meta.version = "test";
  return meta;
}

// --- checks ----------------------------------------------------------------------------------

bool all_ranks(const Comm& comm, bool ok) { return !comm.any(!ok); }

std::vector<std::int64_t> gather_gids(const Comm& comm, const ParticleStore& p) {
  std::vector<std::byte> bytes(p.n_owned() * sizeof(std::int64_t));
  if (!bytes.empty()) std::memcpy(bytes.data(), p.gid.data(), bytes.size());
  const std::vector<std::byte> all = comm.all_gather(bytes);
  std::vector<std::int64_t> gids(all.size() / sizeof(std::int64_t));
  if (!gids.empty()) std::memcpy(gids.data(), all.data(), all.size());
  return gids;
}

/// Reads `file` on this run's ranks and checks everything against the generator.
void read_and_check(const Comm& comm, const fs::path& file, std::int64_t n, int writer_ranks) {
  ParticleStore p;
  HistoryRecords pairs, surfaces;
  pairs.stride = 3;
  surfaces.stride = 2;
  const CheckpointMeta meta = read_checkpoint(comm, file, p, pairs, surfaces);
  EXPECT_EQ(meta.n_particles, n);
  EXPECT_EQ(meta.ranks, writer_ranks);
  EXPECT_EQ(meta.step, kStep);
  EXPECT_EQ(meta.deck_yaml, "case: mpi_test\n");

  // Equal contiguous shares.
  const std::int64_t r = comm.rank(), m = comm.size();
  EXPECT_EQ(static_cast<std::int64_t>(p.n_owned()), (r + 1) * n / m - r * n / m);
  EXPECT_EQ(p.size(), p.n_owned());
  // Every gid exactly once over all ranks, with its own values.
  std::vector<std::int64_t> gids = gather_gids(comm, p);
  std::sort(gids.begin(), gids.end());
  std::vector<std::int64_t> expected(static_cast<std::size_t>(n));
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(gids, expected);
  bool values_ok = true;
  for (std::size_t k = 0; k < p.n_owned(); ++k) values_ok = values_ok && particle_matches(p, k);
  EXPECT_TRUE(values_ok);

  // Exactly the records that involve a particle of this share, each once.
  const std::set<std::int64_t> share(p.gid.begin(), p.gid.end());
  std::set<std::pair<std::int64_t, std::int64_t>> want, got;
  for (const auto& key : global_pairs(n))
    if (share.count(key.first) || share.count(key.second)) want.insert(key);
  bool history_ok = pairs.size() == want.size();
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto [a, b] = pairs.keys[k];
    got.insert(pairs.keys[k]);
    const auto v = pair_values(a, b);
    history_ok = history_ok && std::equal(v.begin(), v.end(), pairs.value(k).begin());
  }
  EXPECT_TRUE(history_ok);
  EXPECT_EQ(got, want);
  bool surfaces_ok = surfaces.size() == share.size();
  for (std::size_t k = 0; k < surfaces.size(); ++k) {
    const auto [g, s] = surfaces.keys[k];
    const auto v = surface_values(g, s);
    surfaces_ok = surfaces_ok && share.count(g) && s == g % 2 &&
                  std::equal(v.begin(), v.end(), surfaces.value(k).begin());
  }
  EXPECT_TRUE(surfaces_ok);
}

class CheckpointMpi : public ::testing::Test {
 protected:
  void SetUp() override {
    comm_ = Comm(MPI_COMM_WORLD);
    // One folder for all ranks: rank 0 names it.
    std::vector<char> name;
    if (comm_.root()) {
      const std::string text =
          (fs::temp_directory_path() / ("kerf_test_ckpt_mpi_" + std::to_string(::getpid()))).string();
      name.assign(text.begin(), text.end());
    }
    comm_.broadcast(name);
    dir_ = std::string(name.begin(), name.end());
    if (comm_.root()) fs::create_directories(dir_);
    comm_.barrier();
  }
  void TearDown() override {
    comm_.barrier();
    if (comm_.root()) fs::remove_all(dir_);
  }
  Comm comm_;
  fs::path dir_;
};

TEST_F(CheckpointMpi, RoundTripOnTheSameRanks) {
  RankData d = make_rank_data(comm_, kParticles);
  const fs::path file = checkpoint_path(dir_, kStep);
  write_checkpoint(comm_, file, make_meta(), d.particles, d.pairs, d.surfaces);
  EXPECT_TRUE(all_ranks(comm_, fs::exists(file) && !fs::exists(file.string() + ".tmp")));
  read_and_check(comm_, file, kParticles, comm_.size());
}

TEST_F(CheckpointMpi, RoundTripWithoutParticles) {
  RankData d = make_rank_data(comm_, 0);
  const fs::path file = checkpoint_path(dir_, kStep);
  write_checkpoint(comm_, file, make_meta(), d.particles, d.pairs, d.surfaces);
  read_and_check(comm_, file, 0, comm_.size());
}

TEST_F(CheckpointMpi, ParallelVtkListsEveryPieceIncludingEmptyOnes) {
  RankData d = make_rank_data(comm_, kParticles);
  VtkOutput out(comm_, dir_ / "vtk", -1);
  out.write_particles(5, 0.5, d.particles);
  comm_.barrier();
  if (!comm_.root()) return;
  vtkNew<vtkXMLPPolyDataReader> reader;
  reader->SetFileName((dir_ / "vtk" / "particles_000000000005.pvtp").c_str());
  reader->Update();
  EXPECT_EQ(reader->GetNumberOfPieces(), comm_.size());
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), kParticles);
  EXPECT_NE(reader->GetOutput()->GetPointData()->GetArray("gid"), nullptr);
}

TEST(CheckpointOtherRankCount, WriteForRestart) {
  if (g_write_dir.empty()) GTEST_SKIP() << "needs --write-for-restart DIR";
  const Comm comm(MPI_COMM_WORLD);
  if (comm.root()) fs::create_directories(g_write_dir);
  RankData d = make_rank_data(comm, kParticles);
  write_checkpoint(comm, checkpoint_path(g_write_dir, kStep), make_meta(), d.particles, d.pairs, d.surfaces);
}

TEST(CheckpointOtherRankCount, ReadWrittenByAnotherRun) {
  if (g_read_dir.empty()) GTEST_SKIP() << "needs --read-from DIR";
  const Comm comm(MPI_COMM_WORLD);
  const fs::path file = latest_checkpoint(g_read_dir);
  ASSERT_FALSE(file.empty()) << "no checkpoint in " << g_read_dir;
  ParticleStore probe;
  HistoryRecords pairs, surfaces;
  pairs.stride = 3;
  surfaces.stride = 2;
  const int writer_ranks = read_checkpoint(comm, file, probe, pairs, surfaces).ranks;
  read_and_check(comm, file, kParticles, writer_ranks);
}

/// Takes "--write-for-restart DIR" and "--read-from DIR" (left over by gtest).
void parse_arguments(int argc, char** argv) {
  for (int k = 1; k + 1 < argc; ++k) {
    const std::string arg = argv[k];
    if (arg == "--write-for-restart") g_write_dir = argv[k + 1];
    if (arg == "--read-from") g_read_dir = argv[k + 1];
  }
}

}  // namespace
}  // namespace kerf

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  kerf::log::set_rank(rank);
  // Full reports from rank 0; the other ranks print only their failures (set before
  // InitGoogleTest, which picks the result printer).
  if (rank != 0) GTEST_FLAG_SET(brief, true);
  ::testing::InitGoogleTest(&argc, argv);
  kerf::parse_arguments(argc, argv);
  int failed = RUN_ALL_TESTS();
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return failed;
}
