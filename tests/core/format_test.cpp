// Tests for furrow::Fixed and furrow::Shortest: printf's decimals, shortest round trips.
#include "furrow/core/format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

namespace furrow {
namespace {

TEST(Fixed, PrintfDecimals) {
  EXPECT_EQ(Fixed(1.23456, 3), "1.235");
  EXPECT_EQ(Fixed(2.0, 0), "2");
  EXPECT_EQ(Fixed(-0.5, 1), "-0.5");
  EXPECT_EQ(Fixed(1403715273.262142976, 9), "1403715273.262142897");
  EXPECT_EQ(Fixed(std::numeric_limits<double>::quiet_NaN(), 2), "nan");
}

TEST(Shortest, ReadsBackExactly) {
  EXPECT_EQ(Shortest(0.1), "0.1");
  EXPECT_EQ(Shortest(100.0), "100");
  EXPECT_EQ(Shortest(1e20), "1e+20");
  EXPECT_EQ(Shortest(std::numeric_limits<double>::infinity()), "inf");
  for (double v : {M_PI, 1.0 / 3.0, -123456.789e-10, 1e300})
    EXPECT_EQ(std::stod(Shortest(v)), v) << Shortest(v);
}

}  // namespace
}  // namespace furrow
