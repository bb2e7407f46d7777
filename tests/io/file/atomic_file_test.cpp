#include "io/file/atomic_file.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>
#include <csignal>

#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "base/input_error.h"
#include "base/stop_request.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("papilio_atomic_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> names() const {
    std::vector<std::string> result;
    for (const auto& entry : fs::directory_iterator(dir_))
      result.push_back(entry.path().filename());
    std::sort(result.begin(), result.end());
    return result;
  }

  fs::path dir_;
};

std::vector<std::uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string message_of(const fs::path& target) {
  try {
    write_file_atomically(target, bytes_of("x"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST_F(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
  write_file_atomically(dir_ / "frame_0001.png", bytes_of("hello"));
  EXPECT_EQ(read(dir_ / "frame_0001.png"), "hello");
  EXPECT_EQ(names(), std::vector<std::string>{"frame_0001.png"});
}

TEST_F(AtomicFile, ALegal250ByteFileNameIsWritten) {
  const std::string name = std::string(246, 'f') + ".png";
  write_file_atomically(dir_ / name, bytes_of("long"));
  EXPECT_EQ(read(dir_ / name), "long");
  EXPECT_EQ(names(), std::vector<std::string>{name});
}

TEST_F(AtomicFile, AStopRequestEndsALargeWriteAndLeavesNoTemporary) {
  request_stop(SIGINT);
  const std::vector<std::uint8_t> big(std::size_t{20} << 20, 7);  // 3 chunks of 8 MB
  EXPECT_THROW(write_file_atomically(dir_ / "big.bin", big), Interrupted);
  // A one-chunk file (a frame) is finished even then: whole frames are kept.
  EXPECT_NO_THROW(write_file_atomically(dir_ / "small.png", bytes_of("frame")));
  request_stop(0);
  EXPECT_EQ(names(), std::vector<std::string>{"small.png"});
}

TEST_F(AtomicFile, ReplacesAnExistingFileAndWritesEmptyFiles) {
  write_file_atomically(dir_ / "a.png", bytes_of("old contents"));
  write_file_atomically(dir_ / "a.png", bytes_of("new"));
  EXPECT_EQ(read(dir_ / "a.png"), "new");
  write_file_atomically(dir_ / "a.png", std::span<const std::uint8_t>{});
  EXPECT_EQ(fs::file_size(dir_ / "a.png"), 0u);
  EXPECT_EQ(names(), std::vector<std::string>{"a.png"});
}

TEST_F(AtomicFile, MissingFolderIsInputErrorNamingIt) {
  const fs::path folder = dir_ / "no_such_folder";
  const std::string message = message_of(folder / "frame.png");
  EXPECT_NE(message.find(folder.string()), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
  EXPECT_TRUE(names().empty());
}

TEST_F(AtomicFile, ParentThatIsAFileIsInputError) {
  // Permission bits do not stop root, so a file in the folder's place stands
  // in for an unusable folder.
  write_file_atomically(dir_ / "plain", bytes_of("file"));
  const std::string message = message_of(dir_ / "plain" / "frame.png");
  EXPECT_NE(message.find((dir_ / "plain").string()), std::string::npos) << message;
  EXPECT_EQ(names(), std::vector<std::string>{"plain"});
}

TEST_F(AtomicFile, TargetThatIsAFolderFailsAndRemovesTheTemporary) {
  // The whole temporary gets written before rename fails: the cleanup path.
  fs::create_directory(dir_ / "frame.png");
  const std::string message = message_of(dir_ / "frame.png");
  EXPECT_NE(message.find("existing folder"), std::string::npos) << message;
  EXPECT_TRUE(fs::is_directory(dir_ / "frame.png"));
  EXPECT_EQ(names(), std::vector<std::string>{"frame.png"});
}

TEST_F(AtomicFile, FailedWriteKeepsTheOldFileAndLeavesNoPartialFile) {
  write_file_atomically(dir_ / "frame.png", bytes_of("complete old frame"));
  // A file-size limit makes write(2) fail part way (EFBIG) even for root.
  rlimit old_limit{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old_limit), 0);
  const auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old_limit;
  small.rlim_cur = 4096;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::vector<std::uint8_t> big(100000, 0xAB);
  bool threw = false;
  try {
    write_file_atomically(dir_ / "frame.png", big);
  } catch (const std::runtime_error&) {
    threw = true;
  }
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_TRUE(threw);
  EXPECT_EQ(read(dir_ / "frame.png"), "complete old frame");
  EXPECT_EQ(names(), std::vector<std::string>{"frame.png"});
}

TEST_F(AtomicFile, PathWithoutFileNameIsInputError) {
  EXPECT_THROW(write_file_atomically(dir_.string() + "/", bytes_of("x")), InputError);
}

TEST_F(AtomicFile, ConcurrentWritersDoNotCollide) {
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 25; ++i) {
        // All threads also race on one shared name: the last rename wins whole.
        write_file_atomically(dir_ / "shared.png",
                              std::vector<std::uint8_t>(5000, std::uint8_t(t)));
        std::string name = "t";  // not "t" + ...: GCC 12 -O3 false -Wrestrict
        name += std::to_string(t) + "_" + std::to_string(i);
        write_file_atomically(dir_ / name, bytes_of(std::to_string(t * 100 + i)));
      }
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(names().size(), 101u);
  const std::string shared = read(dir_ / "shared.png");
  ASSERT_EQ(shared.size(), 5000u);
  EXPECT_EQ(shared, std::string(5000, shared[0]));
  EXPECT_EQ(read(dir_ / "t3_24"), "324");
}

}  // namespace
}  // namespace papilio::io
