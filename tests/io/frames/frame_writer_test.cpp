#include "io/frames/frame_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "base/input_error.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

// A frame whose pixels encode its number, so content mix-ups show.
papilio::Image frame_image(std::int64_t frame) {
  papilio::Image image{12, 7, std::vector<std::uint8_t>(12 * 7 * 4)};
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i + 0] = std::uint8_t(frame);
    image.rgba[i + 1] = std::uint8_t(frame >> 8);
    image.rgba[i + 2] = std::uint8_t(i / 4);
    image.rgba[i + 3] = 255;
  }
  return image;
}

std::vector<std::uint8_t> read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Polls a condition; the deadline only turns a hang into a failure.
template <typename F>
bool eventually(F&& condition) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// Holds writer threads inside write_file until opened.
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  bool open = false;
  int entered = 0;
  void pass() {
    std::unique_lock lock(mutex);
    ++entered;
    cv.wait(lock, [&] { return open; });
  }
  void release() {
    {
      std::lock_guard lock(mutex);
      open = true;
    }
    cv.notify_all();
  }
  int entered_count() {
    std::lock_guard lock(mutex);
    return entered;
  }
};

FrameWriterOptions one_thread() {
  FrameWriterOptions options;
  options.encode_threads = 1;
  return options;
}

class FrameWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("papilio_writer_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  FramePattern pattern() const { return FramePattern((dir_ / "frame_####.png").string()); }
  fs::path dir_;
};

TEST_F(FrameWriterTest, WritesEveryFrameWithItsNameAndContent) {
  FrameWriterOptions options;
  options.encode_threads = 3;
  options.queue_capacity = 2;
  FrameWriter writer(pattern(), std::move(options));
  const int frames = 60;
  for (int f = 0; f < frames; ++f) writer.submit(f * 2 + 1, frame_image(f * 2 + 1));
  writer.finish();

  EXPECT_EQ(writer.frames_written(), frames);
  EXPECT_EQ(writer.frames_dropped(), 0);
  EXPECT_LE(writer.max_queued(), 2u);
  std::uint64_t total_bytes = 0;
  for (int f = 0; f < frames; ++f) {
    const std::int64_t number = f * 2 + 1;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", int(number));
    const std::vector<std::uint8_t> png = read(dir_ / name);
    ASSERT_FALSE(png.empty()) << name;
    total_bytes += png.size();
    int w = 0, h = 0, n = 0;
    unsigned char* pixels = stbi_load_from_memory(png.data(), int(png.size()), &w, &h, &n, 4);
    ASSERT_NE(pixels, nullptr) << name;
    const std::vector<std::uint8_t> decoded(pixels, pixels + w * h * 4);
    stbi_image_free(pixels);
    EXPECT_EQ(decoded, frame_image(number).rgba) << name;
  }
  EXPECT_EQ(writer.bytes_written(), total_bytes);
  // Only the frames: no temporaries, no strays.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), frames);
}

TEST_F(FrameWriterTest, BoundedQueueBlocksTheSubmitter) {
  Gate gate;
  FrameWriterOptions options;
  options.encode_threads = 1;
  options.queue_capacity = 3;
  options.write_file = [&](const fs::path&, std::span<const std::uint8_t>) { gate.pass(); };
  FrameWriter writer(pattern(), std::move(options));
  const int frames = 50;
  std::atomic<int> submitted{0};
  std::thread producer([&] {
    for (int f = 0; f < frames; ++f) {
      writer.submit(f, frame_image(f));
      ++submitted;
    }
  });
  // The worker is stuck on frame 0 and the queue has filled: the producer
  // must now be blocked. An unbounded queue would have taken all 50 by now.
  ASSERT_TRUE(eventually([&] { return gate.entered_count() == 1 && writer.queued() >= 3; }));
  std::this_thread::sleep_for(
      std::chrono::milliseconds(20));  // give a broken queue time to overfill
  EXPECT_EQ(writer.max_queued(), 3u);
  EXPECT_LE(submitted.load(), 1 + 3);
  gate.release();
  producer.join();
  writer.finish();
  EXPECT_EQ(writer.frames_written(), frames);
  EXPECT_EQ(writer.max_queued(), 3u);
}

