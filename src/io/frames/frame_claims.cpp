#include "io/frames/frame_claims.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "base/input_error.h"

namespace papilio::io {

FrameClaims::FrameClaims(bool no_overwrite, bool placeholders)
    : no_overwrite_(no_overwrite), placeholders_(placeholders) {}

FrameClaims::~FrameClaims() {
  for (const std::filesystem::path& path : placed_) {
    std::error_code error;
    // Still empty: never finished here. A finished frame replaced it with its PNG.
    if (std::filesystem::file_size(path, error) == 0 && !error)
      std::filesystem::remove(path, error);
  }
}

bool FrameClaims::take(const std::filesystem::path& path) {
  if (!placeholders_) {
    std::error_code error;
    if (no_overwrite_ && std::filesystem::exists(path, error)) {
      ++skipped_;
      return false;
    }
    return true;
  }
  // O_EXCL makes the claim atomic across processes and machines sharing the folder.
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (no_overwrite_ ? O_EXCL : O_TRUNC);
  const int fd = ::open(path.c_str(), flags, 0666);
  if (fd < 0) {
    if (errno == EEXIST) {
      ++skipped_;
      return false;
    }
    throw InputError("cannot claim frame file \"" + path.string() + "\" with a placeholder (" +
                     std::strerror(errno) + ")");
  }
  ::close(fd);
  placed_.push_back(path);
  return true;
}

}  // namespace papilio::io
