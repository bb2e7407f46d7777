#include "io/wind/wind_file.h"

#include "io/file/text_file.h"
#include "io/file/timed_rows.h"

namespace papilio::io {
namespace {

constexpr std::uintmax_t kMaxWindCsvBytes = std::uintmax_t{256} << 20;

constexpr TimedRowsFormat kWindFormat{
    .columns = "a wind file has columns t,x,y,z",
    .time_what = "t (s)",
    .value_unit = " (m/s)",
    .max_time_s = 1e5,
    .max_abs_value = 100.0,  // as air.wind_m_s
    .max_rows = kMaxWindRows,
    .needs_rows = true,
    .increasing_time = true,  // the series is linear between rows
};

}  // namespace

std::vector<physics::WindKey> parse_wind_csv(std::string_view text, std::string_view source) {
  const std::vector<TimedRow> rows = parse_timed_rows(text, source, kWindFormat);
  std::vector<physics::WindKey> keys;
  keys.reserve(rows.size());
  for (const TimedRow& r : rows) keys.push_back({r.t_s, {r.xyz[0], r.xyz[1], r.xyz[2]}});
  return keys;
}

std::vector<physics::WindKey> read_wind_csv(const std::filesystem::path& file) {
  return parse_wind_csv(read_text_file(file, kMaxWindCsvBytes, "wind file"), file.string());
}

}  // namespace papilio::io
