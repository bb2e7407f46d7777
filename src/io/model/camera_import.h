#pragma once
// An animated camera read back from a glTF/GLB file, the reverse of export's
// render_camera (animation_export.h): a shot laid out in Blender renders with
// that camera. The node's world transform at each of its keys (through assimp,
// as the guide reader), and the field of view from the glTF camera the node
// carries (assimp 5.2 imports a glTF camera's yfov as yfov x aspect in
// mHorizontalFOV, so the glTF's own number is read).

#include <filesystem>
#include <string>
#include <vector>

#include "scene/camera_rig.h"

namespace papilio::io {

// Key times in the file's seconds (a DCC tool's clip time). InputError naming
// the file and node (and the key, for a bad key: a time that is not finite or
// not ascending, a zero rotation quaternion), and what is allowed;
// Interrupted on a stop request, even inside assimp.
std::vector<scene::CameraKey> read_camera_file(const std::filesystem::path& file,
                                               const std::string& node);

}  // namespace papilio::io
