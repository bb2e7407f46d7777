#include "clip/frame_progress.h"

#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "base/input_error.h"

namespace papilio::clip {

namespace {

ProgressReporter::Clock or_steady(ProgressReporter::Clock clock) {
  if (clock) return clock;
  return [] { return std::chrono::steady_clock::now(); };
}

// To `per_unit` steps a unit; dividing by an exact integer keeps the
// shortest decimal ("29.33", not "29.330000000000002").
double rounded(double value, double per_unit) { return std::round(value * per_unit) / per_unit; }

}  // namespace

ProgressFormat parse_progress_format(const std::string& text) {
  if (text == "human") return ProgressFormat::human;
  if (text == "openjd") return ProgressFormat::openjd;
  if (text == "json") return ProgressFormat::json;
  throw InputError("--progress '" + text +
                   "': allowed are human (a line on stderr, the default), openjd (Open Job "
                   "Description's openjd_progress and openjd_status lines on stdout) or json (one "
                   "object a finished frame on stdout)");
}

FrameProgress::FrameProgress(ProgressFormat format, bool quiet, std::ostream* out,
                             ProgressReporter::Clock clock)
    : format_(format),
      quiet_(quiet),
      out_(out != nullptr ? *out : std::cout),
      clock_(or_steady(std::move(clock))),
      started_(clock_()) {}

void FrameProgress::emit(const std::string& line) {
  out_ << line << '\n';
  out_.flush();
}

void FrameProgress::status(std::string_view text) {
  if (format_ != ProgressFormat::openjd) return;
  std::lock_guard lock(mutex_);
  emit("openjd_status: " + std::string(text));
}

void FrameProgress::start(std::int64_t total) {
  std::lock_guard lock(mutex_);
  total_ = std::max<std::int64_t>(total, 0);
  started_ = clock_();
  if (format_ == ProgressFormat::human)
    human_.emplace(total_, "render", quiet_, ProgressReporter::stderr_is_terminal(), nullptr,
                   clock_);
  if (format_ == ProgressFormat::openjd) {
    emit("openjd_status: rendering " + std::to_string(total_) + " frames");
    emit("openjd_progress: 0.00");
  }
}

void FrameProgress::submitted() {
  if (human_) human_->update(++submitted_);
}

void FrameProgress::skipped(std::int64_t frame) {
  if (human_) human_->update(++submitted_);
  count_done(frame, true);
}

void FrameProgress::written(std::int64_t frame) { count_done(frame, false); }

void FrameProgress::count_done(std::int64_t frame, bool skipped) {
  if (format_ == ProgressFormat::human) return;
  std::lock_guard lock(mutex_);
  ++done_;
  if (!skipped) ++written_;
  if (format_ == ProgressFormat::openjd) {
    char text[64];
    std::snprintf(
        text, sizeof text, "openjd_progress: %.2f",
        total_ > 0 ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0);
    emit(text);
    return;
  }
  const double elapsed_s = std::chrono::duration<double>(clock_() - started_).count();
  nlohmann::ordered_json line;
  line["frame"] = frame;
  line["done"] = done_;
  line["total"] = total_;
  // The rate of the frames rendered here; skipped ones took no time.
  if (written_ > 0 && elapsed_s > 0) {
    const double fps = static_cast<double>(written_) / elapsed_s;
    line["fps"] = rounded(fps, 100);
    line["eta_s"] = rounded(static_cast<double>(total_ - done_) / fps, 10);
  } else {
    line["fps"] = nullptr;
    line["eta_s"] = nullptr;
  }
  if (skipped) line["skipped"] = true;
  emit(line.dump());
}

void FrameProgress::finish(std::int64_t skipped) {
  if (human_) human_->finish(skipped);
  if (format_ != ProgressFormat::openjd) return;
  std::lock_guard lock(mutex_);
  emit("openjd_status: done: " + std::to_string(written_) + " frames written, " +
       std::to_string(done_ - written_) + " skipped");
}

void FrameProgress::interrupted() {
  if (format_ != ProgressFormat::openjd) return;
  std::lock_guard lock(mutex_);
  emit("openjd_status: interrupted: " + std::to_string(written_) + " frames written, " +
       std::to_string(done_ - written_) + " skipped, of " + std::to_string(total_));
}

}  // namespace papilio::clip
