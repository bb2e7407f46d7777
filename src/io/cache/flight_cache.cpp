#include "io/cache/flight_cache.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string_view>

#include "base/input_error.h"
#include "io/file/atomic_file.h"
#include "io/file/digest.h"

namespace papilio::io {

namespace {

static_assert(std::endian::native == std::endian::little,
              "the cache holds little-endian numbers as they are in memory");

constexpr std::string_view kMagic = "papilio flight cache\n";
constexpr std::string_view kEnd = "end\n";

// The digest of the body (header to the last pose): a flipped bit in a copy
// is caught, not drawn.
std::uint64_t body_checksum(const std::uint8_t* data, std::size_t n) {
  Fnv1a64 digest;
  digest.add({data, n});
  return digest.value();
}

constexpr std::size_t kPoseDoubles = 21;
constexpr std::uint64_t kMaxPoses = 1'000'002;         // a clip's frames and two neighbours
constexpr std::uint32_t kMaxShutterSamples = 64;       // render.motion_blur_samples' bound
constexpr std::uint64_t kMaxPathPoints = 500'000'000;  // bounded again by the file's size

class ByteWriter {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const std::uint8_t*>(data);
    out_.insert(out_.end(), p, p + n);
  }
  template <typename T>
  void number(T value) {
    bytes(&value, sizeof value);
  }
  void text(std::string_view s) {
    number(static_cast<std::uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  std::vector<std::uint8_t>& data() { return out_; }

 private:
  std::vector<std::uint8_t> out_;
};

// Every read checked against the end: a short file is "truncated", never a
// read past the buffer.
class ByteReader {
 public:
  ByteReader(const std::vector<std::uint8_t>& data, const std::filesystem::path& file)
      : data_(data), file_(file) {}
  void bytes(void* out, std::size_t n) {
    need(n);
    std::memcpy(out, data_.data() + at_, n);
    at_ += n;
  }
  template <typename T>
  T number() {
    T value;
    bytes(&value, sizeof value);
    return value;
  }
  std::string text(std::size_t max_bytes, const char* what) {
    const auto n = number<std::uint32_t>();
    if (n > max_bytes)
      fail(std::string(what) + " of " + std::to_string(n) + " bytes (at most " +
           std::to_string(max_bytes) + ")");
    std::string s(n, '\0');
    bytes(s.data(), n);
    return s;
  }
  // Room for `count` items of `size` bytes each, before anything is allocated.
  void need_items(std::uint64_t count, std::size_t size, const char* what) {
    if (count > (data_.size() - at_) / size)
      fail("truncated: " + std::to_string(count) + " " + what + " do not fit in the " +
           std::to_string(data_.size() - at_) + " bytes left");
  }
  void skip(std::size_t n) {
    need(n);
    at_ += n;
  }
  std::size_t left() const { return data_.size() - at_; }
  std::size_t at() const { return at_; }
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(file_.string() + ": not a usable papilio flight cache: " + why +
                     " (remake it with `papilio simulate --cache`)");
  }

 private:
  void need(std::size_t n) {
    if (n > data_.size() - at_) fail("truncated at byte " + std::to_string(data_.size()));
  }
  const std::vector<std::uint8_t>& data_;
  const std::filesystem::path& file_;
  std::size_t at_ = 0;
};

void write_pose(ByteWriter& w, const anim::Pose& p) {
  const double values[kPoseDoubles] = {p.t_s,
                                       p.state.y_m,
                                       p.state.z_m,
                                       p.state.vy_m_s,
                                       p.state.vz_m_s,
                                       p.state.x_m,
                                       p.state.vx_m_s,
                                       p.state.heading_rad,
                                       p.body_pitch_rad,
                                       p.forces.stroke.theta_rad,
                                       p.forces.stroke.omega_rad_s,
                                       p.forces.stroke.phi_rad,
                                       p.forces.stroke.bank_rad,
                                       p.forces.fy_n,
                                       p.forces.fz_n,
                                       p.beat_mean_position_m.x,
                                       p.beat_mean_position_m.y,
                                       p.beat_mean_position_m.z,
                                       p.beat_mean_velocity_m_s.x,
                                       p.beat_mean_velocity_m_s.y,
                                       p.beat_mean_velocity_m_s.z};
  w.bytes(values, sizeof values);
}

// As anim's pose_at fills a pose from these (bake.cpp): the copies are the same doubles.
anim::Pose read_pose(ByteReader& r) {
  double v[kPoseDoubles];
  r.bytes(v, sizeof v);
  anim::Pose p;
  p.t_s = v[0];
  p.state = {v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
  p.body_pitch_rad = v[8];
  p.forces.stroke = {v[9], v[10], v[11], v[12]};
  p.forces.fy_n = v[13];
  p.forces.fz_n = v[14];
  p.beat_mean_position_m = {v[15], v[16], v[17]};
  p.beat_mean_velocity_m_s = {v[18], v[19], v[20]};
  p.body_position_m = {p.state.x_m, p.state.y_m, p.state.z_m};
  p.body_heading_rad = p.state.heading_rad;
  p.body_bank_rad = p.forces.stroke.bank_rad;
  p.wing_theta_rad = p.forces.stroke.theta_rad;
  return p;
}

}  // namespace

std::size_t flight_cache_pose_bytes() { return kPoseDoubles * sizeof(double); }

void write_flight_cache(const FlightCache& cache, const std::filesystem::path& file) {
  ByteWriter w;
  w.bytes(kMagic.data(), kMagic.size());
  w.number(cache.version);
  const std::size_t body = w.data().size();
  std::string header;
  for (const std::string& line : cache.identity) header += line + "\n";
  w.text(header);
  w.number(static_cast<std::uint8_t>(cache.flock ? 1 : 0));
  w.number(static_cast<std::uint64_t>(cache.members.size()));
  for (const FlightCacheMember& m : cache.members) {
    const anim::Track& t = m.track;
    w.text(m.name);
    w.number(m.scale);
    w.number(m.tint.x), w.number(m.tint.y), w.number(m.tint.z);
    w.number(t.fps), w.number(t.time_scale), w.number(t.first_frame);
    w.number(static_cast<std::uint64_t>(t.poses.size()));
    const auto shutter = static_cast<std::uint32_t>(
        t.shutter_samples.empty() ? 0 : t.shutter_samples.front().size());
    w.number(shutter);
    w.number(t.path_interval_s);
    w.number(static_cast<std::uint64_t>(t.path_m.size()));
    for (const anim::Pose& p : t.poses) write_pose(w, p);
    for (const auto& frame : t.shutter_samples)
      for (const anim::Pose& p : frame) write_pose(w, p);
    for (const glm::dvec3& q : t.path_m) w.number(q.x), w.number(q.y), w.number(q.z);
  }
  w.number(body_checksum(w.data().data() + body, w.data().size() - body));
  w.bytes(kEnd.data(), kEnd.size());
  write_file_atomically(file, w.data());
}

FlightCache read_flight_cache(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(file.string() +
                     ": cannot read the flight cache (missing, or not readable); make one with "
                     "`papilio simulate --scene S --cache FILE`");
  // The magic before the rest is read: a video given by mistake is refused
  // from its first bytes, not read whole.
  constexpr std::size_t kLead = kMagic.size() + sizeof(std::uint32_t);
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg()));
  in.seekg(0, std::ios::beg);
  std::vector<std::uint8_t> data(std::min(size, kLead));
  in.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size()));
  {
    ByteReader lead(data, file);
    if (data.size() < kMagic.size()) lead.fail("too short to be one");
    std::string magic(kMagic.size(), '\0');
    lead.bytes(magic.data(), magic.size());
    if (magic != kMagic) lead.fail("it does not start as one");
  }
  data.resize(size);
  if (size > kLead && !in.read(reinterpret_cast<char*>(data.data() + kLead),
                               static_cast<std::streamsize>(size - kLead)))
    throw InputError(file.string() + ": cannot read the flight cache's " + std::to_string(size) +
                     " bytes");
  ByteReader r(data, file);
  r.skip(kMagic.size());  // checked above
  FlightCache cache;
  cache.version = r.number<std::uint32_t>();
  if (cache.version != kFlightCacheVersion)
    r.fail("format version " + std::to_string(cache.version) + "; this papilio reads version " +
           std::to_string(kFlightCacheVersion));
  const std::size_t body = r.at();
  const std::string header = r.text(kMaxCacheHeaderBytes, "a header");
  for (std::size_t start = 0; start < header.size();) {
    const std::size_t end = header.find('\n', start);
    if (end == std::string::npos) r.fail("its header's last line is not ended");
    cache.identity.push_back(header.substr(start, end - start));
    start = end + 1;
  }
  cache.flock = r.number<std::uint8_t>() != 0;
  const auto members = r.number<std::uint64_t>();
  if (members == 0 || members > kMaxCacheMembers)
    r.fail(std::to_string(members) + " butterflies (1 to " + std::to_string(kMaxCacheMembers) +
           ")");
  cache.members.reserve(static_cast<std::size_t>(members));
  for (std::uint64_t k = 0; k < members; ++k) {
    FlightCacheMember m;
    m.name = r.text(kMaxCacheNameBytes, "a butterfly's name");
    m.scale = r.number<double>();
    m.tint.x = r.number<float>(), m.tint.y = r.number<float>(), m.tint.z = r.number<float>();
    anim::Track& t = m.track;
    t.fps = r.number<double>();
    t.time_scale = r.number<double>();
    t.first_frame = r.number<std::int64_t>();
    const auto poses = r.number<std::uint64_t>();
    const auto shutter = r.number<std::uint32_t>();
    t.path_interval_s = r.number<double>();
    const auto path_points = r.number<std::uint64_t>();
    if (poses == 0 || poses > kMaxPoses)
      r.fail("butterfly " + std::to_string(k) + " has " + std::to_string(poses) + " poses (1 to " +
             std::to_string(kMaxPoses) + ")");
    if (shutter > kMaxShutterSamples)
      r.fail(std::to_string(shutter) + " shutter samples a frame (at most " +
             std::to_string(kMaxShutterSamples) + ")");
    if (path_points > kMaxPathPoints) r.fail(std::to_string(path_points) + " path points");
    if (!(t.fps > 0) || !std::isfinite(t.fps) || !(t.time_scale > 0) ||
        !std::isfinite(t.time_scale) || t.first_frame < 0 || !(t.path_interval_s > 0) ||
        !std::isfinite(t.path_interval_s) || !std::isfinite(m.scale))
      r.fail("butterfly " + std::to_string(k) + "'s rates or sizes are not finite and positive");
    if (!cache.members.empty() &&
        (poses != cache.members.front().track.poses.size() ||
         shutter != (cache.members.front().track.shutter_samples.empty()
                         ? 0
                         : cache.members.front().track.shutter_samples.front().size()) ||
         t.first_frame != cache.members.front().track.first_frame))
      r.fail("butterfly " + std::to_string(k) + " holds other frames than the first");
    r.need_items(poses * (1 + std::uint64_t{shutter}), flight_cache_pose_bytes(), "poses");
    t.poses.reserve(static_cast<std::size_t>(poses));
    for (std::uint64_t i = 0; i < poses; ++i) t.poses.push_back(read_pose(r));
    if (shutter > 0) {
      t.shutter_samples.resize(static_cast<std::size_t>(poses));
      for (auto& frame : t.shutter_samples) {
        frame.reserve(shutter);
        for (std::uint32_t j = 0; j < shutter; ++j) frame.push_back(read_pose(r));
      }
    }
    r.need_items(path_points, 3 * sizeof(double), "path points");
    t.path_m.reserve(static_cast<std::size_t>(path_points));
    for (std::uint64_t i = 0; i < path_points; ++i) {
      const double x = r.number<double>(), y = r.number<double>(), z = r.number<double>();
      t.path_m.push_back({x, y, z});
    }
    cache.members.push_back(std::move(m));
  }
  const std::size_t body_end = r.at();
  const auto checksum = r.number<std::uint64_t>();
  if (checksum != body_checksum(data.data() + body, body_end - body))
    r.fail("its checksum does not match its contents (damaged in a copy?)");
  std::string end(kEnd.size(), '\0');
  r.bytes(end.data(), end.size());
  if (end != kEnd) r.fail("it does not end as one");
  if (r.left() != 0) r.fail(std::to_string(r.left()) + " bytes after its end");
  return cache;
}

}  // namespace papilio::io
