#pragma once
// The encode side of the render pipeline: the render loop submits frames,
// worker threads encode them to PNG and write them atomically, so GL readback
// and PNG encoding overlap. The queue is bounded, so memory stays at about
// (queue_capacity + encode_threads + 1) images however long the clip is.
//
// Threads: submit/finish/destructor from the owning thread; cancel() and the
// counters from any thread.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "base/image.h"
#include "io/frames/frame_pattern.h"

namespace papilio::io {

// hardware_concurrency, at least 1.
unsigned default_encode_threads();

struct FrameWriterOptions {
  bool with_alpha = false;         // PNG colour type, see png_writer.h
  unsigned encode_threads = 0;     // 0: default_encode_threads()
  std::size_t queue_capacity = 0;  // images waiting for a worker; 0: 2 x encode_threads
  // Where encoded bytes go; empty means write_file_atomically. Tests put a
  // probe here. Called concurrently from the worker threads.
  std::function<void(const std::filesystem::path&, std::span<const std::uint8_t>)> write_file;
  // Hears of each frame once its file (and sidecar) is on disk; called from
  // the worker threads.
  std::function<void(std::int64_t frame_number)> on_written;
};

class FrameWriter {
 public:
  explicit FrameWriter(FramePattern pattern, FrameWriterOptions options = {});
  // Not finished: cancel() and join. Never throws; a pending error is lost,
  // so call finish() to learn about it.
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues the frame; blocks while the queue is full. Rethrows the first
  // worker error. After cancel() the frame is dropped (counted, not written).
  // std::logic_error after finish(). A non-empty `sidecar_text` is written
  // (atomically) to `sidecar_path` only once the frame's PNG is on disk, so
  // a stopped render never leaves a sidecar without its frame.
  void submit(std::int64_t frame_number, Image&& image, std::string sidecar_text = {},
              std::filesystem::path sidecar_path = {});

  // The same for a frame in another format: a worker calls `encode` (which
  // owns the frame's data) and writes the bytes it returns as the frame's file.
  void submit_encoded(std::int64_t frame_number, std::function<std::vector<std::uint8_t>()> encode,
                      std::string sidecar_text = {}, std::filesystem::path sidecar_path = {});

  // Waits until every queued frame is written, stops the workers and
  // rethrows the first worker error (InputError from a bad output folder,
  // std::runtime_error otherwise).
  void finish();

  // For Ctrl-C: stop accepting frames and drop those still queued; frames
  // being encoded complete (each file is whole or absent). Wakes a blocked
  // submit(). Call finish() afterwards (or destroy) to join the workers.
  void cancel();

  std::int64_t frames_written() const { return frames_written_.load(); }
  std::uint64_t bytes_written() const { return bytes_written_.load(); }
  std::int64_t frames_dropped() const { return frames_dropped_.load(); }
  // Largest number of images ever waiting in the queue (never above capacity).
  std::size_t max_queued() const;
  std::size_t queued() const;
  std::size_t queue_capacity() const { return capacity_; }
  unsigned encode_threads() const { return static_cast<unsigned>(workers_.size()); }

 private:
  struct Job {
    std::int64_t frame_number = 0;
    Image image;
    std::function<std::vector<std::uint8_t>()> encode;  // set: not a PNG
    std::string sidecar_text;
    std::filesystem::path sidecar_path;
  };

  void run_worker();
  void enqueue(Job job);
  void write_job(Job& job);
  void drop_queued_locked();

  const FramePattern pattern_;
  const bool with_alpha_;
  const std::size_t capacity_;
  const std::function<void(const std::filesystem::path&, std::span<const std::uint8_t>)>
      write_file_;
  const std::function<void(std::int64_t)> on_written_;

  mutable std::mutex mutex_;
  std::condition_variable not_empty_;
  std::condition_variable not_full_;
  std::deque<Job> queue_;
  std::size_t max_queued_ = 0;
  bool stopping_ = false;  // workers exit once the queue is empty
  bool cancelled_ = false;
  bool finished_ = false;
  std::exception_ptr error_;  // the first worker error

  std::atomic<std::int64_t> frames_written_{0};
  std::atomic<std::uint64_t> bytes_written_{0};
  std::atomic<std::int64_t> frames_dropped_{0};
  std::vector<std::thread> workers_;
};

}  // namespace papilio::io
