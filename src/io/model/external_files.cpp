#include "io/model/external_files.h"

#include <vector>

#include "base/input_error.h"

namespace papilio::io::detail {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::string percent_decoded(std::string_view uri) {
  std::string out;
  out.reserve(uri.size());
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex_value(uri[i + 1]) >= 0 &&
        hex_value(uri[i + 2]) >= 0) {
      out += static_cast<char>(hex_value(uri[i + 1]) * 16 + hex_value(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

void check_external_files(const std::filesystem::path& folder, std::span<const ExternalFile> files,
                          const std::string& source) {
  if (files.size() > kMaxExternalFiles)
    throw InputError(source + " names " + std::to_string(files.size()) +
                     " buffers, images and material files; a model names at most " +
                     std::to_string(kMaxExternalFiles));
  for (const ExternalFile& file : files) {
    // Both spellings: assimp's importers differ in whether they decode.
    std::vector<std::string> names = {file.reference};
    if (std::string decoded = percent_decoded(file.reference); decoded != file.reference)
      names.push_back(std::move(decoded));
    for (const std::string& name : names) {
      const std::filesystem::path path = folder / name;
      std::error_code error;
      const auto status = std::filesystem::status(path, error);  // a stat: never blocks
      if (error || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status))
        continue;
      const char* kind = std::filesystem::is_directory(status) ? "a folder" : "not a regular file";
      throw InputError(source + ": its " + file.role + " names '" + file.reference + "' (" +
                       path.string() + "), which is " + kind +
                       "; a model's buffers, images and material libraries are files");
    }
  }
}

}  // namespace papilio::io::detail
