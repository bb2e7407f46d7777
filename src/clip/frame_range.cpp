#include "clip/frame_range.h"

#include <charconv>
#include <optional>
#include <stdexcept>
#include <string>

#include "base/input_error.h"

namespace papilio::clip {

namespace {

constexpr const char* kAllowed =
    "allowed: A-B or A-B:STEP with whole numbers 0 <= A <= B and STEP >= 1, or a single frame A "
    "(e.g. 0-239, 10-20:2, 42)";

[[noreturn]] void reject(std::string_view text, const std::string& why) {
  throw InputError("frame range \"" + std::string(text) + "\": " + why + "; " + kAllowed);
}

// Digits only: from_chars would accept a leading '-', and we want to say so.
std::optional<std::int64_t> parse_number(std::string_view digits) {
  if (digits.empty()) return std::nullopt;
  for (const char c : digits) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || end != digits.data() + digits.size()) return std::nullopt;
  return value;
}

std::int64_t number_or_reject(std::string_view text, std::string_view part, const char* what) {
  if (part.empty()) reject(text, std::string("the ") + what + " is missing");
  if (part.front() == '-') reject(text, "frame numbers cannot be negative");
  if (const auto value = parse_number(part)) return *value;
  reject(text, std::string("the ") + what + " \"" + std::string(part) +
                   "\" is not a whole number (or is too large)");
}

std::string frames_text(std::int64_t first, std::int64_t last) {
  return std::to_string(first) + "-" + std::to_string(last);
}

}  // namespace

std::size_t FrameRange::count() const {
  if (step < 1 || last < first) return 0;
  return static_cast<std::size_t>((last - first) / step) + 1;
}

std::vector<std::int64_t> FrameRange::frames() const {
  std::vector<std::int64_t> result;
  result.reserve(count());
  for (std::size_t i = 0; i < count(); ++i) {
    result.push_back(first + static_cast<std::int64_t>(i) * step);
  }
  return result;
}

FrameRange parse_frame_range(std::string_view text) {
  if (text.empty()) reject(text, "it is empty");
  if (text.front() == '-') reject(text, "frame numbers cannot be negative");

  FrameRange range;
  std::string_view span = text;
  const std::size_t colon = text.find(':');
  if (colon != std::string_view::npos) {
    span = text.substr(0, colon);
    range.step = number_or_reject(text, text.substr(colon + 1), "step");
    if (range.step < 1) reject(text, "the step must be at least 1");
  }
  if (const std::size_t dash = span.find('-'); dash != std::string_view::npos) {
    range.first = number_or_reject(text, span.substr(0, dash), "start frame");
    range.last = number_or_reject(text, span.substr(dash + 1), "end frame");
  } else {
    if (colon != std::string_view::npos) reject(text, "a step needs a range A-B before it");
    range.first = range.last = number_or_reject(text, span, "frame");
  }
  if (range.last < range.first) {
    reject(text, "the range is empty (end " + std::to_string(range.last) + " is before start " +
                     std::to_string(range.first) + ")");
  }
  return range;
}

std::vector<FrameRange> parse_frame_list(std::string_view text) {
  if (text.empty()) reject(text, "it is empty");
  std::vector<FrameRange> list;
  std::size_t start = 0;
  for (;;) {
    if (list.size() == kMaxFrameListItems) {
      throw InputError("frame list \"" + std::string(text.substr(0, 40)) + "...\" has more than " +
                       std::to_string(kMaxFrameListItems) + " items; use ranges (A-B:STEP)");
    }
    const std::size_t comma = text.find(',', start);
    const std::string_view item =
        text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
    if (item.empty()) {
      throw InputError("frame list \"" + std::string(text) + "\" has an empty item; " +
                       "separate items with single commas, e.g. 0,30,300-310");
    }
    list.push_back(parse_frame_range(item));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return list;
}

std::vector<std::int64_t> frames_in_clip(const std::vector<FrameRange>& list,
                                         std::int64_t clip_first, std::int64_t clip_frame_count) {
  std::vector<bool> selected(static_cast<std::size_t>(clip_frame_count), false);
  for (const FrameRange& range : list) {
    check_within_clip(range, clip_first, clip_frame_count);
    // By count, not `f += step`: a step near INT64_MAX must not overflow past the last frame.
    for (std::size_t i = 0; i < range.count(); ++i)
      selected[static_cast<std::size_t>(range.first + static_cast<std::int64_t>(i) * range.step -
                                        clip_first)] = true;
  }
  std::vector<std::int64_t> frames;
  for (std::size_t i = 0; i < selected.size(); ++i)
    if (selected[i]) frames.push_back(clip_first + static_cast<std::int64_t>(i));
  return frames;
}

FrameRange whole_clip(std::int64_t clip_first, std::int64_t clip_frame_count) {
  if (clip_frame_count < 1) {
    throw std::invalid_argument("whole_clip: a clip has at least one frame, got " +
                                std::to_string(clip_frame_count));
  }
  return FrameRange{clip_first, clip_first + clip_frame_count - 1, 1};
}

void check_within_clip(const FrameRange& range, std::int64_t clip_first,
                       std::int64_t clip_frame_count) {
  const FrameRange clip = whole_clip(clip_first, clip_frame_count);
  if (range.count() == 0) {
    throw std::invalid_argument("check_within_clip: empty frame range " +
                                frames_text(range.first, range.last));
  }
  // The last frame actually rendered: 0-100:3 ends at 99, which a 100-frame clip holds.
  const std::int64_t last_rendered =
      range.first + static_cast<std::int64_t>(range.count() - 1) * range.step;
  if (range.first < clip.first || last_rendered > clip.last) {
    throw InputError("frame range " + frames_text(range.first, range.last) +
                     " reaches outside the clip, whose frames are " +
                     frames_text(clip.first, clip.last) + "; choose frames within it");
  }
}

}  // namespace papilio::clip
