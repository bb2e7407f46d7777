#include "io/scene/scene_key_reference.h"

#include <algorithm>
#include <string_view>
#include <vector>

#include "io/scene/scene_keys.h"

namespace papilio::io {
namespace {

struct Section {
  std::string_view name, about;
};

// What each table sets, in the order a scene usually gives them.
constexpr Section kSections[] = {
    {"air",
     "The air the butterfly flies in: MODEL.md's density, drag and gravity, and moving "
     "air ([wind.md](wind.md))."},
    {"butterfly",
     "The body and wings: MODEL.md's table; `wing_shape = \"mesh\"` measures the "
     "model's own wings ([cameras-and-look.md](cameras-and-look.md#your-own-wings))."},
    {"stroke", "The wing beat and the body's tilt per half-stroke (MODEL.md)."},
    {"simulation", "The run: its length and the RK4 step (MODEL.md §6)."},
    {"render",
     "Frames: size, rate, antialiasing, motion blur, exposure and the output "
     "([outputs.md](outputs.md), [cameras-and-look.md](cameras-and-look.md))."},
    {"camera",
     "Where the camera is and what it frames "
     "([cameras-and-look.md](cameras-and-look.md#cameras))."},
    {"environment",
     "The world drawn round the butterfly "
     "([cameras-and-look.md](cameras-and-look.md#environment))."},
    {"model",
     "The butterfly mesh and which of its nodes the animation drives "
     "([cameras-and-look.md](cameras-and-look.md#your-own-butterfly))."},
    {"path", "Where to fly ([planner.md](planner.md))."},
    {"flock", "Many butterflies ([flocks.md](flocks.md))."},
    {"set", "The artist's set, solid to the planner ([set.md](set.md))."},
};

std::string_view section_of(std::string_view key) { return key.substr(0, key.find('.')); }

// The sections in kSections' order, then any other in the table's order.
std::vector<std::string> section_order() {
  std::vector<std::string> order;
  for (const Section& s : kSections) order.emplace_back(s.name);
  for (const SceneKey& k : scene_key_table()) {
    const std::string section(section_of(k.name));
    if (std::find(order.begin(), order.end(), section) == order.end()) order.push_back(section);
  }
  return order;
}

std::string_view about(std::string_view section) {
  for (const Section& s : kSections)
    if (s.name == section) return s.about;
  return {};
}

// A table cell: '|' would end it.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string scene_key_text() {
  std::size_t width = 0;
  for (const SceneKey& k : scene_key_table()) width = std::max(width, k.name.size());
  std::string out;
  for (const std::string& section : section_order())
    for (const SceneKey& k : scene_key_table()) {
      if (section_of(k.name) != section) continue;
      out += k.name + std::string(width + 2 - k.name.size(), ' ') + k.allowed + "\n";
    }
  return out;
}

std::string scene_key_markdown() {
  std::string out =
      "# Scene keys\n\n"
      "<!-- Made by `papilio keys --markdown` from the key table (src/io/scene/scene_keys.cpp);\n"
      "     a test fails when this file differs from it. -->\n\n"
      "Every key a scene file's tables or `--set section.key=value` may set, with what it\n"
      "accepts. A key a scene leaves out keeps papilio's default: MODEL.md's for the model,\n"
      "the paper's flight for the rest. An unknown key is an error naming the nearest one.\n"
      "The `[path]`, `[[path.waypoint]]` and `[[butterfly_instance]]` tables are described\n"
      "in [planner.md](planner.md) and [flocks.md](flocks.md).\n";
  for (const std::string& section : section_order()) {
    std::string rows;
    for (const SceneKey& k : scene_key_table())
      if (section_of(k.name) == section) rows += "| `" + k.name + "` | " + cell(k.allowed) + " |\n";
    if (rows.empty()) continue;
    out += "\n## [" + section + "]\n\n";
    if (const std::string_view a = about(section); !a.empty()) out += std::string(a) + "\n\n";
    out += "| key | allowed |\n|---|---|\n" + rows;
  }
  return out;
}

}  // namespace papilio::io
