#pragma once
// Frame selections for --frames: a comma-separated list (Blender's
// `-f 1,3,5`, a render farm's "1-3,5,7-20:2" chunk) of items "A-B" or
// "A-B:STEP" (inclusive, whole numbers 0 <= A <= B, STEP >= 1) or a single
// frame "A". A stepped range keeps the frames A, A+STEP, ... that are <= B
// (Blender's frame_step), so shards "0-99", "100-199" of one clip write
// disjoint files.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace papilio::clip {

struct FrameRange {
  std::int64_t first = 0;
  std::int64_t last = 0;  // inclusive; may be skipped by the step
  std::int64_t step = 1;

  std::size_t count() const;
  std::vector<std::int64_t> frames() const;
};

// One item. Throws InputError naming the text and the allowed form.
FrameRange parse_frame_range(std::string_view text);

// A list of at most kMaxFrameListItems items, each checked by parse_frame_range.
inline constexpr std::size_t kMaxFrameListItems = 10000;
std::vector<FrameRange> parse_frame_list(std::string_view text);

// The frames a list selects within the clip, ascending, each once (an item
// reaching outside the clip is an InputError, as for check_within_clip).
// Memory is bounded by the clip's length, not by what the ranges name.
std::vector<std::int64_t> frames_in_clip(const std::vector<FrameRange>& list,
                                         std::int64_t clip_first, std::int64_t clip_frame_count);

// The whole clip: frames clip_first .. clip_first + clip_frame_count - 1.
FrameRange whole_clip(std::int64_t clip_first, std::int64_t clip_frame_count);

// Throws InputError, stating the clip's frames, when `range` reaches outside them.
void check_within_clip(const FrameRange& range, std::int64_t clip_first,
                       std::int64_t clip_frame_count);

}  // namespace papilio::clip
