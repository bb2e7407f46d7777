#pragma once
// Progress of long work (rendering, baking) on stderr, as DESIGN.md asks: on
// a terminal a live bar redrawn in place with '\r' (at most ~10 times a
// second, so a fast loop does not spend its time printing); otherwise (logs,
// CI, render-farm job output) one plain line every few seconds, since '\r'
// redraws turn into thousands of lines there. quiet prints nothing at all.
//
// update() and finish() may be called from any thread.

#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>

#include "base/progress_callback.h"

namespace papilio::clip {

class ProgressReporter {
 public:
  using TimePoint = std::chrono::steady_clock::time_point;
  using Clock = std::function<TimePoint()>;  // injectable for tests

  static bool stderr_is_terminal();  // isatty(2)

  // `label` prefixes every line ("render"). An empty clock means steady_clock.
  ProgressReporter(std::int64_t total, std::string label, bool quiet,
                   bool is_terminal = stderr_is_terminal(), std::ostream* out = nullptr,
                   Clock clock = {});
  // Ends a live bar's line so the shell prompt does not land on it; prints no summary.
  ~ProgressReporter();
  ProgressReporter(const ProgressReporter&) = delete;
  ProgressReporter& operator=(const ProgressReporter&) = delete;

  // What is counted: "frames" (the default, rated in fps), "butterflies", ...
  void set_unit(std::string unit);

  void update(std::int64_t done);
  // The summary: count, elapsed time and mean rate. `skipped` of the done
  // items were not worked on (frames on disk already); the rate leaves them
  // out. Only the first call prints.
  void finish(std::int64_t skipped = 0);

  static constexpr std::chrono::milliseconds kTerminalRedrawInterval{100};
  static constexpr std::chrono::seconds kLogLineInterval{5};

 private:
  std::string status_text(TimePoint now, bool bar) const;
  std::string rate_unit() const;
  void draw_bar(TimePoint now);

  const std::int64_t total_;
  const std::string label_;
  const bool quiet_;
  const bool is_terminal_;
  std::ostream& out_;
  const Clock clock_;
  const TimePoint start_;

  std::mutex mutex_;
  std::int64_t done_ = 0;
  TimePoint last_output_;
  bool drawn_ = false;          // a live bar is on screen, its line not yet ended
  std::size_t bar_length_ = 0;  // characters of the last bar, to blank leftovers
  bool finished_ = false;
  std::string unit_ = "frames";
};

// One phase of preparing a clip (planning, trims, flights, baking), whose
// total the work knows when it starts: callback() hands the work a
// ProgressCallback, and the reporter is made at its first call. It prints
// no summary, only a live bar on a terminal or a line every few seconds
// for a phase that takes that long; nothing when quiet.
class PhaseProgress {
 public:
  // `unit`: what the phase counts ("butterflies", "beats").
  PhaseProgress(std::string label, std::string unit, bool quiet)
      : label_(std::move(label)), unit_(std::move(unit)), quiet_(quiet) {}
  PhaseProgress(const PhaseProgress&) = delete;
  PhaseProgress& operator=(const PhaseProgress&) = delete;

  // Valid while this lives; empty when quiet.
  ProgressCallback callback();

 private:
  const std::string label_, unit_;
  const bool quiet_;
  std::mutex mutex_;
  std::unique_ptr<ProgressReporter> reporter_;
};

}  // namespace papilio::clip
