// significant(): %.Ng's text, one NaN, digits clamped, and 17 digits reading back bit for bit.
#include "bioaware/core/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

using bioaware::significant;

TEST(NumberText, SignificantDigitsAsPrintfWritesThem) {
  EXPECT_EQ(significant(1.0 / 3.0, 3), "0.333");
  EXPECT_EQ(significant(2.5e-3, 3), "0.0025");   // no trailing zeros
  EXPECT_EQ(significant(123456.0, 3), "1.23e+05");
  EXPECT_EQ(significant(-0.015625, 4), "-0.01562");  // round half to even on the binary value
  EXPECT_EQ(significant(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(significant(std::numeric_limits<double>::infinity(), 3), "inf");
}

TEST(NumberText, EveryNanIsOneWordAndDigitsAreClamped) {
  EXPECT_EQ(significant(std::nan(""), 3), "nan");
  EXPECT_EQ(significant(-std::nan(""), 3), "nan");
  EXPECT_EQ(significant(1.0 / 3.0, 0), "0.3");                   // at least one digit
  EXPECT_EQ(significant(1.0 / 3.0, 40), significant(1.0 / 3.0, 17));  // at most 17
}

TEST(NumberText, SeventeenDigitsReadBackAsTheSameDouble) {
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  for (int i = 0; i < 10000; ++i) {
    const double x = mantissa(rng) * std::pow(10.0, exponent(rng));
    EXPECT_EQ(std::stod(significant(x, 17)), x) << significant(x, 17);
  }
}
