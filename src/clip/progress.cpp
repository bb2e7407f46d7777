#include "clip/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace papilio::clip {

namespace {

using Seconds = std::chrono::duration<double>;

// "0:07", "12:34", "1:02:03".
std::string clock_text(double seconds) {
  const auto whole = std::llround(std::max(0.0, seconds));
  char text[32];
  if (whole >= 3600) {
    std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", whole / 3600, whole / 60 % 60,
                  whole % 60);
  } else {
    std::snprintf(text, sizeof text, "%lld:%02lld", whole / 60, whole % 60);
  }
  return text;
}

// Short runs read better in seconds, long ones as a clock.
std::string elapsed_text(double seconds) {
  if (seconds < 60) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", seconds);
    return text;
  }
  return clock_text(seconds);
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

bool ProgressReporter::stderr_is_terminal() { return ::isatty(2) == 1; }

ProgressReporter::ProgressReporter(std::int64_t total, std::string label, bool quiet,
                                   bool is_terminal, std::ostream* out, Clock clock)
    : total_(std::max<std::int64_t>(total, 0)),
      label_(std::move(label)),
      quiet_(quiet),
      is_terminal_(is_terminal),
      out_(out != nullptr ? *out : std::cerr),
      clock_(clock ? std::move(clock) : Clock([] { return std::chrono::steady_clock::now(); })),
      start_(clock_()),
      last_output_(start_) {}

ProgressReporter::~ProgressReporter() {
  std::lock_guard lock(mutex_);
  if (drawn_ && !quiet_) {
    out_ << '\n';
    out_.flush();
  }
}

void ProgressReporter::set_unit(std::string unit) {
  std::lock_guard lock(mutex_);
  unit_ = std::move(unit);
}

std::string ProgressReporter::rate_unit() const { return unit_ == "frames" ? "fps" : unit_ + "/s"; }

std::string ProgressReporter::status_text(TimePoint now, bool bar) const {
  const double elapsed_s = Seconds(now - start_).count();
  const double fraction =
      total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  std::string text = label_;
  if (bar) {
    constexpr int kWidth = 24;
    const int filled = static_cast<int>(fraction * kWidth);
    text += " [" + std::string(static_cast<std::size_t>(filled), '#') +
            std::string(static_cast<std::size_t>(kWidth - filled), '.') + "] ";
  } else {
    text += ": ";
  }
  text += std::to_string(done_) + "/" + std::to_string(total_) + (bar ? " " : " " + unit_ + " (") +
          // Floored, so 100% means done.
          std::to_string(static_cast<int>(std::floor(fraction * 100.0))) + "%" + (bar ? "" : ")");
  if (elapsed_s > 0 && done_ > 0) {
    const double fps = static_cast<double>(done_) / elapsed_s;
    text += (bar ? "  " : ", ") + fixed(fps, 1) + " " + rate_unit();
    if (done_ < total_) {
      text += (bar ? "  " : ", ") + clock_text(static_cast<double>(total_ - done_) / fps) + " left";
    }
  }
  return text;
}

void ProgressReporter::draw_bar(TimePoint now) {
  std::string text = status_text(now, /*bar=*/true);
  const std::size_t length = text.size();
  // Blank what a longer previous bar left behind; plain spaces, no escape
  // codes, so dumb terminals work too.
  if (length < bar_length_) text.append(bar_length_ - length, ' ');
  out_ << '\r' << text;
  out_.flush();
  bar_length_ = length;
  drawn_ = true;
  last_output_ = now;
}

void ProgressReporter::update(std::int64_t done) {
  if (quiet_) return;
  const TimePoint now = clock_();
  std::lock_guard lock(mutex_);
  if (finished_) return;
  done_ = std::clamp<std::int64_t>(done, 0, total_);
  if (is_terminal_) {
    if (!drawn_ || now - last_output_ >= kTerminalRedrawInterval || done_ == total_) draw_bar(now);
  } else if (now - last_output_ >= kLogLineInterval) {
    out_ << status_text(now, /*bar=*/false) << '\n';
    out_.flush();
    last_output_ = now;
  }
}

void ProgressReporter::finish(std::int64_t skipped) {
  if (quiet_) return;
  const TimePoint now = clock_();
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (is_terminal_) {
    draw_bar(now);  // the final state, whatever the rate limit skipped
    out_ << '\n';
    drawn_ = false;
  }
  const double elapsed_s = Seconds(now - start_).count();
  const std::int64_t worked = done_ - skipped;
  std::string summary = label_ + ": " + std::to_string(worked);
  if (done_ < total_) summary += " of " + std::to_string(total_);
  summary += " " + unit_ + " in " + elapsed_text(elapsed_s);
  if (elapsed_s > 0 && worked > 0)
    summary += " (" + fixed(static_cast<double>(worked) / elapsed_s, 1) + " " + rate_unit() + ")";
  if (skipped > 0)
    summary += ", " + std::to_string(skipped) + " skipped (on disk or claimed by another process)";
  out_ << summary << '\n';
  out_.flush();
}

ProgressCallback PhaseProgress::callback() {
  if (quiet_) return {};
  return [this](std::int64_t done, std::int64_t total) {
    std::lock_guard lock(mutex_);
    if (!reporter_) {
      reporter_ = std::make_unique<ProgressReporter>(total, label_, false);
      reporter_->set_unit(unit_);
    }
    reporter_->update(done);
  };
}

}  // namespace papilio::clip
