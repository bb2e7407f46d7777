// Control schedule files: what is written reads back to the same schedule bit
// for bit, and every kind of bad row is exit 2 naming the line and the column.
#include "io/controls/control_file.h"

#include <fstream>

#include <gtest/gtest.h>

#include "support/command_line.h"
#include "support/input_error_of.h"

namespace papilio::io {
namespace {

using physics::ControlSchedule;

const physics::StrokeParams kStroke{};
const physics::SimulationParams kSimulation{};

ControlSchedule parse(const std::string& text) {
  return parse_control_schedule(text, "c.csv", kStroke, kSimulation);
}

TEST(ControlFile, WhatIsWrittenReadsBackBitForBit) {
  ControlSchedule c = physics::constant_schedule(kStroke, 12.77, 0.0, 1.0);
  c.half_strokes[3].phi_deg = 0.1 + 0.2;  // a double with no short decimal
  c.half_strokes[4].bank_deg = -17.000000000000004;
  const ControlSchedule back = parse(control_schedule_csv(c, kStroke));
  ASSERT_EQ(back.half_strokes.size(), c.half_strokes.size());
  for (std::size_t k = 0; k < c.half_strokes.size(); ++k) {
    EXPECT_EQ(back.half_strokes[k].phi_deg, c.half_strokes[k].phi_deg) << k;
    EXPECT_EQ(back.half_strokes[k].bank_deg, c.half_strokes[k].bank_deg) << k;
  }
  EXPECT_EQ(back.end_s, 1.0);
}

TEST(ControlFile, TheIssuesExampleRowsAndExtraColumnsRead) {
  const ControlSchedule c = parse(
      "t_start_s,t_end_s,stroke,phi_deg,bank_deg,amplitude_deg\r\n"
      "0,0.025,up,12.77,0,90\r\n"
      "0.025,0.075,down,0,0,90\r\n"
      "0.075,0.1,up,12.77,5,90\r\n");
  ASSERT_EQ(c.half_strokes.size(), 3u);
  EXPECT_EQ(c.half_strokes[2].bank_deg, 5.0);
  EXPECT_DOUBLE_EQ(c.end_s, 0.1);
}

TEST(ControlFile, BadSchedulesNameTheLineAndWhatIsAllowed) {
  const std::string header = "t_start_s,t_end_s,stroke,phi_deg,bank_deg\n";
  struct Case {
    std::string text, says;
  } cases[] = {
      {"t,y\n0,1\n", "the header must begin t_start_s,t_end_s,stroke,phi_deg,bank_deg"},
      {header, "no rows"},
      {header + "0,0.025,up,12.77\n", "c.csv:2: 4 fields; the header has 5"},
      {header + "0,0.03,up,12.77,0\n0.03,0.075,down,0,0\n",
       "t_end_s of half-stroke 0 must be 0.025"},
      {header + "0,0.025,down,12.77,0\n", "stroke of half-stroke 0 must be 'up'"},
      {header + "0,0.025,up,nan,0\n", "c.csv:2: column 'phi_deg' must be a finite number"},
      {header + "0,0.025,up,12.77x,0\n", "got '12.77x'"},
      {header + "0,0.025,up,181,0\n", "phi_deg must be within ±180"},
      {header + "0,0.025,up,0,90\n", "bank_deg must be within ±89"},
      {header + "0,0.025,up,0,0\n0.025,0.2,down,0,0\n", "at or before the reversal at 0.075"},
      {header + "0,0.025,up,0,0\n0.025,0.03001,down,0,0\n",
       "a whole number of simulation.time_step_s"},
  };
  for (const Case& c : cases) {
    const std::string message = testing::input_error_of([&] { parse(c.text); });
    EXPECT_NE(message.find(c.says), std::string::npos) << "got: " << message;
  }
}

TEST(ControlFile, AFileWithAByteOrderMarkReads) {
  const auto file = testing::fresh_folder("io", "controls_bom") / "c.csv";
  std::ofstream(file, std::ios::binary)
      << "\xEF\xBB\xBFt_start_s,t_end_s,stroke,phi_deg,bank_deg\r\n"
         "0,0.025,up,12.77,0\r\n";
  const ControlSchedule c = read_control_schedule(file, kStroke, kSimulation);
  ASSERT_EQ(c.half_strokes.size(), 1u);
  EXPECT_EQ(c.half_strokes[0].phi_deg, 12.77);
}

TEST(ControlFile, NumbersInMessagesAreShortAndExact) {
  const std::string header = "t_start_s,t_end_s,stroke,phi_deg,bank_deg\n";
  const std::pair<std::string, std::string> cases[] = {
      {header + "0,0.025,up,180.0000001,0\n", "phi_deg must be within ±180, got 180.0000001"},
      {header + "0,0.025,up,0,-1e308\n", "bank_deg must be within ±89, got -1e+308"},
      {header + "0,0.0251,up,0,0\n0.0251,0.075,down,0,0\n",
       "t_end_s of half-stroke 0 must be 0.025 (stroke reversals are at (2k+1)/(4f) s), got "
       "0.0251"},
      {header + "0,0.025,up,0,0\n0.025,1e300,down,0,0\n",
       "at or before the reversal at 0.075 s, got 1e+300"},
  };
  for (const auto& [text, says] : cases) {
    const std::string message = testing::input_error_of([&] { parse(text); });
    EXPECT_NE(message.find(says), std::string::npos) << "got: " << message;
  }
}

TEST(ControlFile, TheFileIsBoundedAndMustBeRegular) {
  const std::string message =
      testing::input_error_of([] { read_control_schedule("/dev/zero", kStroke, kSimulation); });
  EXPECT_NE(message.find("control schedule '/dev/zero' cannot be read"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace papilio::io
