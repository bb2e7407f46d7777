#include "io/frames/frame_pattern.h"

#include <gtest/gtest.h>

#include <string>

#include "base/input_error.h"
#include "support/input_error_of.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;

using papilio::testing::input_error_of;

TEST(FramePattern, RunOfHashesBecomesZeroPaddedFrame) {
  const FramePattern p("renders/x/frame_####.png");
  EXPECT_TRUE(p.has_frame_number());
  EXPECT_EQ(p.path_for(7), fs::path("renders/x/frame_0007.png"));
  EXPECT_EQ(p.path_for(0), fs::path("renders/x/frame_0000.png"));
  EXPECT_EQ(p.path_for(1234), fs::path("renders/x/frame_1234.png"));
  EXPECT_EQ(FramePattern("f#.png").path_for(3), fs::path("f3.png"));
  EXPECT_EQ(FramePattern("#").path_for(42), fs::path("42"));
}

TEST(FramePattern, LongerNumbersAreNotTruncated) {
  EXPECT_EQ(FramePattern("frame_##.png").path_for(12345), fs::path("frame_12345.png"));
}

TEST(FramePattern, OnlyTheLastRunInTheFileNameCounts) {
  EXPECT_EQ(FramePattern("f_##_###.png").path_for(7), fs::path("f_##_007.png"));
  EXPECT_EQ(FramePattern("shot##/take#1/f_####.exr").path_for(7),
            fs::path("shot##/take#1/f_0007.exr"));
  // Hashes only in a folder name do not count (Blender: "a directory name").
  const FramePattern in_folder("take##/frame.png");
  EXPECT_FALSE(in_folder.has_frame_number());
  EXPECT_EQ(in_folder.path_for(7), fs::path("take##/frame.png"));
}

TEST(FramePattern, NegativeFramesKeepTheSignBeforeThePadding) {
  EXPECT_EQ(FramePattern("f_###.png").path_for(-7), fs::path("f_-007.png"));
}

TEST(FramePattern, NoHashIsOneFrameOnly) {
  const FramePattern p("renders/still.png");
  EXPECT_FALSE(p.has_frame_number());
  EXPECT_EQ(p.path_for(5), fs::path("renders/still.png"));
  EXPECT_NO_THROW(p.check_frame_count(1));
  const std::string message = input_error_of([&] { p.check_frame_count(240); });
  EXPECT_NE(message.find("renders/still.png"), std::string::npos) << message;
  EXPECT_NE(message.find("#"), std::string::npos) << message;
  EXPECT_NO_THROW(FramePattern("f_#.png").check_frame_count(240));
}

TEST(FramePattern, RejectsEmptyAndFolderPatterns) {
  EXPECT_THROW(FramePattern(""), InputError);
  const std::string message = input_error_of([] { FramePattern("renders/x/"); });
  EXPECT_NE(message.find("renders/x/"), std::string::npos) << message;
}

TEST(FramePattern, FolderIsTheParentOrDot) {
  EXPECT_EQ(FramePattern("renders/x/frame_####.png").folder(), fs::path("renders/x"));
  EXPECT_EQ(FramePattern("frame_####.png").folder(), fs::path("."));
  EXPECT_EQ(FramePattern("/abs/f#.png").folder(), fs::path("/abs"));
}

}  // namespace
}  // namespace papilio::io
