#include "io/frames/frame_pattern.h"

#include "base/input_error.h"
#include "io/file/file_names.h"

namespace papilio::io {

FramePattern::FramePattern(std::string pattern) : pattern_(std::move(pattern)) {
  if (pattern_.empty()) {
    throw InputError("output pattern is empty; give a path such as renders/x/frame_####.png");
  }
  const std::size_t name_start =
      pattern_.find_last_of('/') == std::string::npos ? 0 : pattern_.find_last_of('/') + 1;
  if (name_start == pattern_.size()) {
    throw InputError("output pattern " + in_quotes(pattern_) +
                     " names a folder; add a file name such as frame_####.png");
  }
  const std::size_t last_hash = pattern_.find_last_of('#');
  if (last_hash != std::string::npos && last_hash >= name_start) {
    std::size_t first = last_hash;
    while (first > name_start && pattern_[first - 1] == '#') --first;
    run_start_ = first;
    run_length_ = last_hash + 1 - first;
  }
}

std::filesystem::path FramePattern::path_for(std::int64_t frame) const {
  if (run_length_ == 0) return pattern_;
  return path_with_frame_text(frame_text(frame));
}

std::string FramePattern::frame_text(std::int64_t frame) const {
  // Magnitude via unsigned so INT64_MIN does not overflow.
  const std::uint64_t magnitude =
      frame < 0 ? 0 - static_cast<std::uint64_t>(frame) : static_cast<std::uint64_t>(frame);
  std::string digits = std::to_string(magnitude);
  if (digits.size() < run_length_) digits.insert(0, run_length_ - digits.size(), '0');
  if (frame < 0) digits.insert(0, 1, '-');
  return digits;
}

std::filesystem::path FramePattern::path_for_range(std::int64_t first, std::int64_t last) const {
  return path_with_frame_text(frame_text(first) + "-" + frame_text(last));
}

std::filesystem::path FramePattern::path_with_frame_text(std::string_view text) const {
  if (run_length_ == 0) return pattern_;
  std::string path = pattern_;
  path.replace(run_start_, run_length_, text);
  return path;
}

std::filesystem::path FramePattern::folder() const {
  const std::filesystem::path parent = std::filesystem::path(pattern_).parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

void FramePattern::check_frame_count(std::size_t frame_count) const {
  if (frame_count > 1 && run_length_ == 0) {
    throw InputError("output pattern " + in_quotes(pattern_) + " has no '#' but " +
                     std::to_string(frame_count) +
                     " frames are to be rendered; mark where the frame number goes with a run "
                     "of '#', e.g. frame_####.png, or render a single frame");
  }
}

}  // namespace papilio::io
