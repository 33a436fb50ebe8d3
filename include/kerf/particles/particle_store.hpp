#pragma once
// Structure-of-arrays particle store: owned particles in [0, n_owned), ghost copies of
// other ranks' (or periodic images of own) particles in [n_owned, size()).
//
// Every per-particle array is declared once in for_each_field() with flags that say when
// it travels: in the per-step ghost update, when ghosts are (re)built, when a particle
// migrates to another rank, in checkpoints and in visual output. Pack/unpack code in
// `parallel` and `io` is generic over that table, so adding a field is one line.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "kerf/core/vec3.hpp"

namespace kerf {

enum FieldFlag : unsigned {
  kGhostUpdate = 1u << 0,  ///< copied owner -> ghost every step
  kGhostBuild = 1u << 1,   ///< copied when a ghost is created
  kMigrate = 1u << 2,      ///< carried when the owner rank changes
  kCheckpoint = 1u << 3,   ///< written to / read from HDF5 checkpoints
  kOutput = 1u << 4,       ///< written to VTK
  kOptional = 1u << 5,     ///< a checkpoint without it reads it as zero (fields added later)
};

struct FieldInfo {
  std::string_view name;
  unsigned flags;
};

/// Bits of ParticleStore::flags.
enum ParticleFlag : std::uint8_t {
  kFlagNone = 0,
  kFlagFixed = 1u << 0,     ///< not integrated (held in place)
  kFlagNoRotate = 1u << 1,  ///< translates but never spins (a sliding block)
  kFlagClump = 1u << 2,     ///< member of a rigid clump: moved with its body, not alone
  kFlagCrushed = 1u << 3,   ///< crushed (grain_crushing.hpp): leaves the run at the next list build
};

class ParticleStore {
 public:
  // --- fields (all of length size()) ---
  std::vector<std::int64_t> gid;       ///< global id, unique over ranks, never reused
  std::vector<std::int32_t> material;  ///< index into the material table
  std::vector<std::uint8_t> flags;     ///< ParticleFlag bits
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inv_mass;
  std::vector<double> inv_inertia;  ///< 1 / (2/5 m r^2) for a solid sphere
  std::vector<Vec3> x;              ///< position; with `image` gives the local-frame position
  std::vector<Vec3> v;
  std::vector<Vec3> omega;
  std::vector<Vec3> f;
  std::vector<Vec3> torque;
  /// Position when the lists were last built. Bins, ghosts and lists are a function of
  /// x_list_ref alone, so a restart rebuilds exactly the lists the original run had.
  std::vector<Vec3> x_list_ref;
  /// Periodic image of this copy in box lengths: the copy sits at x + image * L in the
  /// frame of this rank. Pair separations use raw x and integer image differences so
  /// that every rank forms them with the same floating-point operations.
  std::vector<Int3> image;
  /// Pore-water force held between coupling steps: each step adds
  /// fluid_force - fluid_drag * v (the drag acts on the current velocity).
  std::vector<Vec3> fluid_force;
  std::vector<double> fluid_drag;           ///< drag coefficient c [kg/s]
  std::vector<std::int32_t> bonds_initial;  ///< bonds made with this particle at installation
  std::vector<std::int32_t> bonds;          ///< intact bonds now (filled for output)

  // --- rigid clumps: present only after enable_clumps() (particles/clump_motion.hpp) ---
  // Every member carries its body's state, so a clump migrates, checkpoints and restarts
  // through the field table like a sphere; all members of a body sit on one rank because
  // they are binned by the body's centre.
  std::vector<std::int64_t> body;  ///< clump id of a member, -1 for a free sphere
  std::vector<Vec3> body_offset;   ///< member centre in the clump's principal frame
  std::vector<Vec3> body_x;        ///< the clump's centre of mass
  std::vector<Vec4> body_q;        ///< the clump's orientation (w, x, y, z), body -> world
  std::vector<Vec3> body_v;        ///< the clump's centre-of-mass velocity
  std::vector<double> body_mass;
  std::vector<Vec3> body_inertia;  ///< principal moments of inertia
  std::vector<Vec3> body_x_ref;    ///< body_x when the lists were built (the bin point)

