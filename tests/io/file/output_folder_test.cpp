#include "io/file/output_folder.h"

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

class OutputFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("papilio_output_folder_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFolder, ExistingWritableFolderPassesAndLeavesNoProbe) {
  EXPECT_NO_THROW(check_output_folder(dir_));
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(OutputFolder, CheckNamesAMissingFolder) {
  const std::string message = input_error_of([&] { check_output_folder(dir_ / "missing"); });
  EXPECT_NE(message.find((dir_ / "missing").string()), std::string::npos) << message;
  EXPECT_NE(message.find("does not exist"), std::string::npos) << message;
}

TEST_F(OutputFolder, CheckNamesAFileInsteadOfAFolder) {
  std::ofstream(dir_ / "file") << "x";
  EXPECT_NE(input_error_of([&] { check_output_folder(dir_ / "file"); }).find("not a folder"),
            std::string::npos);
  const std::string message = input_error_of([&] { check_output_folder(dir_ / "file" / "sub"); });
  EXPECT_NE(message.find((dir_ / "file" / "sub").string()), std::string::npos) << message;
}

TEST_F(OutputFolder, PrepareCreatesMissingFoldersAndLeavesNoProbe) {
  const fs::path deep = dir_ / "shot_010" / "beauty" / "v001";
  prepare_output_folder(deep);
  EXPECT_TRUE(fs::is_directory(deep));
  EXPECT_TRUE(fs::is_empty(deep));
  EXPECT_NO_THROW(prepare_output_folder(deep));  // existing: nothing to do
}

TEST_F(OutputFolder, PrepareRejectsAParentThatIsAFileAndCreatesNothing) {
  std::ofstream(dir_ / "plate.png") << "x";
  const fs::path below_file = dir_ / "plate.png" / "frames";
  const std::string message = input_error_of([&] { prepare_output_folder(below_file); });
  EXPECT_NE(message.find((dir_ / "plate.png").string()), std::string::npos) << message;
  EXPECT_NE(message.find("is a file"), std::string::npos) << message;
  // A missing folder above the file: the walk stops at the file, so nothing is made either.
  const std::string deeper =
      input_error_of([&] { prepare_output_folder(dir_ / "plate.png" / "a" / "b"); });
  EXPECT_NE(deeper.find("is a file"), std::string::npos) << deeper;
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(OutputFolder, PrepareLeavesNothingWhenAFolderCannotBeMade) {
  // "new" could be made, the name below it cannot (NAME_MAX is 255): even as root.
  const fs::path too_long = dir_ / "new" / std::string(300, 'x');
  const std::string message = input_error_of([&] { prepare_output_folder(too_long); });
  EXPECT_NE(message.find(too_long.string()), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir_ / "new"));
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace papilio::io
