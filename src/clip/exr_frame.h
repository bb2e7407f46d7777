#pragma once
// One rendered frame as a multi-layer EXR (docs/outputs.md): the linear
// premultiplied beauty R,G,B,A (half), Z (camera distance in metres, float),
// motion.u, motion.v (pixels to the next frame, x right, y up; half),
// Vector.X..W (Blender's: pixels from the previous frame, then to the next;
// half) and CryptoObject00..02 (float) with its manifest, and the camera in
// the header.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "base/linear_image.h"
#include "io/exr/exr_encoder.h"
#include "io/scene/scene_config.h"
#include "render/renderer.h"
#include "scene/draw_list.h"

namespace papilio::clip {

// The matte names: the bound nodes' names (as a DCC shows them), the set's
// node names and "ground". A flock's butterflies each have their own:
// "flock_0007/" before the node's name.
struct MatteNames {
  std::string body, left_wing, right_wing, ground = "ground";
  std::vector<std::string> butterflies;  // a flock's member names; empty: one butterfly
  std::vector<std::string> set_nodes;    // SceneSet::node_names, by DrawItem::set_node
  std::vector<std::string> all() const;
};

struct ExrFrameData {
  io::RenderPasses passes;
  LinearImage beauty;                      // when passes.beauty
  std::optional<render::DataPasses> data;  // when depth, motion or cryptomatte
  scene::CameraView camera;
  double sensor_height_mm = 24;
  MatteNames mattes;
};

// What the data passes need beyond `now`: where its items and camera are in
// `previous` and `next` (the frames 1/fps earlier and later: same model, so
// the same items in order).
render::DataPassInput data_pass_input(const scene::FrameDrawList& previous,
                                      const scene::FrameDrawList& now,
                                      const scene::FrameDrawList& next, const MatteNames& mattes);

std::vector<std::uint8_t> encode_exr_frame(const ExrFrameData& frame,
                                           io::ExrCompression compression);

}  // namespace papilio::clip
