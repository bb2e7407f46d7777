#include "io/file/timed_rows.h"

#include <string>

#include "base/input_error.h"
#include "base/number_text.h"
#include "base/stop_request.h"
#include "io/file/csv_table.h"
#include "io/file/number_text.h"

namespace papilio::io {

std::vector<TimedRow> parse_timed_rows(std::string_view text, std::string_view source,
                                       const TimedRowsFormat& format) {
  const CsvTable table = parse_csv(text, source, format.max_rows);
  if (format.needs_rows && table.rows.empty())
    throw InputError(std::string(source) + ": no rows after the header (" +
                     std::string(format.columns) + ")");
  constexpr std::array<std::string_view, 3> kNames = {"x", "y", "z"};
  const std::size_t t = csv_column(table, "t", source, format.columns);
  std::array<std::size_t, 3> xyz{};
  std::array<std::string, 3> what;  // "x (m/s)"
  for (std::size_t c = 0; c < 3; ++c) {
    xyz[c] = csv_column(table, kNames[c], source, format.columns);
    what[c] = std::string(kNames[c]) + std::string(format.value_unit);
  }
  std::vector<TimedRow> rows;
  rows.reserve(table.rows.size());
  const double lim = format.max_abs_value;
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if ((i & 0xFFFF) == 0) throw_if_stop_requested();
    const CsvRow& row = table.rows[i];
    const std::string where = std::string(source) + ":" + std::to_string(row.line) + ": ";
    TimedRow r;
    r.t_s = csv_within(csv_number(row, t, table, source), 0, format.max_time_s, format.time_what,
                       where);
    if (format.increasing_time && !rows.empty() && r.t_s <= rows.back().t_s)
      throw InputError(where + "t must increase from row to row; " + message_number(r.t_s) +
                       " s follows " + message_number(rows.back().t_s) + " s");
    for (std::size_t c = 0; c < 3; ++c)
      r.xyz[c] = csv_within(csv_number(row, xyz[c], table, source), -lim, lim, what[c], where);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace papilio::io
