#pragma once
// Generic byte packing of particle fields selected by FieldFlag masks: what ghost
// updates, ghost builds, migration and checkpoints send is decided by the field table
// in ParticleStore::for_each_field, not by hand-written pack code. Buffers are
// field-major: all values of the first selected field, then the next field, ...
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "kerf/particles/particle_store.hpp"

namespace kerf {

/// Bytes one particle of `p` occupies when packed with `mask` (the fields a store has
/// depend on it: clump fields exist only in runs with clumps).
std::size_t packed_size(const ParticleStore& p, unsigned mask);
/// Packs particles idx[0..n) into out (resized to n * packed_size(mask)).
void pack_particles(ParticleStore& p, std::span<const std::uint32_t> idx, unsigned mask,
                    std::vector<std::byte>& out);
/// Unpacks n = slots.size() particles from `in` into the existing entries `slots`.
void unpack_particles(ParticleStore& p, std::span<const std::uint32_t> slots, unsigned mask,
                      const std::byte* in);
/// Copies the masked fields of entry src[k] onto entry dst[k].
void copy_particles(ParticleStore& p, std::span<const std::uint32_t> src, std::span<const std::uint32_t> dst,
                    unsigned mask);

/// Appends raw bytes of trivially copyable values; the reader mirrors it.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::byte>& out) : out_(out) {}
  template <class T>
  void put(const T& v) {
    const auto* b = reinterpret_cast<const std::byte*>(&v);
    out_.insert(out_.end(), b, b + sizeof(T));
  }
  template <class T>
  void put_span(std::span<const T> v) {
    put<std::uint64_t>(v.size());
    const auto* b = reinterpret_cast<const std::byte*>(v.data());
    out_.insert(out_.end(), b, b + v.size_bytes());
  }
  void put_bytes(const std::vector<std::byte>& v) { put_span<std::byte>(v); }

 private:
  std::vector<std::byte>& out_;
};

class ByteReader {
 public:
  ByteReader(const std::byte* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T get();
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    std::vector<T> v(n);
    take(v.data(), n * sizeof(T));
    return v;
  }
  bool done() const { return pos_ == size_; }

 private:
  void take(void* dst, std::size_t bytes);
  const std::byte* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

template <class T>
T ByteReader::get() {
  T v;
  take(&v, sizeof(T));
  return v;
}

}  // namespace kerf
