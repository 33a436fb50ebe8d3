#include "kerf/io/checkpoint.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>

#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"

namespace kerf {
namespace {

namespace fs = std::filesystem;

// Bumped whenever the layout in doc/output.md changes incompatibly.
constexpr const char* kFormatName = "kerf-checkpoint";
constexpr std::int64_t kFormatVersion = 1;
// History is read in blocks of this many records so that no rank ever holds the whole
// table of a large run, only the records of its share.
constexpr hsize_t kHistoryBlockRows = hsize_t{1} << 20;
constexpr const char* kPairGroup = "/history/pairs";
constexpr const char* kSurfaceGroup = "/history/surfaces";

// --- RAII for HDF5 identifiers -------------------------------------------------------------

/// Owns one HDF5 identifier and closes it with the function of its kind.
class H5Id {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Id(hid_t id, Closer close) : id_(id), close_(close) {}
  H5Id(H5Id&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  H5Id& operator=(H5Id&&) = delete;
  H5Id(const H5Id&) = delete;
  H5Id& operator=(const H5Id&) = delete;
  ~H5Id() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }

 private:
  hid_t id_;
  Closer close_;
};

/// An open checkpoint file plus what every access to it needs: the collective transfer
/// list and the file name for error messages.
struct H5File {
  H5Id file;
  H5Id dxpl;
  std::string name;

