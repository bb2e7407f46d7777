#include "scene/cast.h"

#include <stdexcept>

#include "physics/seeded_random.h"

namespace papilio::scene {
namespace {

const anim::Pose& pose_of(const anim::Track& track, std::size_t index, int sub) {
  return sub < 0 ? track.poses[index] : track.shutter_samples[index][static_cast<std::size_t>(sub)];
}

// The mean of the members' poses; the rest of the first's.
anim::Pose mean_pose(const std::vector<CastMember>& members, std::size_t index, int sub) {
  anim::Pose mean = pose_of(members.front().track, index, sub);
  glm::dvec3 position(0.0), beat_position(0.0), beat_velocity(0.0);
  for (const CastMember& m : members) {
    const anim::Pose& p = pose_of(m.track, index, sub);
    position += p.body_position_m;
    beat_position += p.beat_mean_position_m;
    beat_velocity += p.beat_mean_velocity_m_s;
  }
  const double n = static_cast<double>(members.size());
  mean.body_position_m = position / n;
  mean.beat_mean_position_m = beat_position / n;
  mean.beat_mean_velocity_m_s = beat_velocity / n;
  return mean;
}

}  // namespace

Cast single_cast(anim::Track track) {
  Cast cast;
  cast.members.push_back({"butterfly", std::move(track), 1.0, glm::vec3(1.0f), std::nullopt});
  return cast;
}

Cast flock_cast(std::vector<CastMember> members) {
  if (members.empty()) throw std::invalid_argument("flock_cast: no members");
  const anim::Track& first = members.front().track;
  for (const CastMember& m : members)
    if (m.track.first_frame != first.first_frame || m.track.poses.size() != first.poses.size() ||
        m.track.shutter_samples.size() != first.shutter_samples.size())
      throw std::invalid_argument("flock_cast: the members' tracks cover different frames");
  Cast cast;
  cast.flock = true;
  anim::Track& camera = cast.flock_mean;
  camera.fps = first.fps;
  camera.time_scale = first.time_scale;
  camera.first_frame = first.first_frame;
  camera.poses.resize(first.poses.size());
  camera.shutter_samples.resize(first.shutter_samples.size());
  for (std::size_t i = 0; i < first.poses.size(); ++i) {
    camera.poses[i] = mean_pose(members, i, -1);
    if (first.shutter_samples.empty()) continue;
    for (std::size_t k = 0; k < first.shutter_samples[i].size(); ++k)
      camera.shutter_samples[i].push_back(mean_pose(members, i, static_cast<int>(k)));
  }
  cast.members = std::move(members);
  return cast;
}

glm::vec3 flock_tint(std::uint64_t seed, std::size_t member, double variation) {
  // A stream apart from physics/flock.cpp's, so tints do not track sizes.
  physics::SeededRandom mix(~seed ^
                            (0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(member) + 1)));
  physics::SeededRandom r(mix.next());
  const double brightness = r.uniform(1.0 - variation, 1.0 + variation);
  const double warmth = r.uniform(-0.5 * variation, 0.5 * variation);
  return glm::vec3(
      glm::dvec3(brightness * (1.0 + warmth), brightness, brightness * (1.0 - warmth)));
}

FrameDrawList build_cast_frame(const Model& model, const ModelBinding& binding, const Cast& cast,
                               std::size_t index, int sub, const FrameSettings& settings) {
  const anim::Pose& camera_pose = cast.camera().poses[index];
  if (!cast.flock) {
    const CastMember& only = cast.members.front();
    return build_frame(model, binding, only.track, pose_of(only.track, index, sub), camera_pose,
                       settings);
  }
  // The camera, lights and shadow focus of the mean; then every member.
  FrameDrawList f = build_frame(model, binding, cast.flock_mean,
                                pose_of(cast.flock_mean, index, sub), camera_pose, settings);
  const std::size_t per_butterfly = f.items.size() - settings.set_items.size();
  f.items.clear();
  f.items.reserve(cast.members.size() * per_butterfly + settings.set_items.size());
  f.far_stand_ins = true;
  for (std::size_t m = 0; m < cast.members.size(); ++m) {
    const CastMember& member = cast.members[m];
    append_butterfly(f, model, member.binding_or(binding), pose_of(member.track, index, sub),
                     member.scale, member.tint, static_cast<int>(m));
  }
  f.items.insert(f.items.end(), settings.set_items.begin(), settings.set_items.end());
  return f;
}

}  // namespace papilio::scene
