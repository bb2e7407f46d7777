// The CSV table every reader of a user's CSV shares: a UTF-8 byte order mark is
// no part of the header, a column looked up by name must be there once, and
// numbers in its messages read as the user wrote them.
#include "io/file/csv_table.h"

#include <gtest/gtest.h>

#include "support/input_error_of.h"

namespace papilio::io {
namespace {

using testing::input_error_of;

constexpr std::string_view kBom = "\xEF\xBB\xBF";

TEST(CsvTable, AByteOrderMarkIsNoPartOfTheFirstColumnsName) {
  const std::string text = std::string(kBom) + "t,x\r\n0,1\r\n";
  const CsvTable table = parse_csv(text, "b.csv", 10);
  ASSERT_EQ(table.header.size(), 2u);
  EXPECT_EQ(table.header[0], "t");
  EXPECT_EQ(csv_column(table, "t", "b.csv", "t,x"), 0u);
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.rows[0].line, 2u);  // the mark does not shift line numbers
}

TEST(CsvTable, OnlyOneByteOrderMarkIsStripped) {
  const std::string text = std::string(kBom) + std::string(kBom) + "t\n0\n";
  EXPECT_EQ(parse_csv(text, "b.csv", 10).header[0], std::string(kBom) + "t");
}

TEST(CsvTable, AColumnLookedUpTwiceNamesBothPlaces) {
  const std::string text = "t,x,note,x\n0,1,a,2\n";
  const CsvTable table = parse_csv(text, "d.csv", 10);
  EXPECT_EQ(input_error_of([&] { csv_column(table, "x", "d.csv", "a file has columns t,x"); }),
            "d.csv: the header has column 'x' more than once, as columns 2 and 4 (a file has "
            "columns t,x, each once)");
  // A column of one name is found as before.
  EXPECT_EQ(csv_column(table, "note", "d.csv", "a file has columns t,x"), 2u);
}

TEST(CsvTable, AMissingColumnShowsAShortenedHeader) {
  // The table's fields are views into the text, which must outlive it.
  const std::string text = "t," + std::string(5000, 'q') + "\n";
  const CsvTable table = parse_csv(text, "m.csv", 10);
  const std::string message = input_error_of([&] { csv_column(table, "x", "m.csv", "t,x"); });
  EXPECT_NE(message.find("m.csv: the header has no column 'x' (t,x; the header is 't,qqq"),
            std::string::npos)
      << message;
  EXPECT_LT(message.size(), 300u);
}

TEST(CsvTable, BoundsMessagesShowNumbersAsTheyReadBack) {
  const std::string where = "n.csv:2: ";
  EXPECT_EQ(input_error_of([&] { csv_within(1e308, -1e4, 1e4, "x", where); }),
            "n.csv:2: x must be in [-10000, 10000], got 1e+308");
  EXPECT_EQ(input_error_of([&] { csv_within(180.0000001, -180, 180, "phi", where); }),
            "n.csv:2: phi must be in [-180, 180], got 180.0000001");
  EXPECT_EQ(csv_within(180, -180, 180, "phi", where), 180.0);
}

}  // namespace
}  // namespace papilio::io
