#include "clip/frame_progress.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "base/input_error.h"

#include "support/fake_clock.h"

namespace papilio::clip {
namespace {

using namespace std::chrono_literals;

using testing::FakeClock;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(FrameProgress, OpenjdPrintsAStatusPerPhaseAndThePercentOnDiskPerFrame) {
  std::ostringstream out;
  FrameProgress progress(ProgressFormat::openjd, /*quiet=*/true, &out);
  progress.status("preparing the clip");
  progress.start(8);
  progress.skipped(0);  // on disk already: done, as far as the task goes
  for (std::int64_t f = 1; f < 8; ++f) {
    progress.submitted();  // handed to the encoders: not yet on disk, no line
    progress.written(f);
  }
  progress.finish(1);
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 12u) << out.str();
  EXPECT_EQ(lines[0], "openjd_status: preparing the clip");
  EXPECT_EQ(lines[1], "openjd_status: rendering 8 frames");
  EXPECT_EQ(lines[2], "openjd_progress: 0.00");
  EXPECT_EQ(lines[3], "openjd_progress: 12.50");
  EXPECT_EQ(lines[5], "openjd_progress: 37.50");
  EXPECT_EQ(lines[10], "openjd_progress: 100.00");
  EXPECT_EQ(lines[11], "openjd_status: done: 7 frames written, 1 skipped");
  // The spec's form: "openjd_progress: " then a number in [0, 100].
  for (std::size_t i = 2; i <= 10; ++i) {
    ASSERT_EQ(lines[i].rfind("openjd_progress: ", 0), 0u) << lines[i];
    const double percent = std::stod(lines[i].substr(17));
    EXPECT_GE(percent, 0.0);
    EXPECT_LE(percent, 100.0);
  }
}

TEST(FrameProgress, AnInterruptedOpenjdRunEndsWithWhatIsOnDisk) {
  std::ostringstream out;
  FrameProgress progress(ProgressFormat::openjd, /*quiet=*/true, &out);
  progress.start(100);
  progress.written(0);
  progress.written(1);
  progress.submitted();  // queued, then dropped by the stop: never written
  progress.interrupted();
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[lines.size() - 2], "openjd_progress: 2.00");
  EXPECT_EQ(lines.back(), "openjd_status: interrupted: 2 frames written, 0 skipped, of 100");
}

TEST(FrameProgress, JsonIsAnObjectAFinishedFrameWithTheRateOfTheFramesRendered) {
  FakeClock clock;
  std::ostringstream out;
  FrameProgress progress(ProgressFormat::json, /*quiet=*/true, &out, clock.function());
  progress.status("not printed: json has no phases");
  progress.start(10);
  progress.skipped(0);  // took no time: no rate yet
  clock.now += 1s;
  progress.written(3);  // the workers finish out of order; "done" only counts
  clock.now += 1s;
  progress.written(1);
  progress.finish(1);
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 3u) << out.str();
  const auto first = nlohmann::json::parse(lines[0]);
  EXPECT_EQ(first["frame"], 0);
  EXPECT_EQ(first["done"], 1);
  EXPECT_EQ(first["total"], 10);
  EXPECT_TRUE(first["fps"].is_null());
  EXPECT_TRUE(first["eta_s"].is_null());
  EXPECT_EQ(first["skipped"], true);
  const auto second = nlohmann::json::parse(lines[1]);
  EXPECT_EQ(second["frame"], 3);
  EXPECT_EQ(second["done"], 2);
  EXPECT_DOUBLE_EQ(second["fps"].get<double>(), 1.0);  // 1 rendered in 1 s
  EXPECT_DOUBLE_EQ(second["eta_s"].get<double>(), 8.0);
  EXPECT_FALSE(second.contains("skipped"));
  const auto third = nlohmann::json::parse(lines[2]);
  EXPECT_EQ(third["frame"], 1);
  EXPECT_EQ(third["done"], 3);
  EXPECT_DOUBLE_EQ(third["fps"].get<double>(), 1.0);  // 2 in 2 s
  EXPECT_DOUBLE_EQ(third["eta_s"].get<double>(), 7.0);
  // Short decimals, as a scheduler's parser expects.
  EXPECT_EQ(lines[1], R"({"frame":3,"done":2,"total":10,"fps":1.0,"eta_s":8.0})");
}

TEST(FrameProgress, LinesFromManyWorkersStayWholeAndCountEveryFrame) {
  std::ostringstream out;
  FrameProgress progress(ProgressFormat::json, /*quiet=*/true, &out);
  progress.start(400);
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w)
    workers.emplace_back([&progress, w] {
      for (int k = 0; k < 100; ++k) progress.written(w * 100 + k);
    });
  for (auto& t : workers) t.join();
  const std::vector<std::string> lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 400u);
  std::int64_t last_done = 0;
  for (const std::string& line : lines) {
    const auto j = nlohmann::json::parse(line);  // throws on a torn line
    EXPECT_EQ(j["done"].get<std::int64_t>(), last_done + 1);
    last_done = j["done"];
  }
}

TEST(FrameProgress, HumanPrintsNothingOnStdout) {
  std::ostringstream out;
  FrameProgress progress(ProgressFormat::human, /*quiet=*/true, &out);
  progress.status("a phase");
  progress.start(2);
  progress.submitted();
  progress.written(0);
  progress.finish(0);
  EXPECT_EQ(out.str(), "");
}

TEST(FrameProgress, AnUnknownFormatNamesTheOptionAndTheAllowedOnes) {
  EXPECT_EQ(parse_progress_format("openjd"), ProgressFormat::openjd);
  try {
    parse_progress_format("xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--progress 'xml'"), std::string::npos) << what;
    EXPECT_NE(what.find("human"), std::string::npos) << what;
    EXPECT_NE(what.find("openjd"), std::string::npos) << what;
    EXPECT_NE(what.find("json"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace papilio::clip
