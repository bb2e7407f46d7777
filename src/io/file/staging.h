#pragma once
// Temporary names beside an output, and staging folders built from them.
// Every in-flight file or folder papilio makes in an output folder is named
// ".<target name>.tmp-<pid>-<n>": hidden, tied to its target, unique across
// processes (render-farm shards sharing a folder) and threads.

#include <filesystem>
#include <string>

namespace papilio::io {

// ".<name>.tmp-" (the name cut to 200 bytes): entries starting with it in
// the target's folder are in-flight (or were left by a killed process).
std::string temporary_name_prefix(const std::filesystem::path& target);

// A fresh temporary path beside `target` (nothing is created).
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

// A new, empty folder beside `target` for writing files that appear together:
// move them out when they are complete; whatever is left (after a failure or
// an interrupt) is removed with the folder on destruction. InputError when
// the target's folder cannot be written.
class StagingFolder {
 public:
  explicit StagingFolder(const std::filesystem::path& target);
  ~StagingFolder();
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace papilio::io
