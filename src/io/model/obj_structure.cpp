#include "io/model/obj_structure.h"

#include <string>

#include "base/input_error.h"

namespace papilio::io::detail {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// assimp's IsLineEnd: a name runs to the first of these.
bool ends_line(char c) { return c == '\n' || c == '\r' || c == '\0' || c == '\f'; }

}  // namespace

std::vector<ExternalFile> obj_external_files(std::string_view obj_bytes,
                                             const std::filesystem::path& obj_path,
                                             const std::string& source) {
  std::vector<ExternalFile> files;
  constexpr std::string_view kDirective = "mtllib";
  std::size_t at = 0;
  while (at < obj_bytes.size()) {
    std::size_t end = obj_bytes.find('\n', at);
    if (end == std::string_view::npos) end = obj_bytes.size();
    std::string_view line = obj_bytes.substr(at, end - at);
    at = end + 1;
    while (!line.empty() && is_blank(line.front())) line.remove_prefix(1);
    if (!line.starts_with(kDirective) || line.size() == kDirective.size() ||
        !is_blank(line[kDirective.size()]))
      continue;
    line.remove_prefix(kDirective.size());
    while (!line.empty() && is_blank(line.front())) line.remove_prefix(1);
    std::size_t name_end = 0;
    while (name_end < line.size() && !ends_line(line[name_end])) ++name_end;
    if (name_end == 0) continue;
    if (files.size() == kMaxExternalFiles)
      throw InputError(source + " names more than " + std::to_string(kMaxExternalFiles) +
                       " material libraries; at most " + std::to_string(kMaxExternalFiles));
    files.push_back({"material library", std::string(line.substr(0, name_end))});
  }
  if (!files.empty()) {
    const std::string name = obj_path.filename().string();
    files.push_back({"material library (assimp's fallback)",
                     name.substr(0, name.size() >= 3 ? name.size() - 3 : 0) + "mtl"});
  }
  return files;
}

}  // namespace papilio::io::detail
