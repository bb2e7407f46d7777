#include "io/file/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "base/environment_error.h"
#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/file/file_names.h"
#include "io/file/staging.h"

namespace papilio::io {

namespace {

std::string error_text(int error) { return std::strerror(error); }

// Errors that mean the user's output location is wrong, not that papilio failed.
[[noreturn]] void throw_for_create_error(int error, const std::filesystem::path& folder,
                                         const std::filesystem::path& temporary) {
  const std::string where = "output folder " + in_quotes(folder);
  switch (error) {
    case ENOENT:
      throw InputError(where + " does not exist; create it or choose an existing folder");
    case ENOTDIR:
      throw InputError(where + " is not a folder (part of the path is a file); choose a folder");
    case EACCES:
    case EPERM:
    case EROFS:
      throw InputError(where + " is not writable (" + error_text(error) +
                       "); choose a folder you can write to");
    case ENAMETOOLONG:
      throw InputError("output path in " + where + " is too long (" + error_text(error) + ")");
    default:
      throw EnvironmentError("cannot create temporary file " + in_quotes(temporary) + ": " +
                             error_text(error));
  }
}

// Removes the temporary file unless the write got all the way through rename.
class TemporaryFile {
 public:
  explicit TemporaryFile(std::filesystem::path path) : path_(std::move(path)) {}
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(path_.c_str());
  }
  const std::filesystem::path& path() const { return path_; }
  int fd() const { return fd_; }
  void set_fd(int fd) { fd_ = fd; }
  // close(2) reports delayed write errors (NFS), so its result matters.
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }
  void commit() { committed_ = true; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool committed_ = false;
};

[[noreturn]] void throw_write_error(int error, const std::filesystem::path& temporary) {
  if (error == ENOSPC || error == EDQUOT) {
    throw EnvironmentError("writing " + in_quotes(temporary) + ": " + error_text(error) +
                           " (disk full or over quota)");
  }
  throw EnvironmentError("writing " + in_quotes(temporary) + ": " + error_text(error));
}

}  // namespace

void write_file_atomically(const std::filesystem::path& target,
                           std::span<const std::uint8_t> bytes) {
  if (!target.has_filename()) {
    throw InputError("output path " + in_quotes(target) + " names a folder; give a file name");
  }
  const std::filesystem::path folder = folder_of(target);
  TemporaryFile temporary(temporary_path_for(target));

  const int fd = ::open(temporary.path().c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw_for_create_error(errno, folder, temporary.path());
  temporary.set_fd(fd);

  std::size_t done = 0;
  // In chunks, so a stop request ends a write of hundreds of MB within a
  // second; the temporary file goes with the exception. A file of one chunk
  // (a frame, a sidecar) is always finished: whole frames are worth keeping.
  constexpr std::size_t kChunkBytes = std::size_t{8} << 20;
  while (done < bytes.size()) {
    if (done > 0) throw_if_stop_requested();
    const ssize_t n = ::write(fd, bytes.data() + done, std::min(kChunkBytes, bytes.size() - done));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_write_error(errno, temporary.path());
    }
    done += static_cast<std::size_t>(n);
  }
  // Without fsync a power cut after rename can leave a zero-length file under
  // the final name on some file systems; the atomicity promise needs it.
  if (::fsync(fd) != 0) throw_write_error(errno, temporary.path());
  if (temporary.close() != 0) throw_write_error(errno, temporary.path());

  if (::rename(temporary.path().c_str(), target.c_str()) != 0) {
    const int error = errno;
    switch (error) {
      case EISDIR:
      case ENOTEMPTY:
      case EEXIST:
        throw InputError("output file " + in_quotes(target) +
                         " is an existing folder; choose a file name");
      case EACCES:
      case EPERM:
      case EROFS:
        throw InputError("output file " + in_quotes(target) + " cannot be replaced (" +
                         error_text(error) + ")");
      default:
        throw EnvironmentError("renaming " + in_quotes(temporary.path()) + " to " +
                               in_quotes(target) + ": " + error_text(error));
    }
  }
  temporary.commit();
}

void write_file_atomically(const std::filesystem::path& target, std::string_view text) {
  write_file_atomically(target,
                        std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace papilio::io
