#include "io/file/output_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "base/input_error.h"
#include "support/input_error_of.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

using papilio::testing::input_error_of;

class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("papilio_output_file_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFile, AFileInAWritableOrMissingFolderPassesAndMakesNothing) {
  EXPECT_NO_THROW(check_output_file(dir_ / "a.csv", "--out"));
  EXPECT_NO_THROW(check_output_file(dir_ / "new" / "deeper" / "a.csv", "--out"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(OutputFile, AFolderOfTheNameOrAFileOnTheWayIsNamed) {
  fs::create_directories(dir_ / "p.png");
  const std::string folder = input_error_of([&] { check_output_file(dir_ / "p.png", "--plot"); });
  EXPECT_NE(folder.find("--plot " + (dir_ / "p.png").string() + " is an existing folder"),
            std::string::npos)
      << folder;
  std::ofstream(dir_ / "file") << "x";
  const std::string file =
      input_error_of([&] { check_output_file(dir_ / "file" / "sub" / "a.csv", "--out"); });
  std::string quoted(1, '"');  // appended: GCC 12 -O3 flags "\"" + text (-Wrestrict)
  quoted.append((dir_ / "file").string()).append("\" is a file, not a folder");
  EXPECT_NE(file.find(quoted), std::string::npos) << file;
}

TEST_F(OutputFile, AnOutputSetAppearsWholeOnCommit) {
  {
    OutputSet set;
    const fs::path a = set.staged(dir_ / "a.csv");
    const fs::path b = set.staged(dir_ / "sub" / "b.svg");
    EXPECT_EQ(b.extension(), ".svg") << "writers choose a format by the extension";
    std::ofstream(a) << "a";
    std::ofstream(b) << "b";
    EXPECT_FALSE(fs::exists(dir_ / "a.csv"));
    set.commit();
  }
  EXPECT_TRUE(fs::exists(dir_ / "a.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "sub" / "b.svg"));
}

TEST_F(OutputFile, AnOutputSetNotCommittedLeavesNothing) {
  {
    OutputSet set;
    std::ofstream(set.staged(dir_ / "a.csv")) << "a";
    std::ofstream(set.staged(dir_ / "b.csv")) << "b";
  }  // a failure or an interrupt unwinds here
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace papilio::io
