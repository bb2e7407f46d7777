#include "io/file/csv_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "base/input_error.h"
#include "base/number_text.h"
#include "io/file/number_text.h"

namespace papilio::io {
namespace {

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

// Text quoted in a message, cut short: a field may be a megabyte of junk.
std::string quoted(std::string_view s, std::size_t max_shown = 40) {
  if (s.size() > max_shown) return "'" + std::string(s.substr(0, max_shown)) + "...'";
  return "'" + std::string(s) + "'";
}

// Excel and Notepad begin a UTF-8 CSV with a byte order mark; it is no part of
// the first column's name.
std::string_view without_bom(std::string_view text) {
  constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
  if (text.starts_with(kUtf8Bom)) text.remove_prefix(kUtf8Bom.size());
  return text;
}

}  // namespace

CsvTable parse_csv(std::string_view file_text, std::string_view source, std::size_t max_rows) {
  const std::string_view text = without_bom(file_text);
  CsvTable table;
  bool have_header = false;
  std::size_t line_number = 0, start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trimmed(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (line.empty()) continue;
    if (!have_header) {
      table.header = split_fields(line);
      have_header = true;
      continue;
    }
    if (table.rows.size() >= max_rows)
      throw InputError(std::string(source) + ":" + std::to_string(line_number) + ": more than " +
                       std::to_string(max_rows) + " rows; at most " + std::to_string(max_rows) +
                       " are allowed");
    CsvRow row{line_number, split_fields(line)};
    if (row.fields.size() != table.header.size())
      throw InputError(std::string(source) + ":" + std::to_string(line_number) + ": " +
                       std::to_string(row.fields.size()) + " fields; the header has " +
                       std::to_string(table.header.size()));
    table.rows.push_back(std::move(row));
  }
  if (!have_header) throw InputError(std::string(source) + ": empty file; a header row is needed");
  return table;
}

double csv_number(const CsvRow& row, std::size_t column, const CsvTable& table,
                  std::string_view source) {
  const std::string_view text = row.fields[column];
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw InputError(std::string(source) + ":" + std::to_string(row.line) + ": column '" +
                     std::string(table.header[column]) + "' must be a finite number, got " +
                     quoted(text));
  return value;
}

double csv_within(double v, double lo, double hi, std::string_view what, const std::string& where) {
  if (v < lo || v > hi)
    throw InputError(where + std::string(what) + " must be in [" + message_number(lo) + ", " +
                     message_number(hi) + "], got " + message_number(v));
  return v;
}

std::size_t csv_column(const CsvTable& table, std::string_view name, std::string_view source,
                       std::string_view expected) {
  const auto& header = table.header;
  const auto first = std::find(header.begin(), header.end(), name);
  if (first != header.end()) {
    // Reading either of two columns of one name would silently ignore the other.
    const auto second = std::find(first + 1, header.end(), name);
    if (second != header.end())
      throw InputError(std::string(source) + ": the header has column '" + std::string(name) +
                       "' more than once, as columns " +
                       std::to_string(first - header.begin() + 1) + " and " +
                       std::to_string(second - header.begin() + 1) + " (" + std::string(expected) +
                       ", each once)");
    return static_cast<std::size_t>(first - header.begin());
  }
  std::string found;
  for (std::string_view h : header) {
    if (!found.empty()) found += ',';
    found.append(h);
  }
  throw InputError(std::string(source) + ": the header has no column '" + std::string(name) +
                   "' (" + std::string(expected) + "; the header is " + quoted(found, 200) + ")");
}

}  // namespace papilio::io
