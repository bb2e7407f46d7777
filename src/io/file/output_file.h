#pragma once
// A command's output files, checked before any work and written all or none.

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace papilio::io {

// InputError naming `what` (the option or key that gave it) when `file` is an
// existing folder, or its folder cannot be created or written. Creates nothing.
void check_output_file(const std::filesystem::path& file, std::string_view what);

// The folder part of that: InputError naming `what` when `folder`, or the
// nearest part of it that exists, is a file or cannot be written.
void check_output_folder_can_be_made(const std::filesystem::path& folder, std::string_view what);

// Files that appear together or not at all: each is written to a temporary
// name beside its target (staged()), and commit() moves them all into place
// once every one is complete. Whatever was not committed (a failure, an
// interrupt) is removed on destruction.
class OutputSet {
 public:
  OutputSet() = default;
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Where to write `target` now; its folder is created when missing.
  std::filesystem::path staged(const std::filesystem::path& target);
  // Renames every staged file onto its target (EnvironmentError when one cannot be).
  void commit();

 private:
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // temp, target
};

}  // namespace papilio::io
