#pragma once
// A wind time series (docs/wind.md, physics/wind.h): a CSV with columns
// t,x,y,z (seconds; the air's velocity in m/s, world axes), any order, more
// columns ignored. Times strictly increase; the wind is linear between rows
// and held before the first and after the last.

#include <filesystem>
#include <string_view>
#include <vector>

#include "physics/wind.h"

namespace papilio::io {

inline constexpr std::size_t kMaxWindRows = 1'000'000;

// InputError naming the file and line, the column and what is allowed.
std::vector<physics::WindKey> parse_wind_csv(std::string_view text, std::string_view source);
std::vector<physics::WindKey> read_wind_csv(const std::filesystem::path& file);

}  // namespace papilio::io
