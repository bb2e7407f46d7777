#pragma once
// Output path patterns, Blender's convention: in the file name, the last run
// of '#' becomes the frame number, zero-padded to the run's length
// ("renders/x/frame_####.png", frame 7 -> "renders/x/frame_0007.png"); a number
// longer than the run is written in full, never truncated (frame 12345 ->
// "frame_12345.png"). As in Blender's BLI_path_frame, '#' in folder names and
// earlier runs in the file name stay literal ("take#1/f_##_###.png" -> frame 7
// gives "take#1/f_##_007.png"), and a negative frame keeps its sign in front
// of the padding ("-007").
//
// A pattern without '#' names one file, so it is accepted for one frame only
// (check_frame_count); Blender would append digits instead, but silently
// renaming the user's file is worse than asking for a '#'.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace papilio::io {

class FramePattern {
 public:
  // Throws InputError for an empty pattern or one that ends in a folder separator.
  explicit FramePattern(std::string pattern);

  std::filesystem::path path_for(std::int64_t frame) const;
  // One file for frames first..last, as Blender names a movie: the run
  // becomes "first-last", each padded ("clip_####.mp4" -> "clip_0000-0120.mp4").
  std::filesystem::path path_for_range(std::int64_t first, std::int64_t last) const;
  // The run's text for `frame`: zero-padded to the run's length, sign first.
  std::string frame_text(std::int64_t frame) const;
  // The pattern with its run replaced by `text` (unchanged when it has no run).
  std::filesystem::path path_with_frame_text(std::string_view text) const;
  bool has_frame_number() const { return run_length_ > 0; }
  const std::string& text() const { return pattern_; }
  // The folder the frames go to ("." for a bare file name).
  std::filesystem::path folder() const;

  // Throws InputError naming the pattern when it has no '#' and frame_count > 1.
  void check_frame_count(std::size_t frame_count) const;

 private:
  std::string pattern_;
  std::size_t run_start_ = 0;   // index of the first '#' of the run that counts
  std::size_t run_length_ = 0;  // 0 when the file name has no '#'
};

}  // namespace papilio::io
