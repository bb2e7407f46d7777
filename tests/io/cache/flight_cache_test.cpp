// The flight cache file: what a render reads back is what was written, to
// the bit, and a file that is not a whole cache of this version is refused,
// naming the file and what is wrong.
#include "io/cache/flight_cache.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "base/input_error.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "papilio_flight_cache_test";
  fs::create_directories(dir);
  return dir / name;
}

// A pose whose every kept number is distinct and not round.
anim::Pose pose(double k) {
  anim::Pose p;
  p.t_s = k / 60.0;
  p.state = {std::sin(k),      std::cos(k), 0.1 * k,      -0.2 * k,
             std::sqrt(k + 1), 1e-300 * k,  0.3 / (k + 1)};
  p.body_position_m = {p.state.x_m, p.state.y_m, p.state.z_m};
  p.body_heading_rad = p.state.heading_rad;
  p.body_pitch_rad = 0.123 * k;
  p.forces.stroke = {std::atan(k), 98.7 * std::cos(k), 0.22 + k, -0.01 * k};
  p.body_bank_rad = p.forces.stroke.bank_rad;
  p.wing_theta_rad = p.forces.stroke.theta_rad;
  p.forces.fy_n = 1e-3 * std::sin(3 * k);
  p.forces.fz_n = -2e-3 * std::cos(5 * k);
  p.beat_mean_position_m = {k, -k, 2 * k + 0.1};
  p.beat_mean_velocity_m_s = {0.5, -0.25 * k, 1.0 / 3.0};
  return p;
}

FlightCache sample_cache(int shutter = 0) {
  FlightCache c;
  c.identity = {"scene 0123456789abcdef", "set flock.count=2", "render.fps 60"};
  c.flock = true;
  for (int m = 0; m < 2; ++m) {
    FlightCacheMember member;
    member.name = "flock_000" + std::to_string(m);
    member.scale = 0.93 + 0.1 * m;
    member.tint = {0.9f, 1.05f, 1.1f};
    member.track.fps = 60;
    member.track.time_scale = 1.5;
    for (int i = 0; i < 5; ++i) {
      member.track.poses.push_back(pose(i + 10 * m));
      if (shutter > 0) {
        member.track.shutter_samples.emplace_back();
        for (int j = 0; j < shutter; ++j)
          member.track.shutter_samples.back().push_back(pose(i + 0.1 * j));
      }
    }
    member.track.path_interval_s = 1.0 / 120.0;
    member.track.path_m = {{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6 + m}};
    c.members.push_back(member);
  }
  return c;
}

void expect_same_pose(const anim::Pose& a, const anim::Pose& b) {
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.state.y_m, b.state.y_m);
  EXPECT_EQ(a.state.z_m, b.state.z_m);
  EXPECT_EQ(a.state.vy_m_s, b.state.vy_m_s);
  EXPECT_EQ(a.state.vz_m_s, b.state.vz_m_s);
  EXPECT_EQ(a.state.x_m, b.state.x_m);
  EXPECT_EQ(a.state.vx_m_s, b.state.vx_m_s);
  EXPECT_EQ(a.state.heading_rad, b.state.heading_rad);
  EXPECT_EQ(a.body_position_m, b.body_position_m);
  EXPECT_EQ(a.body_pitch_rad, b.body_pitch_rad);
  EXPECT_EQ(a.body_heading_rad, b.body_heading_rad);
  EXPECT_EQ(a.body_bank_rad, b.body_bank_rad);
  EXPECT_EQ(a.wing_theta_rad, b.wing_theta_rad);
  EXPECT_EQ(a.forces.stroke.theta_rad, b.forces.stroke.theta_rad);
  EXPECT_EQ(a.forces.stroke.omega_rad_s, b.forces.stroke.omega_rad_s);
  EXPECT_EQ(a.forces.stroke.phi_rad, b.forces.stroke.phi_rad);
  EXPECT_EQ(a.forces.fy_n, b.forces.fy_n);
  EXPECT_EQ(a.forces.fz_n, b.forces.fz_n);
  EXPECT_EQ(a.beat_mean_position_m, b.beat_mean_position_m);
  EXPECT_EQ(a.beat_mean_velocity_m_s, b.beat_mean_velocity_m_s);
}

TEST(FlightCache, WhatIsReadBackIsWhatWasWrittenToTheBit) {
  const FlightCache written = sample_cache(3);
  const fs::path file = scratch("round_trip.cache");
  write_flight_cache(written, file);
  const FlightCache read = read_flight_cache(file);
  EXPECT_EQ(read.version, kFlightCacheVersion);
  EXPECT_EQ(read.identity, written.identity);
  EXPECT_TRUE(read.flock);
  ASSERT_EQ(read.members.size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    const FlightCacheMember& a = written.members[m];
    const FlightCacheMember& b = read.members[m];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.scale, b.scale);
    EXPECT_EQ(a.tint, b.tint);
    EXPECT_EQ(a.track.fps, b.track.fps);
    EXPECT_EQ(a.track.time_scale, b.track.time_scale);
    EXPECT_EQ(a.track.path_interval_s, b.track.path_interval_s);
    EXPECT_EQ(a.track.path_m, b.track.path_m);
    ASSERT_EQ(a.track.poses.size(), b.track.poses.size());
    for (std::size_t i = 0; i < a.track.poses.size(); ++i) {
      expect_same_pose(a.track.poses[i], b.track.poses[i]);
      ASSERT_EQ(b.track.shutter_samples[i].size(), 3u);
      for (std::size_t j = 0; j < 3; ++j)
        expect_same_pose(a.track.shutter_samples[i][j], b.track.shutter_samples[i][j]);
    }
  }
  // 21 numbers a pose: 200 butterflies x 1201 frames fit in 50 MB.
  EXPECT_EQ(flight_cache_pose_bytes(), 168u);
  EXPECT_LT(200.0 * 1201 * flight_cache_pose_bytes(), 50e6);
}

