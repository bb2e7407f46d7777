#include "clip/exr_frame.h"

#include <cmath>
#include <unordered_set>

#include "io/exr/cryptomatte.h"

namespace papilio::clip {
namespace {

const std::string& part_name(const MatteNames& m, scene::ModelPart part) {
  switch (part) {
    case scene::ModelPart::left_wing:
      return m.left_wing;
    case scene::ModelPart::right_wing:
      return m.right_wing;
    case scene::ModelPart::body:
    case scene::ModelPart::set:
      break;
  }
  return m.body;
}

std::string name_of(const MatteNames& m, const scene::DrawItem& item) {
  if (item.part == scene::ModelPart::set)
    return m.set_nodes.at(static_cast<std::size_t>(item.set_node));
  const std::string& part = part_name(m, item.part);
  if (m.butterflies.empty()) return part;
  return m.butterflies[static_cast<std::size_t>(item.butterfly)] + "/" + part;
}

float matte_id(const std::string& name) { return io::cryptomatte_id_float(io::murmur3_32(name)); }

}  // namespace

std::vector<std::string> MatteNames::all() const {
  std::vector<std::string> names;
  if (butterflies.empty()) names = {body, left_wing, right_wing};
  for (const std::string& b : butterflies)
    for (const std::string* part : {&body, &left_wing, &right_wing})
      names.push_back(b + "/" + *part);
  names.insert(names.end(), set_nodes.begin(), set_nodes.end());
  names.push_back(ground);
  // A set's node may share a name with a part or the ground: one matte, one manifest key.
  std::unordered_set<std::string> seen;
  std::erase_if(names, [&seen](const std::string& n) { return !seen.insert(n).second; });
  return names;
}

render::DataPassInput data_pass_input(const scene::FrameDrawList& previous,
                                      const scene::FrameDrawList& now,
                                      const scene::FrameDrawList& next, const MatteNames& mattes) {
  render::DataPassInput in;
  in.next_world_to_clip = next.camera.projection * next.camera.view;
  in.previous_world_to_clip = previous.camera.projection * previous.camera.view;
  auto at = [&now](const scene::FrameDrawList& other, std::size_t i) {
    return i < other.items.size() ? other.items[i].model_to_world : now.items[i].model_to_world;
  };
  for (std::size_t i = 0; i < now.items.size(); ++i) {
    in.next_model_to_world.push_back(at(next, i));
    in.previous_model_to_world.push_back(at(previous, i));
    in.item_matte_id.push_back(matte_id(name_of(mattes, now.items[i])));
  }
  in.ground_matte_id = matte_id(mattes.ground);
  in.distance_and_motion = true;
  in.mattes = true;
  return in;
}

std::vector<std::uint8_t> encode_exr_frame(const ExrFrameData& f, io::ExrCompression compression) {
  io::ExrFrame exr;
  const LinearImage& size = f.passes.beauty ? f.beauty
                            : f.passes.depth || f.passes.motion || f.passes.vector
                                ? f.data->depth_motion
                                : f.data->mattes[0];
  exr.width = size.width;
  exr.height = size.height;
  if (f.passes.beauty) {
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
      exr.channels.push_back({names[c], false, f.beauty.values.data() + c, 4});
  }
  if (f.data) {
    const float* dm = f.data->depth_motion.values.data();  // empty unless depth or motion
    // Z as float: half's 11 bits would step by 2 mm at 4 m.
    if (f.passes.depth) exr.channels.push_back({"Z", true, dm, 4});
    if (f.passes.motion) {
      exr.channels.push_back({"motion.u", false, dm + 1, 4});
      exr.channels.push_back({"motion.v", false, dm + 2, 4});
    }
    if (f.passes.vector) {
      // Blender's layout (EEVEE's velocity pass): X, Y from the previous
      // frame to this one, Z, W from this one to the next.
      const float* previous = f.data->previous_motion.values.data();
      exr.channels.push_back({"Vector.X", false, previous, 4});
      exr.channels.push_back({"Vector.Y", false, previous + 1, 4});
      exr.channels.push_back({"Vector.Z", false, dm + 1, 4});
      exr.channels.push_back({"Vector.W", false, dm + 2, 4});
    }
    if (f.passes.cryptomatte) {
      const char* rgba[4] = {"R", "G", "B", "A"};
      for (int layer = 0; layer < 3; ++layer)
        for (int c = 0; c < 4; ++c)
          exr.channels.push_back({"CryptoObject0" + std::to_string(layer) + "." + rgba[c], true,
                                  f.data->mattes[layer].values.data() + c, 4});
      for (auto& attribute : io::cryptomatte_header("CryptoObject", f.mattes.all()))
        exr.strings.push_back(std::move(attribute));
    }
  }
  // The camera, as the sidecar has it: OpenEXR's standard worldToCamera and
  // worldToNDC, and the lens as a DCC's camera sets it.
  exr.world_to_camera = f.camera.view;
  exr.world_to_ndc = f.camera.projection * f.camera.view;
  const double aspect = static_cast<double>(exr.width) / exr.height;
  const double focal_mm = 0.5 * f.sensor_height_mm / std::tan(0.5 * f.camera.vertical_fov_rad);
  exr.floats.push_back({"focalLength_mm", static_cast<float>(focal_mm)});
  exr.floats.push_back({"apertureHeight_mm", static_cast<float>(f.sensor_height_mm)});
  exr.floats.push_back({"apertureWidth_mm", static_cast<float>(f.sensor_height_mm * aspect)});
  exr.floats.push_back(
      {"verticalFov_deg", static_cast<float>(f.camera.vertical_fov_rad * 57.29577951308232)});
  exr.floats.push_back({"near_m", f.camera.near_m});
  exr.floats.push_back({"far_m", f.camera.far_m});
  return io::encode_exr(exr, compression);
}

}  // namespace papilio::clip
