#pragma once
// Blender's "Overwrite" (off) and "Placeholders" (on) for render farms: many
// processes share one output folder, with or without a scheduler, and each
// frame is rendered once.
//  - no_overwrite: a frame whose file exists is skipped: it is finished, or
//    (an empty file) claimed by another process.
//  - placeholders: before rendering a frame, claim it with an empty file,
//    created exclusively when no_overwrite is on, so of several processes
//    exactly one wins. The finished PNG replaces the placeholder atomically;
//    this process's placeholders still empty when it stops (interrupted, or
//    failed) are removed, so a rerun renders those frames.

#include <filesystem>
#include <vector>

namespace papilio::io {

class FrameClaims {
 public:
  FrameClaims(bool no_overwrite, bool placeholders);
  ~FrameClaims();
  FrameClaims(const FrameClaims&) = delete;
  FrameClaims& operator=(const FrameClaims&) = delete;

  // Whether this process renders the frame written to `path`. InputError when
  // a placeholder cannot be made (the folder is not writable).
  bool take(const std::filesystem::path& path);

  std::size_t skipped() const { return skipped_; }

 private:
  bool no_overwrite_;
  bool placeholders_;
  std::vector<std::filesystem::path> placed_;
  std::size_t skipped_ = 0;
};

}  // namespace papilio::io
