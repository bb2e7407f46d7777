#include "io/frames/frame_writer.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "io/file/atomic_file.h"
#include "io/image/png_encoder.h"

namespace papilio::io {

unsigned default_encode_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

namespace {

unsigned thread_count(unsigned requested) {
  return requested == 0 ? default_encode_threads() : requested;
}

}  // namespace

FrameWriter::FrameWriter(FramePattern pattern, FrameWriterOptions options)
    : pattern_(std::move(pattern)),
      with_alpha_(options.with_alpha),
      capacity_(options.queue_capacity == 0 ? 2 * std::size_t{thread_count(options.encode_threads)}
                                            : options.queue_capacity),
      write_file_(
          options.write_file
              ? std::move(options.write_file)
              : [](const std::filesystem::path& path,
                   std::span<const std::uint8_t> bytes) { write_file_atomically(path, bytes); }),
      on_written_(std::move(options.on_written)) {
  const unsigned threads = thread_count(options.encode_threads);
  workers_.reserve(threads);
  try {
    for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this] { run_worker(); });
  } catch (...) {
    cancel();
    for (auto& worker : workers_) worker.join();
    throw;
  }
}

FrameWriter::~FrameWriter() {
  cancel();
  for (auto& worker : workers_) {
    if (worker.joinable()) worker.join();
  }
}

void FrameWriter::submit(std::int64_t frame_number, Image&& image, std::string sidecar_text,
                         std::filesystem::path sidecar_path) {
  enqueue(
      Job{frame_number, std::move(image), {}, std::move(sidecar_text), std::move(sidecar_path)});
}

void FrameWriter::submit_encoded(std::int64_t frame_number,
                                 std::function<std::vector<std::uint8_t>()> encode,
                                 std::string sidecar_text, std::filesystem::path sidecar_path) {
  enqueue(
      Job{frame_number, {}, std::move(encode), std::move(sidecar_text), std::move(sidecar_path)});
}

void FrameWriter::enqueue(Job job) {
  std::unique_lock lock(mutex_);
  if (finished_) throw std::logic_error("FrameWriter::submit after finish()");
  not_full_.wait(lock, [&] { return queue_.size() < capacity_ || error_ || cancelled_; });
  if (error_) std::rethrow_exception(error_);
  if (cancelled_) {
    frames_dropped_.fetch_add(1);
    return;
  }
  queue_.push_back(std::move(job));
  max_queued_ = std::max(max_queued_, queue_.size());
  lock.unlock();
  not_empty_.notify_one();
}

void FrameWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    finished_ = true;
  }
  not_empty_.notify_all();
  for (auto& worker : workers_) {
    if (worker.joinable()) worker.join();
  }
  std::lock_guard lock(mutex_);
  if (error_) std::rethrow_exception(error_);
}

void FrameWriter::cancel() {
  {
    std::lock_guard lock(mutex_);
    cancelled_ = true;
    stopping_ = true;
    drop_queued_locked();
  }
  not_empty_.notify_all();
  not_full_.notify_all();
}

std::size_t FrameWriter::max_queued() const {
  std::lock_guard lock(mutex_);
  return max_queued_;
}

std::size_t FrameWriter::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

void FrameWriter::drop_queued_locked() {
  frames_dropped_.fetch_add(static_cast<std::int64_t>(queue_.size()));
  queue_.clear();
}

void FrameWriter::run_worker() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      not_empty_.wait(lock, [&] { return !queue_.empty() || stopping_; });
      if (queue_.empty()) return;  // stopping, and nothing left to write
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    not_full_.notify_one();
    try {
      write_job(job);
    } catch (...) {
      {
        std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
        // The run has failed: writing the rest would only waste time.
        drop_queued_locked();
      }
      not_full_.notify_all();
    }
  }
}

void FrameWriter::write_job(Job& job) {
  const std::vector<std::uint8_t> png =
      job.encode ? job.encode() : encode_png(std::move(job.image), with_alpha_);
  write_file_(pattern_.path_for(job.frame_number), png);
  if (!job.sidecar_text.empty()) write_file_atomically(job.sidecar_path, job.sidecar_text);
  bytes_written_.fetch_add(png.size());
  frames_written_.fetch_add(1);
  if (on_written_) on_written_(job.frame_number);
}

}  // namespace papilio::io
