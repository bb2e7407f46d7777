#pragma once
// The flight cache file (docs/farm.md "A flight cache"): a clip's planned and
// flown cast, baked at its frames, so that render and export neither plan nor
// fly. Binary, little-endian doubles: a header (the format's version and the
// text lines that say what it was made for), then per butterfly its name,
// size, tint and every pose: the numbers frames, sidecars and exports read,
// to the bit. Whatever a pose holds beyond those is recomputed by nobody and
// left zero (FlightCachePose lists what is kept).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "anim/track.h"

namespace papilio::io {

inline constexpr std::uint32_t kFlightCacheVersion = 1;
inline constexpr std::size_t kMaxCacheMembers = 100'000;
inline constexpr std::size_t kMaxCacheHeaderBytes = 1 << 20;
inline constexpr std::size_t kMaxCacheNameBytes = 1024;

struct FlightCacheMember {
  std::string name;
  double scale = 1;
  glm::vec3 tint{1.0f};
  anim::Track track;  // fps, time scale, frames, poses, shutter samples, path
};

struct FlightCache {
  std::uint32_t version = kFlightCacheVersion;
  // What the cache was made for, one "key value" a line (clip/cast_cache.h
  // writes and compares them); the reader only bounds them.
  std::vector<std::string> identity;
  bool flock = false;  // the cast's members came from [flock] or instances
  std::vector<FlightCacheMember> members;
};

// Atomic (io/file/atomic_file.h): a cache on disk is whole or absent.
void write_flight_cache(const FlightCache& cache, const std::filesystem::path& file);

// InputError naming the file and what is wrong: not a papilio flight cache,
// another version (both numbers), truncated, or counts past their bounds.
FlightCache read_flight_cache(const std::filesystem::path& file);

// The bytes one pose takes in the file.
std::size_t flight_cache_pose_bytes();

}  // namespace papilio::io
