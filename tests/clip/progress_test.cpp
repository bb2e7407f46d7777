#include "clip/progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "support/fake_clock.h"

namespace papilio::clip {
namespace {

using namespace std::chrono_literals;

using testing::FakeClock;

std::size_t count_of(const std::string& text, char c) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), c));
}

TEST(ProgressReporter, LogOutputIsAPlainLineEveryFewSeconds) {
  FakeClock clock;
  std::ostringstream out;
  ProgressReporter progress(100, "render", /*quiet=*/false, /*is_terminal=*/false, &out,
                            clock.function());
  for (int done = 1; done <= 20; ++done) {  // one frame per second for 20 s
    clock.now += 1s;
    progress.update(done);
  }
  const std::string lines = out.str();
  EXPECT_EQ(count_of(lines, '\n'), 4u) << lines;  // at 5, 10, 15 and 20 s
  EXPECT_EQ(count_of(lines, '\r'), 0u) << lines;
  EXPECT_NE(lines.find("render: 5/100 frames (5%), 1.0 fps, 1:35 left\n"), std::string::npos)
      << lines;
  EXPECT_NE(lines.find("render: 20/100 frames (20%)"), std::string::npos) << lines;

  progress.finish();
  const std::string all = out.str();
  EXPECT_EQ(all.substr(lines.size()), "render: 20 of 100 frames in 20.0 s (1.0 fps)\n");
  progress.finish();  // only the first call prints
  EXPECT_EQ(out.str(), all);
}

TEST(ProgressReporter, NothingBeforeTheFirstInterval) {
  FakeClock clock;
  std::ostringstream out;
  ProgressReporter progress(10, "render", false, false, &out, clock.function());
  clock.now += 4s;
  progress.update(10);
  EXPECT_EQ(out.str(), "");
  progress.finish();
  EXPECT_EQ(out.str(), "render: 10 frames in 4.0 s (2.5 fps)\n");
}

TEST(ProgressReporter, QuietPrintsNothing) {
  for (const bool terminal : {false, true}) {
    FakeClock clock;
    std::ostringstream out;
    {
      ProgressReporter progress(50, "render", /*quiet=*/true, terminal, &out, clock.function());
      for (int done = 1; done <= 50; ++done) {
        clock.now += 1s;
        progress.update(done);
      }
      progress.finish();
    }
    EXPECT_EQ(out.str(), "") << "terminal=" << terminal;
  }
}

TEST(ProgressReporter, TerminalRedrawsInPlaceAtMostTenTimesASecond) {
  FakeClock clock;
  std::ostringstream out;
  ProgressReporter progress(200, "render", false, /*is_terminal=*/true, &out, clock.function());
  for (int done = 1; done <= 100; ++done) {  // 100 updates in 1 s
    clock.now += 10ms;
    progress.update(done);
  }
  const std::string live = out.str();
  EXPECT_EQ(count_of(live, '\n'), 0u) << live;
  EXPECT_GE(count_of(live, '\r'), 2u) << live;
  EXPECT_LE(count_of(live, '\r'), 11u) << live;
  EXPECT_NE(live.find("\rrender ["), std::string::npos) << live;
  EXPECT_NE(live.find("91/200 45%  100.0 fps  0:01 left"), std::string::npos) << live;

  progress.finish();  // redraws the final state the rate limit skipped, then ends the line
  const std::string all = out.str();
  EXPECT_NE(all.find("\rrender [############............] 100/200 50%  100.0 fps  0:01 left\n"),
            std::string::npos)
      << all;
  EXPECT_EQ(all.back(), '\n');
  EXPECT_NE(all.find("render: 100 of 200 frames in 1.0 s (100.0 fps)\n"), std::string::npos) << all;
}

TEST(ProgressReporter, TerminalShowsTheLastFrameAndBlanksLeftovers) {
  FakeClock clock;
  std::ostringstream out;
  ProgressReporter progress(3, "r", false, true, &out, clock.function());
  clock.now += 1s;
  progress.update(1);  // long line: has fps and time left
  clock.now += 1ms;
  progress.update(3);  // the final count is drawn despite the rate limit
  const std::string text = out.str();
  const std::size_t second = text.rfind('\r');
  ASSERT_NE(second, std::string::npos);
  const std::string first_bar = text.substr(1, second - 1);
  const std::string last_bar = text.substr(second + 1);
  EXPECT_NE(last_bar.find("3/3 100%"), std::string::npos) << last_bar;
  EXPECT_EQ(last_bar.find("left"), std::string::npos) << last_bar;
  EXPECT_GE(last_bar.size(), first_bar.size());  // padded over the old text
}

TEST(ProgressReporter, DestructorEndsALiveBarLine) {
  FakeClock clock;
  std::ostringstream out;
  {
    ProgressReporter progress(5, "render", false, true, &out, clock.function());
    progress.update(1);
  }
  EXPECT_EQ(out.str().back(), '\n');
  EXPECT_EQ(out.str().find("frames in"), std::string::npos);  // no summary
}

TEST(ProgressReporter, LongRunsUseClockTime) {
  FakeClock clock;
  std::ostringstream out;
  ProgressReporter progress(7200, "render", false, false, &out, clock.function());
  clock.now += 3723s;
  progress.update(3600);
  progress.finish();
  EXPECT_NE(out.str().find("1:02:03 left"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("in 1:02:03"), std::string::npos) << out.str();
}

// The phases before the first frame (planning, trims, baking a flock)
// count their own things: "render --set flock.count=10000" was silent for
// minutes before its first frame.
TEST(ProgressReporter, APhaseCountsItsOwnUnit) {
  FakeClock clock;
  std::ostringstream out;
  ProgressReporter progress(10000, "bake", false, false, &out, clock.function());
  progress.set_unit("butterflies");
  clock.now += 5s;
  progress.update(2000);
  progress.finish();
  const std::string lines = out.str();
  EXPECT_NE(lines.find("bake: 2000/10000 butterflies (20%), 400.0 butterflies/s, 0:20 left\n"),
            std::string::npos)
      << lines;
  EXPECT_NE(lines.find("butterflies in"), std::string::npos) << lines;
}

TEST(PhaseProgress, QuietGivesTheWorkNoCallback) {
  PhaseProgress quiet("plan", "wing beats", /*quiet=*/true);
  EXPECT_FALSE(quiet.callback());
  PhaseProgress shown("plan", "wing beats", /*quiet=*/false);
  EXPECT_TRUE(shown.callback());
}

}  // namespace
}  // namespace papilio::clip
