#include "io/file/output_folder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

#include "base/input_error.h"
#include "io/file/file_names.h"
#include "io/file/staging.h"

namespace papilio::io {
namespace {

// The missing folders of `folder`, outermost first; InputError when an
// existing part of the path is not a folder.
std::vector<std::filesystem::path> missing_folders(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> missing;
  for (std::filesystem::path p = folder; !p.empty(); p = p.parent_path()) {
    std::error_code error;
    const auto status = std::filesystem::status(p, error);
    if (status.type() == std::filesystem::file_type::not_found) {
      missing.insert(missing.begin(), p);
      if (p == p.parent_path()) break;
      continue;
    }
    if (error) {
      throw InputError("output folder " + in_quotes(folder) +
                       " cannot be reached: " + in_quotes(p) + " " + error.message());
    }
    if (status.type() != std::filesystem::file_type::directory) {
      throw InputError("output folder " + in_quotes(folder) + " cannot be created: " +
                       in_quotes(p) + " is a file, not a folder; choose another output path");
    }
    break;
  }
  return missing;
}

}  // namespace

void prepare_output_folder(const std::filesystem::path& folder) {
  const std::vector<std::filesystem::path> missing = missing_folders(folder);
  std::vector<std::filesystem::path> created;
  try {
    for (const std::filesystem::path& p : missing) {
      std::error_code error;
      if (!std::filesystem::create_directory(p, error) && error) {
        throw InputError("output folder " + in_quotes(folder) +
                         " cannot be created: " + in_quotes(p) + " (" + error.message() + ")");
      }
      created.push_back(p);
    }
    check_output_folder(folder);
  } catch (...) {
    for (auto it = created.rbegin(); it != created.rend(); ++it) {
      std::error_code ignored;
      std::filesystem::remove(*it, ignored);
    }
    throw;
  }
}

void check_output_folder(const std::filesystem::path& folder) {
  const std::string name = in_quotes(folder);
  std::error_code error;
  const auto status = std::filesystem::status(folder, error);
  if (status.type() == std::filesystem::file_type::not_found) {
    throw InputError("output folder " + name + " does not exist; create it or choose another");
  }
  if (error) {
    throw InputError("output folder " + name + " cannot be read (" + error.message() + ")");
  }
  if (status.type() != std::filesystem::file_type::directory) {
    throw InputError("output folder " + name + " is not a folder; choose a folder");
  }
  // access(2) says yes to root even on a read-only mount; a probe file does not lie.
  const std::filesystem::path probe = temporary_path_for(folder / ".papilio-write-probe");
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) {
    throw InputError("output folder " + name + " is not writable (" + std::strerror(errno) +
                     "); choose a folder you can write to");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace papilio::io
