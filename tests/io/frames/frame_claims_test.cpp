#include "io/frames/frame_claims.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

class FrameClaimsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("papilio_claims_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(FrameClaimsTest, WithoutEitherOptionEveryFrameIsRendered) {
  std::ofstream(dir_ / "f_0001.png") << "done";
  FrameClaims claims(false, false);
  EXPECT_TRUE(claims.take(dir_ / "f_0001.png"));
  EXPECT_TRUE(claims.take(dir_ / "f_0002.png"));
  EXPECT_EQ(claims.skipped(), 0u);
}

TEST_F(FrameClaimsTest, NoOverwriteSkipsFramesOnDisk) {
  std::ofstream(dir_ / "f_0001.png") << "done";
  FrameClaims claims(true, false);
  EXPECT_FALSE(claims.take(dir_ / "f_0001.png"));
  EXPECT_TRUE(claims.take(dir_ / "f_0002.png"));
  EXPECT_EQ(claims.skipped(), 1u);
  EXPECT_FALSE(fs::exists(dir_ / "f_0002.png")) << "no placeholder without --placeholders";
}

TEST_F(FrameClaimsTest, APlaceholderClaimsTheFrameForOneProcessOnly) {
  FrameClaims first(true, true);
  FrameClaims second(true, true);
  EXPECT_TRUE(first.take(dir_ / "f_0001.png"));
  EXPECT_TRUE(fs::exists(dir_ / "f_0001.png"));
  EXPECT_EQ(fs::file_size(dir_ / "f_0001.png"), 0u);
  EXPECT_FALSE(second.take(dir_ / "f_0001.png"));
  EXPECT_EQ(second.skipped(), 1u);
}

TEST_F(FrameClaimsTest, UnfinishedPlaceholdersGoFinishedFramesStay) {
  {
    FrameClaims claims(true, true);
    ASSERT_TRUE(claims.take(dir_ / "f_0001.png"));
    ASSERT_TRUE(claims.take(dir_ / "f_0002.png"));
    std::ofstream(dir_ / "f_0001.png") << "the PNG replaced the placeholder";
  }  // stopped before f_0002 was written
  EXPECT_TRUE(fs::exists(dir_ / "f_0001.png"));
  EXPECT_FALSE(fs::exists(dir_ / "f_0002.png"));
}

}  // namespace
}  // namespace papilio::io
