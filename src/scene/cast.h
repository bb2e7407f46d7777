#pragma once
// The butterflies a clip shows (docs/flocks.md): one, or a flock's members,
// each with its own baked track, size and tint, and the track the cameras
// follow: the one butterfly's own, or the flock's mean.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include <optional>
#include "anim/track.h"
#include "scene/draw_list.h"

#include "scene/frame_builder.h"
#include "scene/model.h"

namespace papilio::scene {

struct CastMember {
  std::string name;  // "butterfly", or a flock's "flock_0007": node and matte names
  anim::Track track;
  double scale = 1;  // geometric size, the model's = 1
  glm::vec3 tint{1.0f};
  // Its own model's nodes, in a model holding several (model_merge.h); unset:
  // the scene's binding.
  std::optional<ModelBinding> binding;
  const ModelBinding& binding_or(const ModelBinding& scene_binding) const {
    return binding ? *binding : scene_binding;
  }
};

struct Cast {
  std::vector<CastMember> members;
  anim::Track flock_mean;  // a flock's: what its cameras follow (empty for one butterfly)
  bool flock = false;      // members came from [flock] (named, sized and tinted each)
  // What the cameras frame and follow: the flock's mean, or the one butterfly's own.
  const anim::Track& camera() const { return flock ? flock_mean : members.front().track; }
};

// One butterfly: the camera follows its own track.
Cast single_cast(anim::Track track);

// A flock's members; the camera follows their mean (position and beat means,
// per frame and per shutter sample; time and heading from the first). Every
// track must cover the same frames.
Cast flock_cast(std::vector<CastMember> members);

// A flock member's tint: brightness within 1 ± variation and a warm-cool
// shift of half that, drawn from its own stream of `seed`.
glm::vec3 flock_tint(std::uint64_t seed, std::size_t member, double variation);

// Frame `index` of the cast's tracks: the frame's own poses (sub < 0) or
// shutter sample `sub`; the camera on the frame's own pose. One butterfly
// gives build_frame's list exactly.
FrameDrawList build_cast_frame(const Model& model, const ModelBinding& binding, const Cast& cast,
                               std::size_t index, int sub, const FrameSettings& settings);

}  // namespace papilio::scene
