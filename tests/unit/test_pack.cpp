// Unit tests of the generic particle packing (pack.hpp) over the field table of
// ParticleStore, and of the ByteWriter/ByteReader message helpers. Fields are filled with
// random bit patterns (NaNs and denormals included) and compared byte by byte, because
// ghosts, migration and checkpoints must move particles bit-exactly.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "kerf/core/error.hpp"
#include "kerf/particles/pack.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {
namespace {

/// Fills every entry of every field with random bytes.
void randomise(ParticleStore& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  p.for_each_field([&](const FieldInfo&, auto& column) {
    for (auto& value : column) {
      auto* bytes = reinterpret_cast<unsigned char*>(&value);
      for (std::size_t b = 0; b < sizeof(value); ++b) bytes[b] = static_cast<unsigned char>(rng());
    }
  });
}

/// Byte-wise equality of entry i of field `name` in a and entry j in b.
bool same_bytes(ParticleStore& a, std::size_t i, ParticleStore& b, std::size_t j, std::string_view name) {
  const void* pa = nullptr;
  const void* pb = nullptr;
  std::size_t size = 0;
  a.for_each_field([&](const FieldInfo& info, auto& column) {
    if (info.name == name) {
      pa = &column[i];
      size = sizeof(column[i]);
    }
  });
  b.for_each_field([&](const FieldInfo& info, auto& column) {
    if (info.name == name) pb = &column[j];
  });
  return pa && pb && std::memcmp(pa, pb, size) == 0;
}

std::vector<std::string_view> field_names(bool clumps) {
  std::vector<std::string_view> names;
  ParticleStore probe;
  if (clumps) probe.enable_clumps();
  probe.for_each_field([&](const FieldInfo& info, auto&) { names.push_back(info.name); });
  return names;
}

unsigned field_flags(std::string_view name) {
  unsigned flags = 0;
  ParticleStore probe;
  probe.enable_clumps();  // the superset of fields
  probe.for_each_field([&](const FieldInfo& info, auto&) {
    if (info.name == name) flags = info.flags;
  });
  return flags;
}

const unsigned kMasks[] = {kGhostUpdate,
                           kGhostBuild,
                           kMigrate,
                           kCheckpoint,
                           kOutput,
                           kGhostUpdate | kCheckpoint,
                           kGhostUpdate | kGhostBuild | kMigrate | kCheckpoint | kOutput};

TEST(Pack, PackedSizeIsSumOfSelectedFieldSizes) {
  for (const bool clumps : {false, true})
    for (const unsigned mask : kMasks) {
      // Sizes from one particle's worth of each field, selected by the field table flags.
      ParticleStore p;
      if (clumps) p.enable_clumps();
      p.resize(1);
      std::size_t expected = 0;
      p.for_each_field([&](const FieldInfo& info, auto& column) {
        if (info.flags & mask) expected += sizeof(column[0]);
      });
      EXPECT_EQ(packed_size(p, mask), expected) << "mask " << mask;
      EXPECT_GT(expected, 0u) << "mask " << mask << " selects no field";
    }
  ParticleStore plain, clumped;
  clumped.enable_clumps();
  EXPECT_EQ(packed_size(plain, 0u), 0u);
  // The clump fields travel in migration and checkpoints, and only in stores that have them.
  EXPECT_GT(packed_size(clumped, kMigrate), packed_size(plain, kMigrate));
  EXPECT_GT(packed_size(clumped, kCheckpoint), packed_size(plain, kCheckpoint));
  EXPECT_EQ(packed_size(clumped, kGhostUpdate), packed_size(plain, kGhostUpdate));
}

TEST(Pack, RoundTripIsBitExactForEveryMask) {
  for (const bool clumps : {false, true}) {
    constexpr std::size_t n = 37;
    ParticleStore src;
    if (clumps) src.enable_clumps();
    src.resize(n);
    randomise(src, 1);
    // A subset in scrambled order, as a send list is.
    const std::vector<std::uint32_t> idx = {5, 0, 36, 17, 17, 2, 30, 11};
    // Where they land in the receiving store: also scrambled, distinct.
    const std::vector<std::uint32_t> slots = {3, 9, 0, 12, 7, 1, 5, 10};
    for (const unsigned mask : kMasks) {
      std::vector<std::byte> buf;
      pack_particles(src, idx, mask, buf);
      ASSERT_EQ(buf.size(), idx.size() * packed_size(src, mask)) << "mask " << mask;

      ParticleStore dst;
      if (clumps) dst.enable_clumps();
      dst.resize(13);
      randomise(dst, 2);
      ParticleStore before;
      if (clumps) before.enable_clumps();
      before.resize(13);
      randomise(before, 2);  // an untouched copy of dst
      unpack_particles(dst, slots, mask, buf.data());
      for (const std::string_view name : field_names(clumps)) {
        const bool selected = (field_flags(name) & mask) != 0;
        for (std::size_t k = 0; k < idx.size(); ++k) {
          if (selected)
            EXPECT_TRUE(same_bytes(dst, slots[k], src, idx[k], name)) << name << " mask " << mask;
          else
            EXPECT_TRUE(same_bytes(dst, slots[k], before, slots[k], name))
                << name << " changed but not in mask " << mask;
        }
        // Slots not written keep their bytes.
        for (const std::size_t other : {std::size_t{2}, std::size_t{4}, std::size_t{6}, std::size_t{8}})
          EXPECT_TRUE(same_bytes(dst, other, before, other, name)) << name << " mask " << mask;
      }
    }
  }
}

TEST(Pack, BufferIsFieldMajor) {
  // pack.hpp documents the layout: all values of the first selected field, then the next.
  ParticleStore p;
  p.resize(4);
  randomise(p, 3);
  const std::vector<std::uint32_t> idx = {2, 0, 3};
  std::vector<std::byte> buf;
  pack_particles(p, idx, kGhostUpdate, buf);
  std::size_t offset = 0;
  p.for_each_field([&](const FieldInfo& info, auto& column) {
    if (!(info.flags & kGhostUpdate)) return;
    for (const std::uint32_t i : idx) {
      EXPECT_EQ(std::memcmp(buf.data() + offset, &column[i], sizeof(column[i])), 0) << info.name;
      offset += sizeof(column[i]);
    }
  });
  EXPECT_EQ(offset, buf.size());
}

TEST(Pack, CopyParticlesCopiesOnlyMaskedFields) {
  ParticleStore p;
  p.resize(6);
  randomise(p, 4);
  ParticleStore before;
  before.resize(6);
  randomise(before, 4);
  const std::vector<std::uint32_t> src = {0, 1}, dst = {4, 5};
  copy_particles(p, src, dst, kGhostUpdate);
  for (const std::string_view name : field_names(false))
    for (std::size_t k = 0; k < src.size(); ++k) {
      if (field_flags(name) & kGhostUpdate)
        EXPECT_TRUE(same_bytes(p, dst[k], before, src[k], name)) << name;
      else
        EXPECT_TRUE(same_bytes(p, dst[k], before, dst[k], name)) << name;
    }
}

struct Header {
  std::int32_t kind;
  std::int32_t count;
  double time;
};

TEST(ByteStream, WriterReaderRoundTrip) {
  std::vector<std::byte> buf;
  ByteWriter w(buf);
  const std::vector<double> values = {1.5, -0.0, 1e-310, 3.25};
  const std::vector<std::byte> blob = {std::byte{0xde}, std::byte{0xad}, std::byte{0x00}};
  const std::pair<std::int64_t, std::int64_t> key{-7, 1LL << 40};
  w.put(Header{3, -2, 0.125});
  w.put_span<double>(values);
  w.put(key);
  w.put_bytes(blob);
  w.put<std::uint8_t>(0xff);
  // Every put is its raw size; spans carry a 64-bit length before their elements.
  const std::size_t expected =
      sizeof(Header) + 8 + values.size() * sizeof(double) + sizeof(key) + 8 + blob.size() + 1;
  ASSERT_EQ(buf.size(), expected);

  ByteReader r(buf.data(), buf.size());
  const auto h = r.get<Header>();
  EXPECT_EQ(h.kind, 3);
  EXPECT_EQ(h.count, -2);
  EXPECT_EQ(h.time, 0.125);
  const auto v = r.get_vector<double>();
  ASSERT_EQ(v.size(), values.size());
  EXPECT_EQ(std::memcmp(v.data(), values.data(), values.size() * sizeof(double)), 0);  // -0.0 too
  EXPECT_EQ((r.get<std::pair<std::int64_t, std::int64_t>>()), key);
  EXPECT_EQ(r.get_vector<std::byte>(), blob);
  EXPECT_FALSE(r.done());
  EXPECT_EQ(r.get<std::uint8_t>(), 0xff);
  EXPECT_TRUE(r.done());
  // Reading past the end is a truncated message, not a silent garbage read.
  EXPECT_THROW(r.get<std::uint8_t>(), Error);
}

TEST(ByteStream, TruncatedVectorThrows) {
  std::vector<std::byte> buf;
  ByteWriter w(buf);
  w.put_span<double>(std::vector<double>{1.0, 2.0, 3.0});
  buf.resize(buf.size() - 1);  // lose the last byte
  ByteReader r(buf.data(), buf.size());
  EXPECT_THROW(r.get_vector<double>(), Error);
}

}  // namespace
}  // namespace kerf
