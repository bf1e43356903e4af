// format_number / format_fixed (model/format_number.hpp): the one policy for numbers shown to people.
#include "huygens/model/format_number.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace huygens {
namespace {

TEST(FormatNumber, SignificantDigitsOrTheShortestRoundTripWhenShorter) {
  EXPECT_EQ(format_number(0.1, 17), "0.1");                        // %.17g would say 0.10000000000000001
  EXPECT_EQ(format_number(0.1 + 0.2, 17), "0.30000000000000004");  // the shortest text of that double
  EXPECT_EQ(format_number(0.1 + 0.2, 6), "0.3");
  EXPECT_EQ(format_number(std::tan(0.225 * M_PI), 4), "0.8541");
  EXPECT_EQ(format_number(12345.0, 4), "12345");  // exact and shorter than 1.234e+04
  EXPECT_EQ(format_number(123456.789, 4), "1.235e+05");
  EXPECT_EQ(format_number(1e-6, 4), "1e-06");
  EXPECT_EQ(format_number(-2.0, 6), "-2");
  EXPECT_EQ(format_number(std::numeric_limits<double>::quiet_NaN(), 4), "nan");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity(), 4), "-inf");
}

TEST(FormatFixed, DecimalsAndNeverMinusZero) {
  EXPECT_EQ(format_fixed(12.5, 2), "12.50");
  EXPECT_EQ(format_fixed(-0.001, 2), "0.00");
  EXPECT_EQ(format_fixed(-0.01, 2), "-0.01");
  EXPECT_EQ(format_fixed(59.6, 0), "60");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 1), "inf");
}

}  // namespace
}  // namespace huygens
