#include "io/guide/guide_file.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string_view>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/file/csv_table.h"
#include "io/file/text_file.h"
#include "io/file/timed_rows.h"
#include "io/model/model_formats.h"
#include "io/model/model_import.h"
#include "io/model/node_animation.h"
#include "io/model/scene_import.h"

namespace papilio::io {
namespace {

constexpr std::uintmax_t kMaxGuideCsvBytes = std::uintmax_t{256} << 20;
constexpr double kMaxCoordinateM = 1e4;  // as a [[path.waypoint]]'s position_m

// Times need not increase here: the planner says so of any guide, CSV or node.
constexpr TimedRowsFormat kGuideFormat{
    .columns = "a guide has columns t,x,y,z",
    .time_what = "t",
    .value_unit = "",
    .max_time_s = plan::kMaxPathDurationS,
    .max_abs_value = kMaxCoordinateM,
    .max_rows = plan::kMaxGuideKeys,
};

// What read_guide takes, by extension.

constexpr std::string_view kGuideFormats =
    ".csv (columns t,x,y,z), or .glb, .gltf or .fbx (a node's animated translation)";

std::string guide_location(const std::filesystem::path& file, const std::string& node) {
  return file.string() + " node '" + node + "'";
}

}  // namespace

std::vector<plan::GuideKey> parse_guide_csv(std::string_view text, std::string_view source) {
  const std::vector<TimedRow> rows = parse_timed_rows(text, source, kGuideFormat);
  std::vector<plan::GuideKey> keys;
  keys.reserve(rows.size());
  for (const TimedRow& r : rows) keys.push_back({r.t_s, glm::dvec3(r.xyz[0], r.xyz[1], r.xyz[2])});
  return keys;
}

std::vector<plan::GuideKey> read_guide_csv(const std::filesystem::path& file) {
  return parse_guide_csv(read_text_file(file, kMaxGuideCsvBytes, "guide file"), file.string());
}

std::vector<plan::GuideKey> read_guide_node(const std::filesystem::path& file,
                                            const std::string& node_name) {
  check_model_extension(file, "guide file", kDccExtensions);
  check_model_file(file, "guide file");
  // Where a stop request can abandon it: a hostile file may hang assimp.
  const ImportedScene scene = import_scene(file, aiProcess_ValidateDataStructure, "guide file");
  const std::string where = guide_location(file, node_name);
  // The animated nodes, to name them when the asked one is missing or still.
  std::string animated;
  const aiNodeAnim* guide = nullptr;
  const aiAnimation* animation = nullptr;
  for (unsigned a = 0; a < scene->mNumAnimations; ++a)
    for (unsigned c = 0; c < scene->mAnimations[a]->mNumChannels; ++c) {
      const aiNodeAnim* ch = scene->mAnimations[a]->mChannels[c];
      if (ch->mNumPositionKeys > 1 && animated.size() < 400) {
        animated += animated.empty() ? "'" : ", '";
        animated += ch->mNodeName.C_Str();
        animated += '\'';
      }
      if (guide == nullptr && node_name == ch->mNodeName.C_Str() && ch->mNumPositionKeys > 1) {
        guide = ch;
        animation = scene->mAnimations[a];
      }
    }
  if (animated.empty()) animated = "none";
  const aiNode* node = scene->mRootNode->FindNode(node_name.c_str());
  if (node == nullptr)
    throw InputError(where +
                     ": no node of that name (nodes with animated translation: " + animated + ")");
  if (guide == nullptr)
    throw InputError(where +
                     ": the node has no animated translation (at least two keys); nodes "
                     "with animated translation: " +
                     animated);
  if (guide->mNumPositionKeys > plan::kMaxGuideKeys)
    throw InputError(where + ": " + std::to_string(guide->mNumPositionKeys) +
                     " translation keys; at most " + std::to_string(plan::kMaxGuideKeys));
  if (!(animation->mTicksPerSecond > 0) || !std::isfinite(animation->mTicksPerSecond))
    throw InputError(where + ": its animation has no time base (ticks per second)");
  // Before sampling: NaN or backward key times, zero quaternions (the probe's NaN read).
  detail::check_node_keys(*animation, *node, file.string());
  std::vector<plan::GuideKey> keys;
  keys.reserve(guide->mNumPositionKeys);
  for (unsigned i = 0; i < guide->mNumPositionKeys; ++i) {
    if ((i & 0xFFFF) == 0) throw_if_stop_requested();
    const double tick = guide->mPositionKeys[i].mTime;
    const glm::dmat4 world = detail::node_world_at(*node, animation, tick);
    plan::GuideKey k;
    k.t_s = tick / animation->mTicksPerSecond;
    k.position_m = glm::dvec3(world[3]);
    const std::string at = where + " key " + std::to_string(i + 1) + ": ";
    csv_within(k.t_s, 0, plan::kMaxPathDurationS, "t (s)", at);
    for (int c = 0; c < 3; ++c)
      csv_within(k.position_m[c], -kMaxCoordinateM, kMaxCoordinateM, "the position (m)", at);
    keys.push_back(k);
  }
  return keys;
}

std::vector<plan::GuideKey> read_guide(const std::filesystem::path& file, const std::string& node) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".csv") {
    if (!node.empty())
      throw InputError("guide file " + file.string() +
                       ": a CSV guide has no nodes; 'node' is for glTF/FBX guides");
    return read_guide_csv(file);
  }
  if (std::find(kDccExtensions.begin(), kDccExtensions.end(), extension) == kDccExtensions.end())
    throw InputError("guide file " + file.string() + ": a guide's extension is " +
                     std::string(kGuideFormats) + "; got " +
                     (extension.empty() ? std::string("none") : "'" + extension + "'"));
  if (node.empty())
    throw InputError("guide file " + file.string() +
                     ": name the animated node to follow, node = \"Guide\" (a CSV guide, "
                     "columns t,x,y,z, needs none)");
  return read_guide_node(file, node);
}

}  // namespace papilio::io