  template <class Visitor>
  void for_each_field(Visitor&& visit) {
    visit(FieldInfo{"gid", kGhostBuild | kMigrate | kCheckpoint | kOutput}, gid);
    visit(FieldInfo{"material", kGhostBuild | kMigrate | kCheckpoint | kOutput}, material);
    visit(FieldInfo{"flags", kGhostBuild | kMigrate | kCheckpoint}, flags);
    visit(FieldInfo{"radius", kGhostBuild | kMigrate | kCheckpoint | kOutput}, radius);
    visit(FieldInfo{"mass", kGhostBuild | kMigrate}, mass);
    visit(FieldInfo{"inv_mass", kMigrate}, inv_mass);
    visit(FieldInfo{"inv_inertia", kMigrate}, inv_inertia);
    visit(FieldInfo{"x", kGhostUpdate | kGhostBuild | kMigrate | kCheckpoint | kOutput}, x);
    visit(FieldInfo{"v", kGhostUpdate | kGhostBuild | kMigrate | kCheckpoint | kOutput}, v);
    visit(FieldInfo{"omega", kGhostUpdate | kGhostBuild | kMigrate | kCheckpoint | kOutput}, omega);
    visit(FieldInfo{"f", kMigrate | kCheckpoint | kOutput}, f);
    visit(FieldInfo{"torque", kMigrate | kCheckpoint}, torque);
    visit(FieldInfo{"x_list_ref", kGhostBuild | kMigrate | kCheckpoint}, x_list_ref);
    visit(FieldInfo{"image", kGhostBuild}, image);
    visit(FieldInfo{"fluid_force", kMigrate | kCheckpoint | kOptional | kOutput}, fluid_force);
    visit(FieldInfo{"fluid_drag", kMigrate | kCheckpoint | kOptional}, fluid_drag);
    visit(FieldInfo{"bonds_initial", kMigrate | kCheckpoint | kOptional | kOutput}, bonds_initial);
    visit(FieldInfo{"bonds", kOutput}, bonds);
    if (!clumps_) return;
    visit(FieldInfo{"body", kGhostBuild | kMigrate | kCheckpoint | kOutput}, body);
    visit(FieldInfo{"body_offset", kMigrate | kCheckpoint}, body_offset);
    visit(FieldInfo{"body_x", kMigrate | kCheckpoint}, body_x);
    visit(FieldInfo{"body_q", kMigrate | kCheckpoint}, body_q);
    visit(FieldInfo{"body_v", kMigrate | kCheckpoint}, body_v);
    visit(FieldInfo{"body_mass", kMigrate | kCheckpoint}, body_mass);
    visit(FieldInfo{"body_inertia", kMigrate | kCheckpoint}, body_inertia);
    visit(FieldInfo{"body_x_ref", kMigrate | kCheckpoint}, body_x_ref);
  }

  /// Adds the clump fields (a free sphere gets body -1). Call before reading a
  /// checkpoint of a run with clumps.
  void enable_clumps();
  bool has_clumps() const { return clumps_; }
  bool is_member(std::size_t i) const { return (flags[i] & kFlagClump) != 0; }
  /// Where a particle is binned for ownership and ghosts: a clump member by its body's
  /// centre, so the members of a body stay together.
  const Vec3& bin_point(std::size_t i) const { return is_member(i) ? body_x_ref[i] : x_list_ref[i]; }
  /// Takes the current positions as the list reference of owned particle i.
  void set_list_reference(std::size_t i) {
    x_list_ref[i] = x[i];
    if (clumps_) body_x_ref[i] = body_x[i];
  }

  std::size_t size() const { return gid.size(); }
  std::size_t n_owned() const { return n_owned_; }
  std::size_t n_ghost() const { return size() - n_owned_; }

  /// Resize every field; new entries are value-initialised.
  void resize(std::size_t n);
  void reserve(std::size_t n);
  /// Drop all ghosts (keeps owned particles).
  void clear_ghosts() { resize(n_owned_); }
  /// Declare the first n entries owned (call after appending owned particles).
  void set_n_owned(std::size_t n) { n_owned_ = n; }

  /// Append one owned particle (before any ghosts exist). Returns its index.
  std::size_t add_owned(std::int64_t gid, std::int32_t material, double radius, double mass, const Vec3& x,
                        const Vec3& v = Vec3::Zero(), const Vec3& omega = Vec3::Zero());

  /// Keep the owned particles whose keep[i] is true, in order; ghosts are dropped.
  void compact_owned(std::span<const std::uint8_t> keep);
  /// Reorder the owned range: new index k holds old index order[k]. Ghosts are dropped.
  void permute_owned(std::span<const std::size_t> order);
  /// Copy entry `from` onto entry `to` for every field.
  void copy_entry(std::size_t from, std::size_t to);

  /// Heap bytes held by the fields (memory-per-particle reports).
  std::size_t bytes_allocated() const;

 private:
  std::size_t n_owned_ = 0;
  bool clumps_ = false;
};

/// Separation x_i - x_j of two local particles in this rank's frame: raw positions plus
/// the integer image difference times the box lengths (`periodic`: any axis is), the same
/// operations on every rank that holds the pair.
inline Vec3 pair_separation(const ParticleStore& p, std::size_t i, std::size_t j, const Vec3& box_length,
                            bool periodic) {
  Vec3 d = p.x[i] - p.x[j];
  if (periodic && p.image[i] != p.image[j])
    for (int a = 0; a < 3; ++a) d[a] += static_cast<double>(p.image[i][a] - p.image[j][a]) * box_length[a];
  return d;
}

/// Mass and rotational inertia of a solid sphere.
double sphere_mass(double density, double radius);
double sphere_inertia(double mass, double radius);

}  // namespace kerf
