#include "io/file/csv_table.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "base/input_error.h"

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
std::string quoted(std::string_view s) {
  constexpr std::size_t kMaxShown = 40;
  if (s.size() > kMaxShown) return "'" + std::string(s.substr(0, kMaxShown)) + "...'";
  return "'" + std::string(s) + "'";
}

}  // namespace

CsvTable parse_csv(std::string_view text, std::string_view source, std::size_t max_rows) {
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
  if (v < lo || v > hi) {
    std::ostringstream s;
    s << where << what << " must be in [" << lo << ", " << hi << "], got " << v;
    throw InputError(s.str());
  }
  return v;
}

std::size_t csv_column(const CsvTable& table, std::string_view name, std::string_view source,
                       std::string_view expected) {
  for (std::size_t c = 0; c < table.header.size(); ++c)
    if (table.header[c] == name) return c;
  std::string found;
  for (std::string_view h : table.header) {
    if (!found.empty()) found += ',';
    found.append(h);
  }
  throw InputError(std::string(source) + ": the header has no column '" + std::string(name) +
                   "' (" + std::string(expected) + "; the header is '" + found + "')");
}

}  // namespace papilio::io
