#pragma once
// The video side of the render pipeline: frames stream from the render loop
// through a bounded queue to one encode thread (swscale to the codec's pixel
// format, libavcodec, libavformat), so GL draws on one core while the encoder
// runs on the other, and memory stays at a few images whatever the clip's
// length.
//
// The file is written under a temporary name beside the target and renamed
// when the container is finalized: a clip on disk is always playable. An
// error, or destruction without finish(), removes the temporary file. After
// cancel() (Ctrl-C), finish() still finalizes the frames already encoded, a
// shorter playable clip.
//
// Threads: submit/finish/destructor from the owning thread; cancel() and the
// counters from any thread.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "base/image.h"
#include "io/video/video_format.h"

namespace papilio::io {

struct VideoWriterOptions {
  int width_px = 0, height_px = 0;  // even, for the 4:2:0 and 4:2:2 formats' chroma
  double fps = 60;                  // the container's frame rate
  int crf = 18;                     // H.264 / VP9 constant quality (0..51 / 0..63)
  std::size_t queue_capacity = 3;   // images waiting for the encoder
  // Hears of each frame once it is encoded into the file, from the encode
  // thread; a stopped clip is finalized with those frames.
  std::function<void()> on_encoded;
};

// InputError (before anything is written) for what the format cannot carry:
// an odd width or height for H.264 and VP9, a CRF outside the codec's range.
void check_video_options(const VideoFormat& format, const VideoWriterOptions& options,
                         const std::filesystem::path& target);

class VideoWriter {
 public:
  // Opens the encoder and the temporary file. InputError for bad options or
  // an unwritable folder; EnvironmentError when this FFmpeg lacks the encoder.
  VideoWriter(std::filesystem::path target, VideoFormat format, VideoWriterOptions options);
  ~VideoWriter();  // not finished: stop the encoder and remove the temporary file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Queues the next frame (its size must be the options'); blocks while the
  // queue is full; rethrows the encoder's first error. Dropped after cancel().
  void submit(Image&& image);
  // Encodes what is queued (none after cancel()), flushes the encoder, writes
  // the trailer and renames the file into place; rethrows the first error
  // (the temporary file is then removed). With no frame encoded (stopped
  // before the first), writes nothing.
  void finish();
  // Stop taking frames and drop those queued; wakes a blocked submit().
  void cancel();

  std::int64_t frames_written() const { return frames_written_.load(); }
  std::uint64_t bytes_written() const { return bytes_written_.load(); }
  std::int64_t frames_dropped() const { return frames_dropped_.load(); }
  const std::filesystem::path& target() const { return target_; }

 private:
  struct Encoder;  // the libav state, touched only by the encode thread after construction
  void run();

  const std::filesystem::path target_;
  const std::size_t capacity_;
  std::unique_ptr<Encoder> encoder_;

  std::mutex mutex_;
  std::condition_variable not_empty_, not_full_;
  std::deque<Image> queue_;
  bool stopping_ = false, cancelled_ = false, finished_ = false;
  std::exception_ptr error_;
  std::atomic<std::int64_t> frames_written_{0}, frames_dropped_{0};
  std::atomic<std::uint64_t> bytes_written_{0};
  std::thread thread_;
};

}  // namespace papilio::io