TEST_F(FrameWriterTest, WorkerErrorIsRethrownByFinish) {
  FrameWriterOptions options;
  options.encode_threads = 2;
  options.write_file = [](const fs::path& path, std::span<const std::uint8_t>) {
    if (path.filename() == "frame_0005.png") throw std::runtime_error("disk on fire");
  };
  FrameWriter writer(pattern(), std::move(options));
  try {
    for (int f = 0; f < 10; ++f) writer.submit(f, frame_image(f));
  } catch (const std::runtime_error&) {
    // Also fine: the error may surface on a submit.
  }
  try {
    writer.finish();
    FAIL() << "finish did not rethrow";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "disk on fire");
  }
}

TEST_F(FrameWriterTest, WorkerErrorIsRethrownOnTheNextSubmit) {
  FrameWriterOptions options;
  options.encode_threads = 1;
  options.queue_capacity = 1;
  options.write_file = [](const fs::path&, std::span<const std::uint8_t>) {
    throw std::runtime_error("first frame fails");
  };
  FrameWriter writer(pattern(), std::move(options));
  // Frame 0 fails; frame 1 may still fit in the queue; frame 2 must wait for
  // space, which only the error can give it.
  int thrown_at = -1;
  for (int f = 0; f < 3 && thrown_at < 0; ++f) {
    try {
      writer.submit(f, frame_image(f));
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "first frame fails");
      thrown_at = f;
    }
  }
  EXPECT_GE(thrown_at, 1);
  EXPECT_THROW(writer.submit(9, frame_image(9)), std::runtime_error);
  EXPECT_THROW(writer.finish(), std::runtime_error);
  EXPECT_EQ(writer.frames_written(), 0);
}

TEST_F(FrameWriterTest, MissingOutputFolderSurfacesAsInputError) {
  FrameWriter writer(FramePattern((dir_ / "gone" / "f_##.png").string()), one_thread());
  writer.submit(0, frame_image(0));
  EXPECT_THROW(writer.finish(), InputError);
}

TEST_F(FrameWriterTest, CancelDropsQueuedFramesAndUnblocksTheSubmitter) {
  Gate gate;
  std::atomic<int> written{0};
  FrameWriterOptions options;
  options.encode_threads = 1;
  options.queue_capacity = 2;
  options.write_file = [&](const fs::path&, std::span<const std::uint8_t>) {
    gate.pass();
    ++written;
  };
  FrameWriter writer(pattern(), std::move(options));
  std::thread producer([&] {
    for (int f = 0; f < 10; ++f) writer.submit(f, frame_image(f));
  });
  ASSERT_TRUE(eventually([&] { return gate.entered_count() == 1 && writer.queued() == 2; }));
  writer.cancel();  // the producer, blocked on a full queue, must wake up
  producer.join();
  gate.release();  // the frame in flight completes
  writer.finish();
  EXPECT_EQ(writer.frames_written(), 1);
  EXPECT_EQ(written.load(), 1);
  EXPECT_EQ(writer.frames_dropped(), 9);
}

TEST_F(FrameWriterTest, DestructorWithPendingErrorDoesNotThrow) {
  {
    FrameWriterOptions options;
    options.write_file = [](const fs::path&, std::span<const std::uint8_t>) {
      throw std::runtime_error("ignored");
    };
    FrameWriter writer(pattern(), std::move(options));
    try {
      writer.submit(0, frame_image(0));
    } catch (...) {
    }
  }
  SUCCEED();
}

TEST_F(FrameWriterTest, SubmitAfterFinishIsALogicError) {
  FrameWriter writer(pattern(), one_thread());
  writer.finish();
  EXPECT_THROW(writer.submit(0, frame_image(0)), std::logic_error);
}

TEST_F(FrameWriterTest, DefaultsUseAtLeastOneThreadAndTwoSlotsPerThread) {
  FrameWriter writer(pattern());
  EXPECT_GE(writer.encode_threads(), 1u);
  EXPECT_EQ(writer.encode_threads(), default_encode_threads());
  EXPECT_EQ(writer.queue_capacity(), 2u * writer.encode_threads());
  writer.finish();
}

}  // namespace
}  // namespace papilio::io
