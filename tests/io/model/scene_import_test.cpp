#include "io/model/scene_import.h"

#include <fcntl.h>
#include <pthread.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/model/abandonable_call.h"
#include "io/model/model_import.h"
#include "support/model_test_util.h"

namespace papilio::io {
namespace {

using Clock = std::chrono::steady_clock;

// Clears the stop request however the test ends: the next test starts unasked.
struct StopReset {
  ~StopReset() { request_stop(0); }
};

// Waits (up to 10 s) until no abandoned worker is left running.
bool abandoned_workers_end() {
  for (int i = 0; i < 1000 && detail::abandoned_workers_running() > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return detail::abandoned_workers_running() == 0;
}

TEST(AbandonableCall, ReturnsWhenTheWorkReturnsAndPassesOnWhatItThrows) {
  int ran = 0;
  detail::run_abandonable([&ran] { ran = 1; });
  EXPECT_EQ(ran, 1);
  EXPECT_THROW(detail::run_abandonable([] { throw InputError("bad"); }), InputError);
}

TEST(AbandonableCall, TheWorkerHasALargeStack) {
  // Third-party parsers recurse: the worker's stack is 64 MiB, not the usual 8.
  std::size_t stack_bytes = 0;
  detail::run_abandonable([&stack_bytes] {
    pthread_attr_t attributes;
    pthread_getattr_np(pthread_self(), &attributes);
    pthread_attr_getstacksize(&attributes, &stack_bytes);
    pthread_attr_destroy(&attributes);
  });
  EXPECT_GE(stack_bytes, std::size_t{64} << 20);
}

TEST(AbandonableCall, AStopAbandonsWorkThatDoesNotEndWithinAPoll) {
  const StopReset reset;
  auto release = std::make_shared<std::promise<void>>();
  std::shared_future<void> released = release->get_future().share();
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    request_stop(SIGTERM);
  });
  const auto start = Clock::now();
  EXPECT_THROW(detail::run_abandonable([released] { released.wait(); }), Interrupted);
  const auto waited = Clock::now() - start;
  stopper.join();
  EXPECT_LT(waited, std::chrono::milliseconds(200 + 300));
  EXPECT_EQ(detail::abandoned_workers_running(), 1);
  release->set_value();  // the abandoned work ends on its own
  EXPECT_TRUE(abandoned_workers_end());
}

TEST(AbandonableCall, AStopAlreadyAskedRunsNothing) {
  const StopReset reset;
  request_stop(SIGINT);
  bool ran = false;
  EXPECT_THROW(detail::run_abandonable([&ran] { ran = true; }), Interrupted);
  EXPECT_FALSE(ran);
}

TEST(AbandonableCallDeathTest, AnExitWhileAnAbandonedWorkerRunsEndsWithTheStopStatus) {
  // Static destructors must not run beneath the worker: the process ends first, as 143.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        std::thread([] {
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
          request_stop(SIGTERM);
        }).detach();
        try {
          detail::run_abandonable([] { std::this_thread::sleep_for(std::chrono::seconds(30)); });
        } catch (const Interrupted&) {
        }
        std::exit(0);
      },
      ::testing::ExitedWithCode(143), "");
}

TEST(SceneImport, AHangingImportEndsPromptlyOnAStop) {
  // An OBJ whose material library is a FIFO nobody writes: assimp's open blocks for good,
  // as a hostile file's import may spin; the stop must still end the call within a second.
  // (load_model refuses this FIFO before assimp runs; import_scene is the assimp call itself.)
  const StopReset reset;
  const auto dir = test::scratch_dir("hang");
  const auto fifo = dir / "hang.mtl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::ofstream(dir / "hang.obj") << "mtllib hang.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    request_stop(SIGTERM);
  });
  const auto start = Clock::now();
  EXPECT_THROW(import_scene(dir / "hang.obj", 0, "model file"), Interrupted);
  const auto waited = Clock::now() - start;
  stopper.join();
  EXPECT_LT(waited, std::chrono::milliseconds(300 + 500));
  // Let the abandoned import go: a writer's open and close give it an empty file.
  const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
  EXPECT_GE(writer, 0) << "assimp was not waiting on the FIFO";
  if (writer >= 0) ::close(writer);
  EXPECT_TRUE(abandoned_workers_end());
}

TEST(SceneImport, AFileAssimpCannotReadIsAnInputErrorNamingIt) {
  const auto file = test::scratch_dir("import") / "broken.ply";
  std::ofstream(file) << "ply\nformat words 1.0\nend_header\n";
  try {
    import_scene(file, 0, "model file");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("model file " + file.string() + " cannot be read by assimp"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace papilio::io
