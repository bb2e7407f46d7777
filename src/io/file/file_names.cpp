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

}  // namespace papilio::io
