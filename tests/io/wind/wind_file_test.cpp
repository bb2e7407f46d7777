// Wind time series as a user writes them: columns by name, and the exit-2
// cases naming the file, the line and what is allowed.
#include "io/wind/wind_file.h"

#include <fstream>

#include <gtest/gtest.h>

#include "support/command_line.h"
#include "support/input_error_of.h"

namespace papilio::io {
namespace {

using testing::input_error_of;

TEST(WindFile, ReadsColumnsByNameInAnyOrder) {
  const auto keys = parse_wind_csv("z,t,y,x,note\n0,0,0,0,calm\n-2,1.5,0.25,1,gusting\n", "w.csv");
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[1].t_s, 1.5);
  EXPECT_EQ(keys[1].wind.x_m_s, 1.0);
  EXPECT_EQ(keys[1].wind.y_m_s, 0.25);
  EXPECT_EQ(keys[1].wind.z_m_s, -2.0);
}

TEST(WindFile, BadFilesNameTheFileLineAndWhatIsAllowed) {
  const std::pair<const char*, const char*> cases[] = {
      {"t,x,z\n0,0,0\n", "w.csv: the header has no column 'y' (a wind file has columns t,x,y,z"},
      {"t,x,y,z\n", "w.csv: no rows after the header"},
      {"t,x,y,z\n0,0,0,0\n0,0,0,1\n", "w.csv:3: t must increase from row to row; 0 s follows 0 s"},
      {"t,x,y,z\n-1,0,0,0\n", "w.csv:2: t (s) must be in [0, 100000], got -1"},
      {"t,x,y,z\n0,0,101,0\n", "w.csv:2: y (m/s) must be in [-100, 100], got 101"},
      {"t,x,y,z\n0,0,nan,0\n", "w.csv:2: column 'y' must be a finite number"},
  };
  for (const auto& [text, message] : cases)
    EXPECT_NE(input_error_of([&] { parse_wind_csv(text, "w.csv"); }).find(message),
              std::string::npos)
        << text << " gave: " << input_error_of([&] { parse_wind_csv(text, "w.csv"); });
}

TEST(WindFile, AFileWithAByteOrderMarkReads) {
  const auto file = testing::fresh_folder("io", "wind_bom") / "w.csv";
  std::ofstream(file, std::ios::binary) << "\xEF\xBB\xBFt,x,y,z\n0,1,0,0\n2,3,0,0\n";
  const auto keys = read_wind_csv(file);
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[1].wind.x_m_s, 3.0);
}

TEST(WindFile, AColumnTwiceAndCloseTimesAreNamedExactly) {
  EXPECT_EQ(input_error_of([] { parse_wind_csv("t,x,y,z,t\n0,0,0,0,1\n", "w.csv"); }),
            "w.csv: the header has column 't' more than once, as columns 1 and 5 (a wind file "
            "has columns t,x,y,z, each once)");
  EXPECT_EQ(input_error_of(
                [] { parse_wind_csv("t,x,y,z\n1.0000002,0,0,0\n1.0000001,0,0,0\n", "w.csv"); }),
            "w.csv:3: t must increase from row to row; 1.0000001 s follows 1.0000002 s");
  EXPECT_NE(input_error_of([] {
              parse_wind_csv("t,x,y,z\n0,0,0,100.0000001\n", "w.csv");
            }).find("z (m/s) must be in [-100, 100], got 100.0000001"),
            std::string::npos);
}

}  // namespace
}  // namespace papilio::io
