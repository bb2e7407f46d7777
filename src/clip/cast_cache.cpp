#include "clip/cast_cache.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <set>

#include "base/input_error.h"
#include "clip/bound_model.h"
#include "clip/cast.h"
#include "clip/flight.h"
#include "clip/scene_set.h"
#include "io/file/digest.h"
#include "io/file/number_text.h"

namespace papilio::clip {

namespace {

// A file's digest (io/file/digest.h), as hex.
std::string digest_of_file(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw InputError(what + " " + file.string() +
                     ": cannot be read to check the flight cache against it");
  io::Fnv1a64 digest;
  std::array<std::uint8_t, 1 << 16> buffer;
  while (in) {
    in.read(reinterpret_cast<char*>(buffer.data()), buffer.size());
    digest.add({buffer.data(), static_cast<std::size_t>(in.gcount())});
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(digest.value()));
  return text;
}

std::string number(double v) {
  std::string s;
  io::append_number(s, v);
  return s;
}

// The keys the poses' times depend on, and their values: compared by value,
// not as the overrides that set them.
std::vector<std::pair<std::string, std::string>> timing_values(const io::RenderConfig& rc) {
  return {{"render.fps", number(rc.fps)},
          {"render.time_scale", number(rc.time_scale)},
          {"render.motion_blur_samples", std::to_string(rc.motion_blur_samples)},
          {"render.shutter_fraction", number(rc.shutter_fraction)},
          {"render.pitch_smoothing_s", number(rc.pitch_smoothing_s)}};
}

std::string trimmed(std::string s) {
  const auto first = s.find_first_not_of(" \t");
  const auto last = s.find_last_not_of(" \t");
  return first == std::string::npos ? "" : s.substr(first, last - first + 1);
}

}  // namespace

bool look_only_key(const std::string& key) {
  static const std::set<std::string> look = {"render.width_px",
                                             "render.height_px",
                                             "render.msaa",
                                             "render.video_crf",
                                             "render.transparent",
                                             "render.output",
                                             "render.passes",
                                             "render.exr_compression",
                                             "render.tone_curve",
                                             "render.exposure_ev",
                                             "environment.ground_tile_m",
                                             "environment.style",
                                             "environment.seed",
                                             "environment.shadows",
                                             "environment.sun_direction",
                                             "environment.sun_intensity"};
  return look.count(key) > 0 || key.rfind("camera.", 0) == 0;
}

std::vector<std::string> cache_identity(const io::SceneConfig& scene, const SceneSource& source,
                                        const std::string& controls_file, bool allow_misses) {
  std::vector<std::string> lines;
  // A cache holds the poses this build flies: another build may fly others.
  lines.push_back(std::string("papilio ") + PAPILIO_VERSION);
  lines.push_back("scene " + (source.scene_file.empty()
                                  ? std::string("default")
                                  : digest_of_file(source.scene_file, "the scene")));
  const auto timing = timing_values(scene.render);
  for (const std::string& o : source.overrides) {
    const std::string key = trimmed(o.substr(0, o.find('=')));
    const bool timed =
        std::any_of(timing.begin(), timing.end(), [&](const auto& t) { return t.first == key; });
    if (look_only_key(key) || timed) continue;
    // One line each, whatever a value holds.
    std::string line = "set " + o;
    for (std::size_t at = 0; (at = line.find('\n', at)) != std::string::npos; at += 2)
      line.replace(at, 1, "\\n");
    lines.push_back(line);
  }
  lines.push_back("model " + digest_of_file(model_path(scene), "the model"));
  for (const io::ButterflyInstance& b : scene.instances)
    if (!b.model_file.empty())
      lines.push_back("instance_model " +
                      digest_of_file(instance_model_path(scene, b), "an instance's model"));
  if (!scene.set.file.empty())
    lines.push_back("set_file " + digest_of_file(set_path(scene), "the set"));
  if (!scene.path_guide_file.empty())
    lines.push_back("guide " +
                    digest_of_file(io::beside_scene(scene, scene.path_guide_file), "the guide"));
  if (!scene.wind_file.empty())
    lines.push_back("wind " + digest_of_file(io::beside_scene(scene, scene.wind_file), "the wind"));
  if (!controls_file.empty())
    lines.push_back("controls " + digest_of_file(controls_file, "the control schedule"));
  for (const auto& [key, value] : timing) lines.push_back(key + " " + value);
  lines.push_back(std::string("allow_misses ") + (allow_misses ? "yes" : "no"));
  return lines;
}

namespace {

// What a line is about: "set flock.count" for an override, else the words
// before its value ("render.fps", "model").
std::string line_key(const std::string& line) {
  if (line.rfind("set ", 0) == 0) return line.substr(0, line.find('='));
  return line.substr(0, line.rfind(' '));
}

std::string line_value(const std::string& line) {
  if (line.rfind("set ", 0) == 0) return line.substr(line.find('=') + 1);
  return line.substr(line.rfind(' ') + 1);
}

bool has_key(const std::vector<std::string>& lines, const std::string& key) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return line_key(l) == key; });
}

}  // namespace

