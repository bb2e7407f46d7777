#pragma once
// Cryptomatte 1.1.0 (Psyop; the spec is in the cryptomatte repository's
// specification/ folder): object ids are MurmurHash3_x86_32 (seed 0) of the
// object's name, stored in float channels bit for bit ("uint32_to_float32",
// with the exponent nudged off 0 and 255 so an id is never a denormal, an
// infinity or a NaN). A layer "CryptoObject" has channels CryptoObject00..NN,
// each .R/.G/.B/.A holding (id, coverage) of two ranks, highest coverage
// first, and a manifest in the header under a key made from the layer's name.

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace papilio::io {

std::uint32_t murmur3_32(std::string_view text, std::uint32_t seed = 0);

// The float whose bits carry the id (the spec's uint32_to_float32).
float cryptomatte_id_float(std::uint32_t hash);

// The header attributes for a layer (name, hash, conversion, manifest), each
// "cryptomatte/<first 7 hex digits of the layer name's hash>/<field>".
std::vector<std::pair<std::string, std::string>> cryptomatte_header(
    std::string_view layer, const std::vector<std::string>& object_names);

}  // namespace papilio::io
