#include "io/exr/cryptomatte.h"

#include <cstdio>
#include <cstring>

namespace papilio::io {
namespace {

std::uint32_t rotl32(std::uint32_t x, int r) { return (x << r) | (x >> (32 - r)); }

std::string hex8(std::uint32_t v) {
  char text[9];
  std::snprintf(text, sizeof text, "%08x", v);
  return text;
}

// A JSON string literal (names are the model's node names: escape what JSON needs).
std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char u[7];
      std::snprintf(u, sizeof u, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += u;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

// Austin Appleby's MurmurHash3_x86_32 (public domain), little-endian blocks.
std::uint32_t murmur3_32(std::string_view text, std::uint32_t seed) {
  const auto* data = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  const std::uint32_t c1 = 0xcc9e2d51, c2 = 0x1b873593;
  std::uint32_t h = seed;
  const std::size_t blocks = n / 4;
  for (std::size_t i = 0; i < blocks; ++i) {
    std::uint32_t k = static_cast<std::uint32_t>(data[4 * i]) |
                      static_cast<std::uint32_t>(data[4 * i + 1]) << 8 |
                      static_cast<std::uint32_t>(data[4 * i + 2]) << 16 |
                      static_cast<std::uint32_t>(data[4 * i + 3]) << 24;
    k *= c1;
    k = rotl32(k, 15);
    k *= c2;
    h ^= k;
    h = rotl32(h, 13);
    h = h * 5 + 0xe6546b64;
  }
  const unsigned char* tail = data + 4 * blocks;
  std::uint32_t k = 0;
  switch (n & 3) {
    case 3:
      k ^= static_cast<std::uint32_t>(tail[2]) << 16;
      [[fallthrough]];
    case 2:
      k ^= static_cast<std::uint32_t>(tail[1]) << 8;
      [[fallthrough]];
    case 1:
      k ^= tail[0];
      k *= c1;
      k = rotl32(k, 15);
      k *= c2;
      h ^= k;
  }
  h ^= static_cast<std::uint32_t>(n);
  h ^= h >> 16;
  h *= 0x85ebca6b;
  h ^= h >> 13;
  h *= 0xc2b2ae35;
  h ^= h >> 16;
  return h;
}

float cryptomatte_id_float(std::uint32_t hash) {
  const std::uint32_t exponent = (hash >> 23) & 255u;
  if (exponent == 0 || exponent == 255) hash ^= 1u << 23;
  float f;
  std::memcpy(&f, &hash, sizeof f);
  return f;
}

std::vector<std::pair<std::string, std::string>> cryptomatte_header(
    std::string_view layer, const std::vector<std::string>& object_names) {
  const std::string key = "cryptomatte/" + hex8(murmur3_32(layer)).substr(0, 7) + "/";
  std::string manifest = "{";
  for (std::size_t i = 0; i < object_names.size(); ++i) {
    if (i > 0) manifest += ",";
    // The spec's manifest holds the id's float bits, exponent nudge and all.
    const float id = cryptomatte_id_float(murmur3_32(object_names[i]));
    std::uint32_t bits;
    std::memcpy(&bits, &id, sizeof bits);
    manifest += json_string(object_names[i]) + ":\"" + hex8(bits) + "\"";
  }
  manifest += "}";
  return {{key + "name", std::string(layer)},
          {key + "hash", "MurmurHash3_32"},
          {key + "conversion", "uint32_to_float32"},
          {key + "manifest", manifest}};
}

}  // namespace papilio::io
