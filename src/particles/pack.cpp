#include "kerf/particles/pack.hpp"

#include <cstring>

#include "kerf/core/error.hpp"

namespace kerf {

std::size_t packed_size(const ParticleStore& p, unsigned mask) {
  std::size_t bytes = 0;
  const_cast<ParticleStore&>(p).for_each_field([&](const FieldInfo& info, auto& column) {
    if (info.flags & mask) bytes += sizeof(typename std::decay_t<decltype(column)>::value_type);
  });
  return bytes;
}

void pack_particles(ParticleStore& p, std::span<const std::uint32_t> idx, unsigned mask,
                    std::vector<std::byte>& out) {
  out.resize(idx.size() * packed_size(p, mask));
  std::byte* dst = out.data();
  p.for_each_field([&](const FieldInfo& info, auto& column) {
    if (!(info.flags & mask)) return;
    using T = typename std::decay_t<decltype(column)>::value_type;
    for (const std::uint32_t i : idx) {
      std::memcpy(dst, static_cast<const void*>(&column[i]), sizeof(T));
      dst += sizeof(T);
    }
  });
}

void unpack_particles(ParticleStore& p, std::span<const std::uint32_t> slots, unsigned mask,
                      const std::byte* in) {
  p.for_each_field([&](const FieldInfo& info, auto& column) {
    if (!(info.flags & mask)) return;
    using T = typename std::decay_t<decltype(column)>::value_type;
    for (const std::uint32_t i : slots) {
      std::memcpy(static_cast<void*>(&column[i]), in, sizeof(T));
      in += sizeof(T);
    }
  });
}

void copy_particles(ParticleStore& p, std::span<const std::uint32_t> src, std::span<const std::uint32_t> dst,
                    unsigned mask) {
  p.for_each_field([&](const FieldInfo& info, auto& column) {
    if (!(info.flags & mask)) return;
    for (std::size_t k = 0; k < src.size(); ++k) column[dst[k]] = column[src[k]];
  });
}

void ByteReader::take(void* dst, std::size_t bytes) {
  if (pos_ + bytes > size_)
    throw Error("truncated message: wanted " + std::to_string(bytes) + " bytes at " + std::to_string(pos_) +
                " of " + std::to_string(size_));
  std::memcpy(dst, data_ + pos_, bytes);
  pos_ += bytes;
}

}  // namespace kerf
