#include "io/file/text_file.h"

#include <fstream>
#include <sstream>

#include "base/input_error.h"

namespace papilio::io {

std::string read_text_file(const std::filesystem::path& file, std::uintmax_t max_bytes,
                           std::string_view what) {
  const std::string name = std::string(what) + " '" + file.string() + "'";
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    throw InputError(name + " cannot be read (missing or not a regular file)");
  const std::uintmax_t bytes = std::filesystem::file_size(file, error);
  if (error || bytes > max_bytes)
    throw InputError(name + " is " + std::to_string(bytes) + " bytes; a " + std::string(what) +
                     " is at most " + std::to_string(max_bytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name + " cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace papilio::io