  [[noreturn]] void fail(const std::string& what) const { throw Error("checkpoint " + name + ": " + what); }
  H5Id checked(hid_t id, H5Id::Closer close, const std::string& what) const {
    if (id < 0) fail("cannot " + what);
    return H5Id(id, close);
  }
  void check(herr_t status, const std::string& what) const {
    if (status < 0) fail("cannot " + what);
  }
};

H5Id access_list(const Comm& comm, const std::string& name) {
  H5Id fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (fapl.get() < 0 || H5Pset_fapl_mpio(fapl.get(), comm.raw(), MPI_INFO_NULL) < 0)
    throw Error("checkpoint " + name + ": cannot set up MPI-IO file access");
  // Collective metadata: one rank reads/writes metadata and broadcasts it, instead of
  // every rank hitting the file system for each attribute and dataset header.
  H5Pset_all_coll_metadata_ops(fapl.get(), true);
  H5Pset_coll_metadata_write(fapl.get(), true);
  return fapl;
}

H5Id collective_transfer(const std::string& name) {
  H5Id dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  if (dxpl.get() < 0 || H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE) < 0)
    throw Error("checkpoint " + name + ": cannot set up collective transfers");
  return dxpl;
}

H5File create_file(const Comm& comm, const fs::path& path) {
  const std::string name = path.string();
  H5Id fapl = access_list(comm, name);
  H5Id file(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
  if (file.get() < 0) throw Error("checkpoint " + name + ": cannot create the file");
  return H5File{std::move(file), collective_transfer(name), name};
}

H5File open_file(const Comm& comm, const fs::path& path) {
  const std::string name = path.string();
  if (!fs::is_regular_file(path)) throw Error("checkpoint " + name + ": no such file");
  H5Id fapl = access_list(comm, name);
  H5Id file(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
  if (file.get() < 0) throw Error("checkpoint " + name + ": cannot open as HDF5");
  return H5File{std::move(file), collective_transfer(name), name};
}

// --- element types ---------------------------------------------------------------------------

// Memory types are native; file types are fixed little-endian so that a file moves between
// machines unchanged and h5py sees the same dtype everywhere.
template <class S>
struct H5Scalar;
template <>
struct H5Scalar<double> {
  static hid_t mem() { return H5T_NATIVE_DOUBLE; }
  static hid_t file() { return H5T_IEEE_F64LE; }
};
template <>
struct H5Scalar<std::int64_t> {
  static hid_t mem() { return H5T_NATIVE_INT64; }
  static hid_t file() { return H5T_STD_I64LE; }
};
template <>
struct H5Scalar<std::int32_t> {
  static hid_t mem() { return H5T_NATIVE_INT32; }
  static hid_t file() { return H5T_STD_I32LE; }
};
template <>
struct H5Scalar<std::uint8_t> {
  static hid_t mem() { return H5T_NATIVE_UINT8; }
  static hid_t file() { return H5T_STD_U8LE; }
};

/// How a particle field maps to a table: scalars are 1-D (N), small vectors N x width.
template <class T>
struct FieldColumns {
  using Scalar = T;
  static constexpr hsize_t kWidth = 1;
  static constexpr bool kMatrix = false;
};
template <>
struct FieldColumns<Vec3> {
  using Scalar = double;
  static constexpr hsize_t kWidth = 3;
  static constexpr bool kMatrix = true;
};
template <>
struct FieldColumns<Int3> {
  using Scalar = std::int32_t;
  static constexpr hsize_t kWidth = 3;
  static constexpr bool kMatrix = true;
};
template <>
struct FieldColumns<Vec4> {
  using Scalar = double;
  static constexpr hsize_t kWidth = 4;
  static constexpr bool kMatrix = true;
};
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
static_assert(sizeof(Vec4) == 4 * sizeof(double), "Vec4 must be four packed doubles");
static_assert(sizeof(Int3) == 3 * sizeof(std::int32_t), "Int3 must be three packed int32");

// --- tables ----------------------------------------------------------------------------------

/// This rank's rows of a table that all ranks write or read together.
struct Rows {
  hsize_t offset = 0;
  hsize_t count = 0;
  hsize_t total = 0;
};

/// Rows of every rank concatenated in rank order.
Rows rank_order_rows(const Comm& comm, std::size_t local) {
  std::vector<std::int64_t> counts(static_cast<std::size_t>(comm.size()), 0);
  counts[static_cast<std::size_t>(comm.rank())] = static_cast<std::int64_t>(local);
  comm.sum_in_place(counts);
  Rows rows;
  rows.count = local;
  for (int r = 0; r < comm.size(); ++r) {
    const auto n = static_cast<hsize_t>(counts[static_cast<std::size_t>(r)]);
    if (r < comm.rank()) rows.offset += n;
    rows.total += n;
  }
  return rows;
}

struct Shape {
  int rank = 0;
  hsize_t rows = 0;
  hsize_t width = 1;
};

/// Selects this rank's rows of `space`; a rank without rows selects nothing, so it still
/// takes part in the collective transfer.
void select_rows(const H5File& f, hid_t space, const Rows& rows, const Shape& shape) {
  if (rows.count == 0 || shape.width == 0) {
    f.check(H5Sselect_none(space), "select an empty slab");
    return;
  }
  const std::array<hsize_t, 2> start{rows.offset, 0};
  const std::array<hsize_t, 2> count{rows.count, shape.width};
  f.check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
          "select rows");
}

H5Id memory_space(const H5File& f, const Rows& rows, const Shape& shape) {
  const std::array<hsize_t, 2> dims{rows.count, shape.width};
  H5Id space =
      f.checked(H5Screate_simple(shape.rank, dims.data(), nullptr), H5Sclose, "create a memory space");
  if (rows.count == 0 || shape.width == 0) f.check(H5Sselect_none(space.get()), "select none");
  return space;
}

/// Collective: creates dataset `path` of rows.total x width and writes this rank's rows.
template <class S>
void write_table(const H5File& f, const std::string& path, const void* data, const Rows& rows,
                 const Shape& shape) {
  const std::array<hsize_t, 2> dims{rows.total, shape.width};
  H5Id file_space =
      f.checked(H5Screate_simple(shape.rank, dims.data(), nullptr), H5Sclose, "create the space of " + path);
  // Fill values would be written and then overwritten by the data: skip them.
  H5Id dcpl = f.checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create a dataset list");
  f.check(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), "disable fill values");
  H5Id dset = f.checked(H5Dcreate2(f.file.get(), path.c_str(), H5Scalar<S>::file(), file_space.get(),
                                   H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                        H5Dclose, "create dataset " + path);
  // An empty table has no storage to write to; every rank sees the same total, so all
  // skip the collective call together.
  if (rows.total == 0 || shape.width == 0) return;
  select_rows(f, file_space.get(), rows, shape);
  H5Id mem_space = memory_space(f, rows, shape);
  const S dummy{};  // HDF5 wants a valid pointer even for an empty selection
  f.check(H5Dwrite(dset.get(), H5Scalar<S>::mem(), mem_space.get(), file_space.get(), f.dxpl.get(),
                   data != nullptr ? data : &dummy),
          "write dataset " + path);
}

H5Id open_dataset(const H5File& f, const std::string& path) {
  // H5Lexists needs every parent to exist, so walk the path one link at a time.
  for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
    const std::string prefix = path.substr(0, slash);
    if (H5Lexists(f.file.get(), prefix.c_str(), H5P_DEFAULT) <= 0) f.fail("missing dataset " + path);
    if (slash == std::string::npos) break;
  }
  return f.checked(H5Dopen2(f.file.get(), path.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + path);
}

Shape dataset_shape(const H5File& f, hid_t dset, const std::string& path) {
  H5Id space = f.checked(H5Dget_space(dset), H5Sclose, "get the space of " + path);
  Shape shape;
  shape.rank = H5Sget_simple_extent_ndims(space.get());
  if (shape.rank < 1 || shape.rank > 2) f.fail(path + " is not a table");
  std::array<hsize_t, 2> dims{0, 1};
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  shape.rows = dims[0];
  shape.width = dims[1];
  return shape;
}

/// Collective: reads rows [rows.offset, rows.offset + rows.count) of `path` after checking
/// that it has `expected_rows` rows and the given rank and width.
template <class S>
void read_table(const H5File& f, const std::string& path, void* out, const Rows& rows,
                const Shape& expected) {
  H5Id dset = open_dataset(f, path);
  const Shape shape = dataset_shape(f, dset.get(), path);
  if (shape.rank != expected.rank || shape.width != expected.width || shape.rows != rows.total)
    f.fail(path + " has shape " + std::to_string(shape.rows) + " x " + std::to_string(shape.width) +
           ", expected " + std::to_string(rows.total) + " x " + std::to_string(expected.width));
  if (rows.total == 0 || shape.width == 0) return;  // nothing stored, as in write_table
  H5Id file_space = f.checked(H5Dget_space(dset.get()), H5Sclose, "get the space of " + path);
  select_rows(f, file_space.get(), rows, shape);
  H5Id mem_space = memory_space(f, rows, shape);
  S dummy{};
  f.check(H5Dread(dset.get(), H5Scalar<S>::mem(), mem_space.get(), file_space.get(), f.dxpl.get(),
                  out != nullptr ? out : &dummy),
          "read dataset " + path);
}

hsize_t table_rows(const H5File& f, const std::string& path) {
  H5Id dset = open_dataset(f, path);
  return dataset_shape(f, dset.get(), path).rows;
}

void create_group(const H5File& f, const std::string& path) {
  f.checked(H5Gcreate2(f.file.get(), path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
            "create group " + path);
}

// --- attributes ------------------------------------------------------------------------------

template <class S>
void write_attribute(const H5File& f, const char* name, S value) {
  H5Id space = f.checked(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar space");
  H5Id attr =
      f.checked(H5Acreate2(f.file.get(), name, H5Scalar<S>::file(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, std::string("create attribute ") + name);
  f.check(H5Awrite(attr.get(), H5Scalar<S>::mem(), &value), std::string("write attribute ") + name);
}

/// Variable-length UTF-8, so that h5py returns a plain str and the deck has no size limit.
H5Id string_type(const H5File& f) {
  H5Id type = f.checked(H5Tcopy(H5T_C_S1), H5Tclose, "copy the string type");
  f.check(H5Tset_size(type.get(), H5T_VARIABLE), "make a variable-length string type");
  f.check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set the string character set");
  return type;
}

void write_attribute(const H5File& f, const char* name, const std::string& value) {
  H5Id type = string_type(f);
  H5Id space = f.checked(H5Screate(H5S_SCALAR), H5Sclose, "create a scalar space");
  H5Id attr = f.checked(H5Acreate2(f.file.get(), name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                        H5Aclose, std::string("create attribute ") + name);
  const char* text = value.c_str();
  f.check(H5Awrite(attr.get(), type.get(), &text), std::string("write attribute ") + name);
}

/// A 1-D array of doubles (small per-run state such as the servo walls').
void write_attribute(const H5File& f, const char* name, const std::vector<double>& values) {
  const hsize_t n = values.size();
  H5Id space = f.checked(H5Screate_simple(1, &n, nullptr), H5Sclose, "create an array space");
  H5Id attr = f.checked(
      H5Acreate2(f.file.get(), name, H5Scalar<double>::file(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose, std::string("create attribute ") + name);
  f.check(H5Awrite(attr.get(), H5Scalar<double>::mem(), values.data()),
          std::string("write attribute ") + name);
}

H5Id open_attribute(const H5File& f, const char* name) {
  if (H5Aexists(f.file.get(), name) <= 0) f.fail(std::string("missing attribute ") + name);
  return f.checked(H5Aopen(f.file.get(), name, H5P_DEFAULT), H5Aclose, std::string("open attribute ") + name);
}

template <class S>
S read_attribute(const H5File& f, const char* name) {
  H5Id attr = open_attribute(f, name);
  S value{};
  f.check(H5Aread(attr.get(), H5Scalar<S>::mem(), &value), std::string("read attribute ") + name);
  return value;
}

std::vector<double> read_double_array_attribute(const H5File& f, const char* name) {
  H5Id attr = open_attribute(f, name);
  H5Id space = f.checked(H5Aget_space(attr.get()), H5Sclose, std::string("get the space of ") + name);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) f.fail(std::string("cannot size attribute ") + name);
  std::vector<double> values(static_cast<std::size_t>(n));
  if (n > 0)
    f.check(H5Aread(attr.get(), H5Scalar<double>::mem(), values.data()),
            std::string("read attribute ") + name);
  return values;
}

/// Accepts fixed-length strings too, as written by other tools that edit a checkpoint.
std::string read_string_attribute(const H5File& f, const char* name) {
  H5Id attr = open_attribute(f, name);
  H5Id stored = f.checked(H5Aget_type(attr.get()), H5Tclose, "get an attribute type");
  if (H5Tget_class(stored.get()) != H5T_STRING) f.fail(std::string(name) + " is not a string");
  if (H5Tis_variable_str(stored.get()) > 0) {
    H5Id type = string_type(f);
    char* text = nullptr;
    f.check(H5Aread(attr.get(), type.get(), &text), std::string("read attribute ") + name);
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  std::string value(H5Tget_size(stored.get()), '\0');
  f.check(H5Aread(attr.get(), stored.get(), value.data()), std::string("read attribute ") + name);
  return value.substr(0, value.find('\0'));
}

/// A bond count `name` and its damage regions' `name_region_<k>` (total < 0: none written).
void write_region_counts(const H5File& f, const std::string& name, std::int64_t total,
                         const std::vector<std::int64_t>& regions) {
  if (total < 0) return;
  write_attribute(f, name.c_str(), total);
  for (std::size_t k = 0; k < regions.size(); ++k)
    write_attribute(f, (name + "_region_" + std::to_string(k)).c_str(), regions[k]);
}

/// The counts write_region_counts wrote (absent: total stays -1, regions empty).
void read_region_counts(const H5File& f, const std::string& name, std::int64_t& total,
                        std::vector<std::int64_t>& regions) {
  if (H5Aexists(f.file.get(), name.c_str()) <= 0) return;
  total = read_attribute<std::int64_t>(f, name.c_str());
  for (std::size_t k = 0;; ++k) {
    const std::string region = name + "_region_" + std::to_string(k);
    if (H5Aexists(f.file.get(), region.c_str()) <= 0) break;
    regions.push_back(read_attribute<std::int64_t>(f, region.c_str()));
  }
}

// --- meta ------------------------------------------------------------------------------------

/// HDF5 needs identical attribute values on every rank, so rank 0's meta is the one written
/// (the deck text, for one, may only have been read there).
void broadcast_meta(const Comm& comm, CheckpointMeta& meta) {
  std::vector<std::int64_t> ints{meta.step, meta.next_gid, meta.removed, meta.rebuilds, meta.crushed};
  std::vector<double> reals{meta.time, meta.dt, meta.list_time, meta.crushed_volume};
  std::vector<char> deck(meta.deck_yaml.begin(), meta.deck_yaml.end());
  std::vector<char> version(meta.version.begin(), meta.version.end());
  comm.broadcast(ints);
  comm.broadcast(reals);
  comm.broadcast(deck);
  comm.broadcast(version);
  comm.broadcast(meta.servo_state);
  meta.step = ints[0];
  meta.next_gid = ints[1];
  meta.removed = ints[2];
  meta.rebuilds = ints[3];
  meta.crushed = ints[4];
  meta.time = reals[0];
  meta.dt = reals[1];
  meta.list_time = reals[2];
  meta.crushed_volume = reals[3];
  meta.deck_yaml.assign(deck.begin(), deck.end());
  meta.version.assign(version.begin(), version.end());
}

void write_meta(const H5File& f, const CheckpointMeta& meta, int pair_stride, int surface_stride) {
  write_attribute(f, "format", std::string(kFormatName));
  write_attribute(f, "format_version", kFormatVersion);
  write_attribute(f, "step", meta.step);
  write_attribute(f, "time", meta.time);
  write_attribute(f, "dt", meta.dt);
  write_attribute(f, "list_time", meta.list_time);
  write_attribute(f, "next_gid", meta.next_gid);
  write_attribute(f, "removed", meta.removed);
  write_attribute(f, "rebuilds", meta.rebuilds);
  write_attribute(f, "crushed", meta.crushed);
  write_attribute(f, "crushed_volume", meta.crushed_volume);
  write_attribute(f, "n_particles", meta.n_particles);
  write_attribute(f, "ranks", std::int32_t{meta.ranks});
  write_attribute(f, "deck_yaml", meta.deck_yaml);
  write_attribute(f, "version", meta.version);
  write_attribute(f, "pair_history_stride", std::int32_t{pair_stride});
  write_attribute(f, "surface_history_stride", std::int32_t{surface_stride});
  write_region_counts(f, "bonds_initial", meta.bonds_initial, meta.region_bonds_initial);
  write_region_counts(f, "bonds_broken", meta.bonds_broken, meta.region_bonds_broken);
  if (!meta.servo_state.empty()) write_attribute(f, "servo_state", meta.servo_state);
  for (std::size_t k = 0; k < meta.surface_work.size(); ++k)
    write_attribute(f, ("surface_work_" + std::to_string(k)).c_str(), meta.surface_work[k]);
}

CheckpointMeta read_meta(const H5File& f) {
  if (H5Aexists(f.file.get(), "format") <= 0 || read_string_attribute(f, "format") != kFormatName)
    f.fail("not a kerf checkpoint (no format attribute \"" + std::string(kFormatName) + "\")");
  const auto format_version = read_attribute<std::int64_t>(f, "format_version");
  if (format_version != kFormatVersion)
    f.fail("format version " + std::to_string(format_version) + ", this build reads " +
           std::to_string(kFormatVersion));
  CheckpointMeta meta;
  meta.step = read_attribute<std::int64_t>(f, "step");
  meta.time = read_attribute<double>(f, "time");
  meta.dt = read_attribute<double>(f, "dt");
  meta.list_time = read_attribute<double>(f, "list_time");
  meta.next_gid = read_attribute<std::int64_t>(f, "next_gid");
  meta.removed = read_attribute<std::int64_t>(f, "removed");
  meta.rebuilds = read_attribute<std::int64_t>(f, "rebuilds");
  if (H5Aexists(f.file.get(), "crushed") > 0) {
    meta.crushed = read_attribute<std::int64_t>(f, "crushed");
    meta.crushed_volume = read_attribute<double>(f, "crushed_volume");
  }
  meta.n_particles = read_attribute<std::int64_t>(f, "n_particles");
  meta.ranks = read_attribute<std::int32_t>(f, "ranks");
  meta.deck_yaml = read_string_attribute(f, "deck_yaml");
  meta.version = read_string_attribute(f, "version");
  meta.pair_history_stride = read_attribute<std::int32_t>(f, "pair_history_stride");
  meta.surface_history_stride = read_attribute<std::int32_t>(f, "surface_history_stride");
  read_region_counts(f, "bonds_initial", meta.bonds_initial, meta.region_bonds_initial);
  read_region_counts(f, "bonds_broken", meta.bonds_broken, meta.region_bonds_broken);
  if (H5Aexists(f.file.get(), "servo_state") > 0)
    meta.servo_state = read_double_array_attribute(f, "servo_state");
  for (std::size_t k = 0;; ++k) {
    const std::string name = "surface_work_" + std::to_string(k);
    if (H5Aexists(f.file.get(), name.c_str()) <= 0) break;
    meta.surface_work.push_back(read_attribute<double>(f, name.c_str()));
  }
  return meta;
}

// --- particles -------------------------------------------------------------------------------

template <class T>
Shape field_shape() {
  using C = FieldColumns<T>;
  return Shape{C::kMatrix ? 2 : 1, 0, C::kWidth};
}

void write_particles(const H5File& f, const Comm& comm, ParticleStore& particles) {
  const Rows rows = rank_order_rows(comm, particles.n_owned());
  create_group(f, "/particles");
  particles.for_each_field([&](const FieldInfo& info, auto& column) {
    if (!(info.flags & kCheckpoint)) return;
    using T = typename std::decay_t<decltype(column)>::value_type;
    write_table<typename FieldColumns<T>::Scalar>(f, "/particles/" + std::string(info.name), column.data(),
                                                  rows, field_shape<T>());
  });
}

/// Rank r of M reads the contiguous share [r N / M, (r + 1) N / M) of the N rows.
Rows share_rows(const Comm& comm, hsize_t total) {
  const auto r = static_cast<hsize_t>(comm.rank());
  const auto m = static_cast<hsize_t>(comm.size());
  Rows rows;
  rows.total = total;
  rows.offset = r * total / m;
  rows.count = (r + 1) * total / m - rows.offset;
  return rows;
}

void read_particles(const H5File& f, const Comm& comm, ParticleStore& particles) {
  const Rows rows = share_rows(comm, table_rows(f, "/particles/gid"));
  // Emptying first value-initialises the fields a checkpoint does not hold.
  particles.resize(0);
  particles.set_n_owned(0);
  particles.resize(rows.count);
  particles.set_n_owned(rows.count);
  particles.for_each_field([&](const FieldInfo& info, auto& column) {
    if (!(info.flags & kCheckpoint)) return;
    const std::string path = "/particles/" + std::string(info.name);
    // A bed prepared without pore water holds no held fluid forces: they start at zero.
    // A bed written before an optional field existed: resize above zeroed it.
    if ((info.flags & kOptional) && H5Lexists(f.file.get(), path.c_str(), H5P_DEFAULT) <= 0) return;
    using T = typename std::decay_t<decltype(column)>::value_type;
    read_table<typename FieldColumns<T>::Scalar>(f, path, column.data(), rows, field_shape<T>());
  });
}

// --- history ---------------------------------------------------------------------------------

std::vector<std::int64_t> sorted_gids(const ParticleStore& particles) {
  std::vector<std::int64_t> gids(particles.gid.begin(),
                                 particles.gid.begin() + static_cast<std::ptrdiff_t>(particles.n_owned()));
  std::sort(gids.begin(), gids.end());
  return gids;
}

bool contains(const std::vector<std::int64_t>& sorted, std::int64_t gid) {
  return std::binary_search(sorted.begin(), sorted.end(), gid);
}

/// A pair is present on both ranks it spans; the owner of its first gid writes it.
HistoryRecords records_of_owned(const HistoryRecords& all, const std::vector<std::int64_t>& owned) {
  HistoryRecords out;
  out.stride = all.stride;
  for (std::size_t k = 0; k < all.size(); ++k)
    if (contains(owned, all.keys[k].first))
      out.add(all.keys[k].first, all.keys[k].second, all.value(k).data());
  return out;
}

void write_history(const H5File& f, const Comm& comm, const std::string& group,
                   const HistoryRecords& records) {
  std::vector<std::int64_t> keys;
  keys.reserve(2 * records.size());
  for (const auto& [a, b] : records.keys) {
    keys.push_back(a);
    keys.push_back(b);
  }
  const Rows rows = rank_order_rows(comm, records.size());
  create_group(f, group);
  write_table<std::int64_t>(f, group + "/keys", keys.data(), rows, Shape{2, 0, 2});
  write_table<double>(f, group + "/values", records.values.data(), rows,
                      Shape{2, 0, static_cast<hsize_t>(records.stride)});
}

/// Collective: appends the records of `group` for which `wanted(key)` holds.
template <class Wanted>
void read_history(const H5File& f, const std::string& group, HistoryRecords& records, Wanted wanted) {
  const hsize_t total = table_rows(f, group + "/keys");
  const auto stride = static_cast<hsize_t>(records.stride);
  std::vector<std::int64_t> keys;
  std::vector<double> values;
  for (hsize_t start = 0; start < total; start += kHistoryBlockRows) {
    const Rows rows{start, std::min(kHistoryBlockRows, total - start), total};
    keys.resize(2 * rows.count);
    values.resize(stride * rows.count);
    read_table<std::int64_t>(f, group + "/keys", keys.data(), rows, Shape{2, 0, 2});
    read_table<double>(f, group + "/values", values.data(), rows, Shape{2, 0, stride});
    for (std::size_t k = 0; k < rows.count; ++k)
      if (wanted(keys[2 * k], keys[2 * k + 1]))
        records.add(keys[2 * k], keys[2 * k + 1], values.data() + k * stride);
  }
}

// A file without records (a bed) fits any stride: there is nothing to misread.
void check_stride(const H5File& f, const char* attribute, const std::string& group,
                  const HistoryRecords& records) {
  const auto stored = read_attribute<std::int32_t>(f, attribute);
  if (stored != records.stride && table_rows(f, group + "/keys") > 0)
    f.fail(std::string(attribute) + " is " + std::to_string(stored) + " but the contact model needs " +
           std::to_string(records.stride));
}

// --- file names ------------------------------------------------------------------------------

constexpr std::string_view kPrefix = "ckpt_";
constexpr std::string_view kSuffix = ".h5";
constexpr std::size_t kStepDigits = 12;

/// The step of a complete checkpoint named ckpt_<12 digits>.h5, or -1 (also for *.tmp).
std::int64_t checkpoint_step(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name.size() != kPrefix.size() + kStepDigits + kSuffix.size() || !name.starts_with(kPrefix) ||
      !name.ends_with(kSuffix))
    return -1;
  std::int64_t step = -1;
  const char* first = name.data() + kPrefix.size();
  const char* last = first + kStepDigits;
  const auto [end, ec] = std::from_chars(first, last, step);
  return ec == std::errc{} && end == last ? step : -1;
}

/// Complete checkpoints of `dir`, oldest first.
std::vector<std::pair<std::int64_t, fs::path>> list_checkpoints(const fs::path& dir) {
  std::vector<std::pair<std::int64_t, fs::path>> found;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::int64_t step = checkpoint_step(entry.path());
    if (step >= 0 && entry.is_regular_file()) found.emplace_back(step, entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

/// Collective: file-system work is done by rank 0 alone; every rank throws if it failed,
/// so none is left waiting in a later collective call.
void throw_if_failed_on_root(const Comm& comm, const std::error_code& ec, const std::string& what) {
  if (comm.any(static_cast<bool>(ec)))
    throw Error(what + (ec ? ": " + ec.message() : std::string(" (failed on rank 0)")));
}

// --- grid fields -----------------------------------------------------------------------------

/// Selects this rank's block of a dims[2] x dims[1] x dims[0] space (nothing if empty).
void select_block(const H5File& f, hid_t space, const GridBlock& b) {
  if (b.n[0] * b.n[1] * b.n[2] == 0) {
    f.check(H5Sselect_none(space), "select an empty block");
    return;
  }
  const std::array<hsize_t, 3> start{static_cast<hsize_t>(b.lo[2]), static_cast<hsize_t>(b.lo[1]),
                                     static_cast<hsize_t>(b.lo[0])};
  const std::array<hsize_t, 3> count{static_cast<hsize_t>(b.n[2]), static_cast<hsize_t>(b.n[1]),
                                     static_cast<hsize_t>(b.n[0])};
  f.check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
          "select a grid block");
}

H5Id block_memory_space(const H5File& f, const GridBlock& b) {
  const hsize_t count = static_cast<hsize_t>(b.n[0] * b.n[1] * b.n[2]);
  const hsize_t dims[1] = {std::max<hsize_t>(count, 1)};
  H5Id space = f.checked(H5Screate_simple(1, dims, nullptr), H5Sclose, "create a memory space");
  if (count == 0) f.check(H5Sselect_none(space.get()), "select none");
  return space;
}

void write_grid(const H5File& f, std::span<const GridBlock> grids) {
  if (grids.empty()) return;
  create_group(f, "/grid");
  for (const GridBlock& b : grids) {
    const std::string path = "/grid/" + b.name;
    const std::array<hsize_t, 3> dims{static_cast<hsize_t>(b.dims[2]), static_cast<hsize_t>(b.dims[1]),
                                      static_cast<hsize_t>(b.dims[0])};
    H5Id file_space =
        f.checked(H5Screate_simple(3, dims.data(), nullptr), H5Sclose, "create the space of " + path);
    H5Id dset = f.checked(H5Dcreate2(f.file.get(), path.c_str(), H5Scalar<double>::file(), file_space.get(),
                                     H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                          H5Dclose, "create dataset " + path);
    select_block(f, file_space.get(), b);
    H5Id mem = block_memory_space(f, b);
    const double dummy = 0.0;
    f.check(H5Dwrite(dset.get(), H5Scalar<double>::mem(), mem.get(), file_space.get(), f.dxpl.get(),
                     b.values.empty() ? &dummy : b.values.data()),
            "write dataset " + path);
  }
}

}  // namespace

bool read_grid_block(const Comm& comm, const fs::path& file, GridBlock& b) {
  const H5File f = open_file(comm, file);
  const std::string path = "/grid/" + b.name;
  if (H5Lexists(f.file.get(), "/grid", H5P_DEFAULT) <= 0 ||
      H5Lexists(f.file.get(), path.c_str(), H5P_DEFAULT) <= 0)
    return false;
  H5Id dset = f.checked(H5Dopen2(f.file.get(), path.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + path);
  H5Id space = f.checked(H5Dget_space(dset.get()), H5Sclose, "get the space of " + path);
  hsize_t dims[3] = {0, 0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) != 3 ||
      H5Sget_simple_extent_dims(space.get(), dims, nullptr) != 3)
    f.fail(path + " is not a 3-D grid field");
  if (b.dims == std::array<std::int64_t, 3>{0, 0, 0})  // the whole field, as stored
    for (std::size_t d = 0; d < 3; ++d) {
      b.dims[d] = b.n[d] = static_cast<std::int64_t>(dims[2 - d]);
      b.lo[d] = 0;
    }
  if (dims[0] != static_cast<hsize_t>(b.dims[2]) || dims[1] != static_cast<hsize_t>(b.dims[1]) ||
      dims[2] != static_cast<hsize_t>(b.dims[0]))
    f.fail(path + " has other dimensions than this run's grid");
  b.values.assign(static_cast<std::size_t>(b.n[0] * b.n[1] * b.n[2]), 0.0);
  select_block(f, space.get(), b);
  H5Id mem = block_memory_space(f, b);
  double dummy = 0.0;
  f.check(H5Dread(dset.get(), H5Scalar<double>::mem(), mem.get(), space.get(), f.dxpl.get(),
                  b.values.empty() ? &dummy : b.values.data()),
          "read dataset " + path);
  return true;
}

// --- tool wear -----------------------------------------------------------------------------

constexpr const char* kWearGroup = "/wear";

std::string wear_path(std::int64_t surface) {
  return std::string(kWearGroup) + "/surface_" + std::to_string(surface);
}

/// Collective: rank 0's copy of each map, as an n x 2 int64 table.
void write_wear(const H5File& f, const Comm& comm, const std::vector<ToolWearWords>& wear) {
  if (wear.empty()) return;
  create_group(f, kWearGroup);
  for (const ToolWearWords& w : wear) {
    const hsize_t n = w.words.size() / 2;
    const Rows rows{0, comm.root() ? n : 0, n};
    write_table<std::int64_t>(f, wear_path(w.surface), w.words.data(), rows, Shape{2, n, 2});
  }
}

/// Every rank reads every map (they are small).
std::vector<ToolWearWords> read_wear(const H5File& f) {
  std::vector<ToolWearWords> wear;
  if (H5Lexists(f.file.get(), kWearGroup, H5P_DEFAULT) <= 0) return wear;
  H5Id group = f.checked(H5Gopen2(f.file.get(), kWearGroup, H5P_DEFAULT), H5Gclose, "open group /wear");
  H5G_info_t info;
  f.check(H5Gget_info(group.get(), &info), "list group /wear");
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    char name[64];
    if (H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name, sizeof name, H5P_DEFAULT) <=
        0)
      f.fail("list group /wear");
    long long surface = 0;
    if (std::sscanf(name, "surface_%lld", &surface) != 1)
      f.fail(std::string("unexpected dataset /wear/") + name);
    ToolWearWords w;
    w.surface = surface;
    const hsize_t n = table_rows(f, wear_path(w.surface));
    w.words.resize(2 * n);
    read_table<std::int64_t>(f, wear_path(w.surface), w.words.data(), Rows{0, n, n}, Shape{2, n, 2});
    wear.push_back(std::move(w));
  }
  std::sort(wear.begin(), wear.end(), [](const auto& a, const auto& b) { return a.surface < b.surface; });
  return wear;
}

void write_checkpoint(const Comm& comm, const fs::path& file, CheckpointMeta meta, ParticleStore& particles,
                      const HistoryRecords& pair_history, const HistoryRecords& surface_history,
                      std::span<const GridBlock> grids) {
  fs::path tmp = file;
  tmp += ".tmp";
  std::error_code ec;
  if (comm.root() && file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  // Also orders the directory creation before H5Fcreate on the other ranks.
  throw_if_failed_on_root(comm, ec, "checkpoint " + file.string() + ": cannot create its folder");
  broadcast_meta(comm, meta);
  meta.n_particles = comm.sum(static_cast<std::int64_t>(particles.n_owned()));
  meta.ranks = comm.size();
  const HistoryRecords pairs = records_of_owned(pair_history, sorted_gids(particles));
  {
    const H5File f = create_file(comm, tmp);
    write_meta(f, meta, pair_history.stride, surface_history.stride);
    write_particles(f, comm, particles);
    create_group(f, "/history");
    write_history(f, comm, kPairGroup, pairs);
    write_history(f, comm, kSurfaceGroup, surface_history);
    write_grid(f, grids);
    write_wear(f, comm, meta.tool_wear);
  }  // H5Fclose on every rank before the rename
  comm.barrier();
  if (comm.root()) fs::rename(tmp, file, ec);
  throw_if_failed_on_root(comm, ec, "checkpoint " + file.string() + ": cannot rename from " + tmp.string());
}

CheckpointMeta read_checkpoint_meta(const Comm& comm, const fs::path& file) {
  const H5File f = open_file(comm, file);
  return read_meta(f);
}

CheckpointMeta read_checkpoint(const Comm& comm, const fs::path& file, ParticleStore& particles,
                               HistoryRecords& pair_history, HistoryRecords& surface_history) {
  const H5File f = open_file(comm, file);
  CheckpointMeta meta = read_meta(f);
  check_stride(f, "pair_history_stride", kPairGroup, pair_history);
  check_stride(f, "surface_history_stride", kSurfaceGroup, surface_history);
  read_particles(f, comm, particles);
  if (static_cast<std::int64_t>(comm.sum(static_cast<std::int64_t>(particles.n_owned()))) != meta.n_particles)
    f.fail("n_particles attribute disagrees with the particle tables");
  const std::vector<std::int64_t> share = sorted_gids(particles);
  pair_history.clear();
  surface_history.clear();
  // A pair is needed by the ranks of both its particles; a surface record only by the
  // rank of its particle (the second key is a surface index, not a gid).
  read_history(f, kPairGroup, pair_history,
               [&](std::int64_t a, std::int64_t b) { return contains(share, a) || contains(share, b); });
  read_history(f, kSurfaceGroup, surface_history,
               [&](std::int64_t a, std::int64_t) { return contains(share, a); });
  meta.tool_wear = read_wear(f);
  return meta;
}

fs::path checkpoint_path(const fs::path& dir, std::int64_t step) {
  char name[64];
  std::snprintf(name, sizeof name, "ckpt_%012lld.h5", static_cast<long long>(step));
  return dir / name;
}

fs::path latest_checkpoint(const fs::path& dir) {
  const auto found = list_checkpoints(dir);
  return found.empty() ? fs::path{} : found.back().second;
}

void prune_checkpoints(const fs::path& dir, int keep) {
  // keep < 1 would delete the only restart point; treat it as "keep everything".
  if (keep < 1) return;
  const auto found = list_checkpoints(dir);
  const std::size_t n_delete =
      found.size() > static_cast<std::size_t>(keep) ? found.size() - static_cast<std::size_t>(keep) : 0;
  for (std::size_t k = 0; k < n_delete; ++k) {
    std::error_code ec;
    if (!fs::remove(found[k].second, ec) && ec)
      log::warn("cannot delete old checkpoint " + found[k].second.string() + ": " + ec.message());
  }
}

}  // namespace kerf
