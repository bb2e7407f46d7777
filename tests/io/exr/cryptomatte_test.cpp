// Cryptomatte's ids and header, against the spec's own rules and MurmurHash3's
// published values.
#include "io/exr/cryptomatte.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include <gtest/gtest.h>

namespace papilio::io {
namespace {

TEST(Cryptomatte, MurmurHash3MatchesItsReferenceValues) {
  // MurmurHash3_x86_32 test vectors (seed 0 unless given).
  EXPECT_EQ(murmur3_32(""), 0u);
  EXPECT_EQ(murmur3_32("", 1), 0x514e28b7u);
  EXPECT_EQ(murmur3_32("hello"), 0x248bfa47u);
  EXPECT_EQ(murmur3_32("Hello, world!", 1234), 0xfaf6cdb3u);
  EXPECT_EQ(murmur3_32("The quick brown fox jumps over the lazy dog"), 0x2e4ff723u);
}

TEST(Cryptomatte, IdsAreNeverDenormalInfiniteOrNan) {
  for (const std::uint32_t hash :
       {0x00000001u, 0x007fffffu, 0x7f800000u, 0xff812345u, 0x3f800000u}) {
    const float id = cryptomatte_id_float(hash);
    EXPECT_TRUE(std::isnormal(id) || id == 0.0f) << std::hex << hash;
    std::uint32_t bits;
    std::memcpy(&bits, &id, sizeof bits);
    const std::uint32_t exponent = (hash >> 23) & 255u;
    // Only the lowest exponent bit is ever changed, and only for exponents 0 and 255.
    EXPECT_EQ(bits ^ hash, exponent == 0 || exponent == 255 ? 1u << 23 : 0u) << std::hex << hash;
  }
}

TEST(Cryptomatte, HeaderNamesTheLayerTheHashAndEveryObject) {
  const auto header = cryptomatte_header("CryptoObject", {"body", "wing \"left\""});
  ASSERT_EQ(header.size(), 4u);
  char key[16];
  std::snprintf(key, sizeof key, "%08x", murmur3_32("CryptoObject"));
  const std::string prefix = "cryptomatte/" + std::string(key).substr(0, 7) + "/";
  EXPECT_EQ(header[0].first, prefix + "name");
  EXPECT_EQ(header[0].second, "CryptoObject");
  EXPECT_EQ(header[1].second, "MurmurHash3_32");
  EXPECT_EQ(header[2].second, "uint32_to_float32");
  char body[16];
  std::snprintf(body, sizeof body, "%08x", murmur3_32("body"));
  EXPECT_EQ(header[3].first, prefix + "manifest");
  EXPECT_EQ(
      header[3].second, "{\"body\":\"" + std::string(body) + "\",\"wing \\\"left\\\"\":\"" + [] {
        char h[16];
        std::snprintf(h, sizeof h, "%08x", murmur3_32("wing \"left\""));
        return std::string(h);
      }() + "\"}");
}

// The manifest holds the float ids' bits, which differ from the raw hash for
// the names whose hash has exponent 0 or 255 (about 1 in 128): those must
// still match the pixels.
TEST(Cryptomatte, TheManifestHoldsTheIdsAsThePixelsDo) {
  std::string nudged;
  for (int i = 0; i < 100000 && nudged.empty(); ++i) {
    const std::string name = "object" + std::to_string(i);
    const std::uint32_t exponent = (murmur3_32(name) >> 23) & 255u;
    if (exponent == 0 || exponent == 255) nudged = name;
  }
  ASSERT_FALSE(nudged.empty());
  const float id = cryptomatte_id_float(murmur3_32(nudged));
  std::uint32_t bits;
  std::memcpy(&bits, &id, sizeof bits);
  ASSERT_NE(bits, murmur3_32(nudged));
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", bits);
  const auto header = cryptomatte_header("CryptoObject", {nudged});
  EXPECT_EQ(header[3].second, "{\"" + nudged + "\":\"" + hex + "\"}");
}

}  // namespace
}  // namespace papilio::io
