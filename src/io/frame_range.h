#pragma once
// Frame selections for --frames: "A-B" or "A-B:STEP" (inclusive, whole
// numbers 0 <= A <= B, STEP >= 1) or a single frame "A". A stepped range
// keeps the frames A, A+STEP, ... that are <= B (Blender's frame_step), so
// shards "0-99", "100-199" of one clip write disjoint files.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace papilio::io {

struct FrameRange {
  std::int64_t first = 0;
  std::int64_t last = 0;  // inclusive; may be skipped by the step
  std::int64_t step = 1;

  std::size_t count() const;
  std::vector<std::int64_t> frames() const;
};

// Throws InputError naming the text and the allowed form.
FrameRange parse_frame_range(std::string_view text);

// The whole clip: frames clip_first .. clip_first + clip_frame_count - 1.
FrameRange whole_clip(std::int64_t clip_first, std::int64_t clip_frame_count);

// Throws InputError, stating the clip's frames, when `range` reaches outside them.
void check_within_clip(const FrameRange& range, std::int64_t clip_first,
                       std::int64_t clip_frame_count);

}  // namespace papilio::io
