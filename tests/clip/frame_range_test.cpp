#include "clip/frame_range.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "base/input_error.h"
#include "support/input_error_of.h"

namespace papilio::clip {
namespace {

using Frames = std::vector<std::int64_t>;

std::string error_for(const std::string& text) {
  return papilio::testing::input_error_of([&] { parse_frame_range(text); });
}

TEST(FrameRange, ParsesInclusiveRanges) {
  const FrameRange r = parse_frame_range("0-4");
  EXPECT_EQ(r.first, 0);
  EXPECT_EQ(r.last, 4);
  EXPECT_EQ(r.step, 1);
  EXPECT_EQ(r.count(), 5u);
  EXPECT_EQ(r.frames(), (Frames{0, 1, 2, 3, 4}));
  EXPECT_EQ(parse_frame_range("5-5").frames(), (Frames{5}));
}

TEST(FrameRange, ParsesSteps) {
  EXPECT_EQ(parse_frame_range("10-20:2").frames(), (Frames{10, 12, 14, 16, 18, 20}));
  EXPECT_EQ(parse_frame_range("0-10:3").frames(), (Frames{0, 3, 6, 9}));
  EXPECT_EQ(parse_frame_range("0-10:100").frames(), (Frames{0}));
}

TEST(FrameRange, ParsesASingleFrame) {
  EXPECT_EQ(parse_frame_range("42").frames(), (Frames{42}));
  EXPECT_EQ(parse_frame_range("0").frames(), (Frames{0}));
}

TEST(FrameRange, ErrorsNameTheValueAndTheAllowedForm) {
  for (const std::string bad :
       {"", "5-2", "abc", "1-x", "0-10:0", "-5", "1--5", "1-2:", "1-2:-1", " 1-2", "1-2 ", "1:2",
        "1-2-3", "+3", "1.5", "0x10", "-", "99999999999999999999", "1-2:3:4"}) {
    const std::string message = error_for(bad);
    EXPECT_NE(message.find("\"" + bad + "\""), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("A-B"), std::string::npos) << bad << ": " << message;
  }
}

TEST(FrameRange, ErrorsSayWhatIsWrong) {
  EXPECT_NE(error_for("5-2").find("empty"), std::string::npos);
  EXPECT_NE(error_for("-5").find("negative"), std::string::npos);
  EXPECT_NE(error_for("3--5").find("negative"), std::string::npos);
  EXPECT_NE(error_for("0-10:0").find("at least 1"), std::string::npos);
}

TEST(FrameRange, ValidatesAgainstTheClip) {
  EXPECT_NO_THROW(check_within_clip(parse_frame_range("0-99"), 0, 100));
  EXPECT_NO_THROW(check_within_clip(parse_frame_range("0-100:3"), 0, 100));  // ends at 99
  try {
    check_within_clip(parse_frame_range("50-150"), 0, 100);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("0-99"), std::string::npos) << message;
    EXPECT_NE(message.find("50-150"), std::string::npos) << message;
  }
  EXPECT_THROW(check_within_clip(parse_frame_range("0-5"), 1, 10), InputError);
  EXPECT_NO_THROW(check_within_clip(parse_frame_range("1-10"), 1, 10));
  EXPECT_THROW(check_within_clip(parse_frame_range("1-11"), 1, 10), InputError);
}

TEST(FrameRange, WholeClip) {
  EXPECT_EQ(whole_clip(0, 3).frames(), (Frames{0, 1, 2}));
  EXPECT_EQ(whole_clip(1, 2).frames(), (Frames{1, 2}));
}

}  // namespace
}  // namespace papilio::clip

namespace papilio::clip {
namespace {

using Frames = std::vector<std::int64_t>;

std::string list_error_for(const std::string& text) {
  return papilio::testing::input_error_of([&] { parse_frame_list(text); });
}

TEST(FrameList, SelectsEveryListedItemAscendingAndOnce) {
  EXPECT_EQ(frames_in_clip(parse_frame_list("0,30,300-310:2"), 0, 1201),
            (Frames{0, 30, 300, 302, 304, 306, 308, 310}));
  // A render farm's chunk, out of order and overlapping.
  EXPECT_EQ(frames_in_clip(parse_frame_list("7-20:5,1-3,5,2"), 0, 100),
            (Frames{1, 2, 3, 5, 7, 12, 17}));
  EXPECT_EQ(frames_in_clip(parse_frame_list("4"), 0, 10), (Frames{4}));
}

TEST(FrameList, EachItemIsCheckedAndNamed) {
  EXPECT_NE(list_error_for("0,,5").find("empty item"), std::string::npos);
  EXPECT_NE(list_error_for("0,").find("empty item"), std::string::npos);
  const std::string bad = list_error_for("0,30,x-5");
  EXPECT_NE(bad.find("\"x-5\""), std::string::npos) << bad;
  try {
    frames_in_clip(parse_frame_list("0,50-150"), 0, 100);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("50-150"), std::string::npos) << e.what();
  }
}

TEST(FrameList, TheItemCountIsBounded) {
  std::string many = "0";
  for (std::size_t i = 1; i <= kMaxFrameListItems; ++i) many += ",0";
  EXPECT_NE(list_error_for(many).find("more than"), std::string::npos);
  // A huge range within no clip costs nothing before it is rejected.
  EXPECT_THROW(frames_in_clip(parse_frame_list("0-9000000000000000000"), 0, 10), InputError);
}

}  // namespace
}  // namespace papilio::clip

namespace papilio::clip {
namespace {

TEST(FrameList, AHugeStepDoesNotOverflow) {
  EXPECT_EQ(frames_in_clip(parse_frame_list("1-5:9223372036854775807"), 0, 10),
            (std::vector<std::int64_t>{1}));
}

}  // namespace
}  // namespace papilio::clip
