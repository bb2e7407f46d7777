#pragma once
// What Renderer::render_data() takes and gives (renderer.h): the EXR passes
// beside the beauty, and the frame's motion and matte ids they are drawn
// from. On their own so that the data pass (data_pass.h) reads them without
// including the renderer that owns it.

#include <vector>

#include <glm/glm.hpp>

#include "base/linear_image.h"

namespace papilio::render {

// The EXR passes beside the beauty, one sample per pixel except the mattes.
struct DataPasses {
  // Per pixel: camera distance (m; 1e10 where nothing is hit, as Blender's
  // Z), screen motion to the next frame (px, x right, y up), unused.
  LinearImage depth_motion;
  // Per pixel: screen motion from the previous frame (px), unused, unused.
  LinearImage previous_motion;
  // Cryptomatte ranks 0..5 as (id float, coverage), highest coverage first,
  // coverage from the MSAA samples: ranks 2k and 2k+1 in mattes[k] (RGBA).
  LinearImage mattes[3];
};

// Where the frame's items and camera are one frame later and one earlier
// (motion vectors), and each item's matte id (io/exr/cryptomatte.h's float
// of its name's hash).
struct DataPassInput {
  bool distance_and_motion = true;  // read back depth_motion
  bool previous_motion = false;     // read back previous_motion
  bool mattes = true;               // read back mattes (and draw at every MSAA sample)
  glm::mat4 next_world_to_clip{1.0f};
  std::vector<glm::mat4> next_model_to_world;  // one per frame item
  glm::mat4 previous_world_to_clip{1.0f};
  std::vector<glm::mat4> previous_model_to_world;  // one per frame item
  std::vector<float> item_matte_id;                // one per frame item
  float ground_matte_id = 0.0f;
};

}  // namespace papilio::render
