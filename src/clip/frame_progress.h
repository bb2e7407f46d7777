#pragma once
// A render's progress in the form `--progress` asks (docs/farm.md): the
// human line on stderr (progress.h), or lines on stdout for schedulers:
// Open Job Description's `openjd_progress: <percent>` and `openjd_status:
// <text>`, or one JSON object a finished frame. For those two a frame counts
// once its file is on disk (or it was skipped, being there already), so the
// last line after a stop says what is on disk. Each line is flushed whole.
//
// Threads: written() may be called from the encode workers; the rest from
// the render loop.

#include <cstdint>
#include <iosfwd>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "clip/progress.h"

namespace papilio::clip {

enum class ProgressFormat { human, openjd, json };

// InputError naming `--progress`, the value and the allowed ones.
ProgressFormat parse_progress_format(const std::string& text);

class FrameProgress {
 public:
  // `out`: where the machine lines go (stdout by default); the human line
  // goes to stderr, and not at all when quiet. The machine lines are results,
  // printed whether quiet or not.
  FrameProgress(ProgressFormat format, bool quiet, std::ostream* out = nullptr,
                ProgressReporter::Clock clock = {});

  // A phase of the run ("planning the flight"): openjd's status line.
  void status(std::string_view text);
  // The rendering starts: `total` frames, none done.
  void start(std::int64_t total);
  // Handed to the encoders: the human line counts these.
  void submitted();
  // On disk already (--no-overwrite) or claimed by another process.
  void skipped(std::int64_t frame);
  // The frame's file is whole on disk.
  void written(std::int64_t frame);
  // The end of a whole run: the human summary, openjd's last status.
  void finish(std::int64_t skipped);
  // Stopped early: openjd's status says what is on disk.
  void interrupted();

 private:
  void count_done(std::int64_t frame, bool skipped);
  void emit(const std::string& line);

  const ProgressFormat format_;
  const bool quiet_;
  std::ostream& out_;
  const ProgressReporter::Clock clock_;
  std::optional<ProgressReporter> human_;
  std::int64_t submitted_ = 0;  // the render loop's count, for the human line

  std::mutex mutex_;
  ProgressReporter::TimePoint started_;
  std::int64_t total_ = 0;
  std::int64_t done_ = 0;     // written or skipped
  std::int64_t written_ = 0;  // rendered and written, for the rate
};

}  // namespace papilio::clip