std::vector<char> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::vector<char>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string error_reading(const fs::path& file) {
  try {
    read_flight_cache(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FlightCache, ATruncatedCacheIsRefusedWhereverItIsCut) {
  const fs::path whole = scratch("whole.cache");
  write_flight_cache(sample_cache(), whole);
  const std::vector<char> bytes = bytes_of(whole);
  const fs::path cut = scratch("cut.cache");
  for (std::size_t n : {std::size_t{0}, std::size_t{10}, std::size_t{30}, bytes.size() / 2,
                        bytes.size() - 5, bytes.size() - 1}) {
    write_bytes(cut,
                std::vector<char>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n)));
    const std::string what = error_reading(cut);
    EXPECT_NE(what.find(cut.string()), std::string::npos) << n << ": " << what;
    EXPECT_NE(what.find("not a usable papilio flight cache"), std::string::npos)
        << n << ": " << what;
  }
  std::vector<char> longer = bytes;
  longer.push_back('x');
  write_bytes(cut, longer);
  EXPECT_NE(error_reading(cut).find("1 bytes after its end"), std::string::npos)
      << error_reading(cut);
}

TEST(FlightCache, AFlippedBitOrButterfliesOfOtherFramesAreRefused) {
  const fs::path file = scratch("flipped.cache");
  write_flight_cache(sample_cache(), file);
  std::vector<char> bytes = bytes_of(file);
  bytes[bytes.size() / 2] ^= 0x10;  // inside a pose
  write_bytes(file, bytes);
  EXPECT_NE(error_reading(file).find("checksum does not match"), std::string::npos)
      << error_reading(file);
  FlightCache uneven = sample_cache();
  uneven.members.back().track.poses.pop_back();
  write_flight_cache(uneven, file);
  EXPECT_NE(error_reading(file).find("butterfly 1 holds other frames than the first"),
            std::string::npos)
      << error_reading(file);
  FlightCache zero_rate = sample_cache();
  zero_rate.members.front().track.path_interval_s = 0;
  write_flight_cache(zero_rate, file);
  EXPECT_NE(error_reading(file).find("not finite and positive"), std::string::npos)
      << error_reading(file);
}

TEST(FlightCache, AnotherVersionOrAnotherFileIsRefusedByName) {
  const fs::path file = scratch("version.cache");
  FlightCache c = sample_cache();
  c.version = 7;
  write_flight_cache(c, file);
  const std::string what = error_reading(file);
  EXPECT_NE(what.find("format version 7; this papilio reads version 1"), std::string::npos) << what;
  write_bytes(file, {'P', 'N', 'G', '\n', 'n', 'o', 't', ' ', 'a', ' ', 'c',
                     'a', 'c', 'h', 'e',  ' ', 'a', 't', ' ', 'a', 'l', 'l'});
  EXPECT_NE(error_reading(file).find("does not start as one"), std::string::npos);
  EXPECT_NE(error_reading(scratch("missing.cache")).find("cannot read the flight cache"),
            std::string::npos);
}

TEST(FlightCache, CountsPastTheirBoundsAreRefusedBeforeAnythingIsAllocated) {
  const fs::path file = scratch("counts.cache");
  write_flight_cache(sample_cache(), file);
  std::vector<char> bytes = bytes_of(file);
  // The first member's pose count sits after the magic (21), version (4),
  // header (4 + text), flock (1), member count (8), name (4 + 10), scale
  // (8), tint (12), fps, time scale and first frame (24).
  std::size_t text = 0;
  for (const std::string& line : sample_cache().identity) text += line.size() + 1;
  const std::size_t at = 21 + 4 + 4 + text + 1 + 8 + 4 + 10 + 8 + 12 + 24;
  const std::uint64_t huge = 1'000'000;  // within the bound, far past the file
  std::memcpy(bytes.data() + at, &huge, sizeof huge);
  write_bytes(file, bytes);
  EXPECT_NE(error_reading(file).find("truncated: 1000000 poses do not fit"), std::string::npos)
      << error_reading(file);
  const std::uint64_t past = 5'000'000;
  std::memcpy(bytes.data() + at, &past, sizeof past);
  write_bytes(file, bytes);
  EXPECT_NE(error_reading(file).find("5000000 poses (1 to 1000002)"), std::string::npos)
      << error_reading(file);
}

}  // namespace
}  // namespace papilio::io
