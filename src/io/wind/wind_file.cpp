#include "io/wind/wind_file.h"

#include <cmath>
#include <sstream>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/file/csv_table.h"
#include "io/file/text_file.h"

namespace papilio::io {
namespace {

constexpr std::uintmax_t kMaxWindCsvBytes = std::uintmax_t{256} << 20;
constexpr double kMaxWindTimeS = 1e5;
constexpr double kMaxWindM_S = 100.0;  // as air.wind_m_s
constexpr std::string_view kColumns = "a wind file has columns t,x,y,z";

}  // namespace

std::vector<physics::WindKey> parse_wind_csv(std::string_view text, std::string_view source) {
  const CsvTable table = parse_csv(text, source, kMaxWindRows);
  if (table.rows.empty())
    throw InputError(std::string(source) + ": no rows after the header (" + std::string(kColumns) +
                     ")");
  const std::size_t t = csv_column(table, "t", source, kColumns),
                    x = csv_column(table, "x", source, kColumns),
                    y = csv_column(table, "y", source, kColumns),
                    z = csv_column(table, "z", source, kColumns);
  std::vector<physics::WindKey> keys;
  keys.reserve(table.rows.size());
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    if ((i & 0xFFFF) == 0) throw_if_stop_requested();
    const CsvRow& row = table.rows[i];
    const std::string where = std::string(source) + ":" + std::to_string(row.line) + ": ";
    physics::WindKey k;
    k.t_s = csv_within(csv_number(row, t, table, source), 0.0, kMaxWindTimeS, "t (s)", where);
    if (!keys.empty() && k.t_s <= keys.back().t_s) {
      std::ostringstream s;
      s << where << "t must increase from row to row; " << k.t_s << " s follows "
        << keys.back().t_s << " s";
      throw InputError(s.str());
    }
    k.wind.x_m_s = csv_within(csv_number(row, x, table, source), -kMaxWindM_S, kMaxWindM_S,
                          "x (m/s)", where);
    k.wind.y_m_s = csv_within(csv_number(row, y, table, source), -kMaxWindM_S, kMaxWindM_S,
                          "y (m/s)", where);
    k.wind.z_m_s = csv_within(csv_number(row, z, table, source), -kMaxWindM_S, kMaxWindM_S,
                          "z (m/s)", where);
    keys.push_back(k);
  }
  return keys;
}

std::vector<physics::WindKey> read_wind_csv(const std::filesystem::path& file) {
  return parse_wind_csv(read_text_file(file, kMaxWindCsvBytes, "wind file"), file.string());
}

}  // namespace papilio::io
