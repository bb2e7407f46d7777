#include "io/file/file_names.h"

#include <algorithm>
#include <cctype>

namespace papilio::io {

std::filesystem::path folder_of(const std::filesystem::path& file) {
  return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

std::string lowercase_ascii(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string lowercase_extension(const std::filesystem::path& file) {
  return lowercase_ascii(file.extension().string());
}

// Built with append: GCC 12 at -O3 flags "\"" + text with a false -Wrestrict.
std::string in_quotes(const std::filesystem::path& path) {
  std::string quoted(1, '"');
  quoted.append(path.string());
  quoted.push_back('"');
  return quoted;
}

}  // namespace papilio::io
