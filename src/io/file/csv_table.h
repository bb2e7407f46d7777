#pragma once
// A small CSV reader for numeric tables a user writes or a DCC tool exports
// (control schedules, guides, wind series): a header row, then rows of plain fields.
// No quoting: none of these files has text with commas. Lines end in \n or \r\n;
// blank lines are skipped; a UTF-8 byte order mark before the header is ignored.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace papilio::io {

struct CsvRow {
  std::size_t line = 0;  // 1-based line number in the file, for messages
  std::vector<std::string_view> fields;
};

struct CsvTable {
  std::vector<std::string_view> header;
  std::vector<CsvRow> rows;  // every row has the header's number of fields
};

// Views into `text`, which must outlive the table. InputError (naming `source`,
// the line, and what is wrong) for a missing header, a row of the wrong width,
// or more than max_rows rows. Fields are trimmed of spaces and tabs.
CsvTable parse_csv(std::string_view text, std::string_view source, std::size_t max_rows);

// The field as a finite double, read in full ("1e3", "-0.5"); InputError naming
// source:line, the column and the text otherwise.
double csv_number(const CsvRow& row, std::size_t column, const CsvTable& table,
                  std::string_view source);

// v itself when lo <= v <= hi; else InputError "<where><what> must be in
// [lo, hi], got v" (where: "file:line: "; numbers as message_number writes them).
double csv_within(double v, double lo, double hi, std::string_view what, const std::string& where);

// The index of the header's column `name`; InputError naming source, the
// columns the file should have (`expected`, as "a guide has columns t,x,y,z")
// and the header it has when there is none, or both places when there are two.
std::size_t csv_column(const CsvTable& table, std::string_view name, std::string_view source,
                       std::string_view expected);

}  // namespace papilio::io
