// Rows of t,x,y,z as a guide or a wind file has them: columns by name, each
// bound and each option of the format said in the messages.
#include "io/file/timed_rows.h"

#include <gtest/gtest.h>

#include "support/input_error_of.h"

namespace papilio::io {
namespace {

using testing::input_error_of;

constexpr TimedRowsFormat kLoose{
    .columns = "a file has columns t,x,y,z",
    .time_what = "t",
    .value_unit = " (m)",
    .max_time_s = 10,
    .max_abs_value = 5,
    .max_rows = 3,
};

TimedRowsFormat strict() {
  TimedRowsFormat f = kLoose;
  f.needs_rows = true;
  f.increasing_time = true;
  return f;
}

TEST(TimedRows, ReadsColumnsByNameInAnyOrder) {
  const auto rows = parse_timed_rows("\xEF\xBB\xBFy,t,note,z,x\n1,0,a,3,2\n", "r.csv", kLoose);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].t_s, 0.0);
  EXPECT_EQ(rows[0].xyz, (std::array<double, 3>{2, 1, 3}));
}

TEST(TimedRows, RowsAndOrderAreAskedForOnlyByTheFormat) {
  EXPECT_TRUE(parse_timed_rows("t,x,y,z\n", "r.csv", kLoose).empty());
  EXPECT_EQ(parse_timed_rows("t,x,y,z\n1,0,0,0\n1,0,0,0\n", "r.csv", kLoose).size(), 2u);
  EXPECT_EQ(input_error_of([] { parse_timed_rows("t,x,y,z\n", "r.csv", strict()); }),
            "r.csv: no rows after the header (a file has columns t,x,y,z)");
  EXPECT_EQ(input_error_of([] {
              parse_timed_rows("t,x,y,z\n1.0000002,0,0,0\n1.0000001,0,0,0\n", "r.csv", strict());
            }),
            "r.csv:3: t must increase from row to row; 1.0000001 s follows 1.0000002 s");
}

TEST(TimedRows, BadRowsNameTheLineTheColumnAndTheBound) {
  const std::pair<const char*, const char*> cases[] = {
      {"t,x,y\n0,0,0\n", "r.csv: the header has no column 'z' (a file has columns t,x,y,z;"},
      {"t,x,y,z,y\n0,0,0,0,0\n", "r.csv: the header has column 'y' more than once"},
      {"t,x,y,z\n11,0,0,0\n", "r.csv:2: t must be in [0, 10], got 11"},
      {"t,x,y,z\n0,0,0,-5.5\n", "r.csv:2: z (m) must be in [-5, 5], got -5.5"},
      {"t,x,y,z\n0,inf,0,0\n", "r.csv:2: column 'x' must be a finite number"},
      {"t,x,y,z\n0,0,0,0\n1,0,0,0\n2,0,0,0\n3,0,0,0\n", "r.csv:5: more than 3 rows"},
  };
  for (const auto& [text, message] : cases) {
    const std::string got = input_error_of([&] { parse_timed_rows(text, "r.csv", kLoose); });
    EXPECT_NE(got.find(message), std::string::npos) << text << " gave: " << got;
  }
}

}  // namespace
}  // namespace papilio::io
