#pragma once
// Rows of a time and a 3-vector, as a guide (t,x,y,z in s and m) or a wind
// series (t,x,y,z in s and m/s) has them: the columns found by name in any
// order, more columns ignored, every number finite and within its bounds.

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

namespace papilio::io {

struct TimedRowsFormat {
  std::string_view columns;     // for messages: "a guide has columns t,x,y,z"
  std::string_view time_what;   // the time as messages name it: "t" or "t (s)"
  std::string_view value_unit;  // after x, y or z in messages: "" or " (m/s)"
  double max_time_s = 0;        // t in [0, max_time_s]
  double max_abs_value = 0;     // x, y, z in [-max_abs_value, max_abs_value]
  std::size_t max_rows = 0;
  bool needs_rows = false;       // else a header alone is no rows
  bool increasing_time = false;  // t strictly increases from row to row
};

struct TimedRow {
  double t_s = 0;
  std::array<double, 3> xyz{};
};

// InputError naming `source`, the line, the column and what is allowed.
std::vector<TimedRow> parse_timed_rows(std::string_view text, std::string_view source,
                                       const TimedRowsFormat& format);

}  // namespace papilio::io
