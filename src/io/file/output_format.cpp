#include "io/file/output_format.h"

#include "base/input_error.h"
#include "io/file/file_names.h"

namespace papilio::io {
namespace {

struct FormatEntry {
  OutputFormat format;
  std::string_view name;
  unsigned kinds;
};

constexpr FormatEntry kFormats[] = {
    {OutputFormat::png, "png", kFrames | kPlot}, {OutputFormat::exr, "exr", kFrames},
    {OutputFormat::mp4, "mp4", kVideo},          {OutputFormat::webm, "webm", kVideo},
    {OutputFormat::mov, "mov", kVideo},          {OutputFormat::glb, "glb", kAnimation},
    {OutputFormat::gltf, "gltf", kAnimation},    {OutputFormat::fbx, "fbx", kAnimation},
    {OutputFormat::chan, "chan", kAnimation},    {OutputFormat::csv, "csv", kTrajectory},
    {OutputFormat::json, "json", kTrajectory},   {OutputFormat::svg, "svg", kPlot},
};

}  // namespace

std::string_view output_format_name(OutputFormat format) {
  for (const FormatEntry& e : kFormats)
    if (e.format == format) return e.name;
  return "?";
}

std::optional<OutputFormat> output_format_named(std::string_view name, unsigned kinds) {
  const std::string lower = lowercase_ascii(std::string(name));
  for (const FormatEntry& e : kFormats)
    if ((e.kinds & kinds) != 0 && e.name == lower) return e.format;
  return std::nullopt;
}

std::string output_format_names(unsigned kinds, std::string_view prefix) {
  std::string names, last;
  for (const FormatEntry& e : kFormats) {
    if ((e.kinds & kinds) == 0) continue;
    if (!last.empty()) names += (names.empty() ? "" : ", ") + last;
    last = std::string(prefix) + std::string(e.name);
  }
  return names.empty() ? last : names + " or " + last;
}

OutputFormat output_format_for(const std::filesystem::path& path, unsigned kinds,
                               std::string_view what) {
  const std::string ext = lowercase_extension(path);
  if (ext.size() > 1)
    if (const std::optional<OutputFormat> f = output_format_named(ext.substr(1), kinds)) return *f;
  throw InputError(std::string(what) + " '" + path.string() + "': the extension must be " +
                   output_format_names(kinds, "."));
}

}  // namespace papilio::io