void check_cache_identity(const std::vector<std::string>& cached,
                          const std::vector<std::string>& now, const std::filesystem::path& file) {
  if (cached == now) return;
  const std::string head = file.string() + ": this flight cache was made for another run: ";
  const std::string tail =
      "; remake it with `papilio simulate --cache` for this scene and settings";
  std::size_t i = 0;
  while (i < cached.size() && i < now.size() && cached[i] == now[i]) ++i;
  const std::string* was = i < cached.size() ? &cached[i] : nullptr;
  const std::string* is = i < now.size() ? &now[i] : nullptr;
  if (was && is && line_key(*was) == line_key(*is)) {
    const std::string key = line_key(*is);
    if (key == "scene")
      throw InputError(head + "the scene file is not the one it was made from (digest " +
                       line_value(*was) + " then, " + line_value(*is) + " now)" + tail);
    const std::string name = key.rfind("set ", 0) == 0 ? key.substr(4) : key;
    throw InputError(head + name + " was " + line_value(*was) + ", now " + line_value(*is) + tail);
  }
  if (is && !has_key(cached, line_key(*is)))
    throw InputError(head + "this run adds '" + *is + "'" + tail);
  if (was && !has_key(now, line_key(*was)))
    throw InputError(head + "it was made with '" + *was + "', which this run lacks" + tail);
  throw InputError(head + "it was made with '" + (was ? *was : std::string("nothing more")) +
                   "' where this run has '" + (is ? *is : std::string("nothing more")) + "'" +
                   tail);
}

io::FlightCache make_flight_cache(const Clip& clip, std::vector<std::string> identity) {
  io::FlightCache cache;
  cache.identity = std::move(identity);
  cache.flock = clip.cast.flock;
  for (const scene::CastMember& m : clip.cast.members)
    cache.members.push_back({m.name, m.scale, m.tint, m.track});
  return cache;
}

namespace {

// Poses [first, last] of a cached track (frames first_frame + i).
anim::Track slice(const anim::Track& t, std::int64_t first, std::int64_t last) {
  anim::Track s;
  s.fps = t.fps;
  s.time_scale = t.time_scale;
  s.first_frame = first;
  const auto a = static_cast<std::size_t>(first - t.first_frame);
  const auto b = static_cast<std::size_t>(last - t.first_frame) + 1;
  s.poses.assign(t.poses.begin() + static_cast<std::ptrdiff_t>(a),
                 t.poses.begin() + static_cast<std::ptrdiff_t>(b));
  if (!t.shutter_samples.empty())
    s.shutter_samples.assign(t.shutter_samples.begin() + static_cast<std::ptrdiff_t>(a),
                             t.shutter_samples.begin() + static_cast<std::ptrdiff_t>(b));
  s.path_interval_s = t.path_interval_s;
  s.path_m = t.path_m;
  return s;
}

}  // namespace

Clip clip_from_cache(const io::SceneConfig& scene, const ClipRequest& request,
                     const io::FlightCache& cache) {
  Clip clip;
  clip.bound = load_bound_model(scene);
  clip.flight = physics::make_flight_model(scene_flight_params(scene, &clip.bound));
  const anim::Track& cached = cache.members.front().track;
  // The cache holds the whole clip, frame 0 on.
  const auto count = static_cast<std::int64_t>(cached.poses.size());
  clip.frames = frames_asked(request, count);
  if (request.check) request.check({clip.flight, clip.frames, clip.bound});
  const auto [first, last] = baked_span(request, clip.frames, count);
  std::vector<scene::CastMember> members;
  for (const io::FlightCacheMember& m : cache.members) {
    if (m.track.first_frame != 0 || static_cast<std::int64_t>(m.track.poses.size()) != count)
      throw InputError("the flight cache's butterflies do not all hold the same frames");
    scene::CastMember member;
    member.name = m.name;
    member.scale = m.scale;
    member.tint = m.tint;
    member.track = slice(m.track, first, last);
    if (!request.motion_blur) member.track.shutter_samples.clear();
    members.push_back(std::move(member));
  }
  clip.cast = cache.flock ? scene::flock_cast(std::move(members))
                          : scene::single_cast(std::move(members.front().track));
  finish_clip(scene, request, request.with_set ? load_scene_set(scene) : SceneSet{}, clip);
  return clip;
}

}  // namespace papilio::clip
