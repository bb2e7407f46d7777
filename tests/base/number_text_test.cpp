// Numbers in messages: %g's short form, with the digits a double needs to read
// back; in plots and the planner's messages, %g at a chosen precision.
#include "base/number_text.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace papilio {
namespace {

TEST(NumberText, AMessageNumberIsShortAndReadsBack) {
  EXPECT_EQ(message_number(100000), "100000");
  EXPECT_EQ(message_number(3600), "3600");
  EXPECT_EQ(message_number(0.025), "0.025");
  EXPECT_EQ(message_number(-1), "-1");
  EXPECT_EQ(message_number(1e308), "1e+308");
  EXPECT_EQ(message_number(180.0000001), "180.0000001");
  EXPECT_EQ(message_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(message_number(1e-7), "1e-07");
  EXPECT_EQ(message_number(std::numeric_limits<double>::infinity()), "inf");
  for (const double v : {1.0 / 12000, 1.0 / 3, -2.5e-300, 123456789.123})
    EXPECT_EQ(std::stod(message_number(v)), v) << message_number(v);
}

TEST(NumberText, NumberTextIsPercentGAtItsPrecision) {
  EXPECT_EQ(number_text(4.3812, 3), "4.38");
  EXPECT_EQ(number_text(1.5, 3), "1.5");
  EXPECT_EQ(number_text(1e308), "1e+308");
  EXPECT_EQ(number_text(180.0000001), "180");
  EXPECT_EQ(number_text(0.000083333), "8.3333e-05");
}

}  // namespace
}  // namespace papilio
