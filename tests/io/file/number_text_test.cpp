// Numbers in files: the shortest text that reads back.
#include "io/file/number_text.h"

#include <gtest/gtest.h>

namespace papilio::io {
namespace {

TEST(NumberText, AFileNumberIsTheShortestThatReadsBack) {
  std::string out;
  append_number(out, 0.1 + 0.2);
  out += ',';
  append_number(out, 100000);
  EXPECT_EQ(out, "0.30000000000000004,1e+05");
}

}  // namespace
}  // namespace papilio::io
