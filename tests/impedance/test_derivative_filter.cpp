// Derivative filters against closed-form derivatives of polynomials and sines.
#include <gtest/gtest.h>

#include <cmath>

#include "bioaware/impedance/derivative_filter.hpp"
#include "bioaware/core/error.hpp"

using namespace bioaware::impedance;

TEST(DerivativeFilter, SavitzkyGolayIsExactOnCubics) {
  const double T = 1e-3;
  DerivativeFilter f({DerivativeKind::SavitzkyGolay, 10, 3}, T);
  const auto x = [](double t) { return 2.0 - 3.0 * t + 4.0 * t * t + 5.0 * t * t * t; };
  for (int k = 0; k < 40; ++k) f.push(x(k * T));
  ASSERT_TRUE(f.ready());
  EXPECT_EQ(f.lag(), 10);
  const double tc = (39 - 10) * T;
  EXPECT_NEAR(f.value(0), x(tc), 1e-9);
  EXPECT_NEAR(f.value(1), -3.0 + 8.0 * tc + 15.0 * tc * tc, 1e-6);
  EXPECT_NEAR(f.value(2), 8.0 + 30.0 * tc, 1e-3);
  EXPECT_NEAR(f.value(3), 30.0, 1e-1);
}

TEST(DerivativeFilter, BackwardDifferencesMatch330) {
  const double T = 1e-2;
  DerivativeFilter f({DerivativeKind::BackwardDifference, 0, 3}, T);
  EXPECT_EQ(f.lag(), 0);
  const double xs[] = {1.0, 1.5, 2.5, 4.5};
  for (double x : xs) f.push(x);
  ASSERT_TRUE(f.ready());
  EXPECT_DOUBLE_EQ(f.value(0), 4.5);
  EXPECT_NEAR(f.value(1), (4.5 - 2.5) / T, 1e-9);                       // x^D
  EXPECT_NEAR(f.value(2), ((4.5 - 2.5) - (2.5 - 1.5)) / (T * T), 1e-6);  // (x^D)^D
  EXPECT_NEAR(f.value(3), ((4.5 - 2 * 2.5 + 1.5) - (2.5 - 2 * 1.5 + 1.0)) / (T * T * T), 1e-3);
}

TEST(DerivativeFilter, SavitzkyGolayOnASineIsClose) {
  const double T = 1e-3, w = 2 * M_PI * 2.0;
  DerivativeFilter f({DerivativeKind::SavitzkyGolay, 15, 3}, T);
  for (int k = 0; k < 300; ++k) f.push(std::sin(w * k * T));
  const double tc = (299 - 15) * T;
  EXPECT_NEAR(f.value(1), w * std::cos(w * tc), 1e-3 * w);
  EXPECT_NEAR(f.value(2), -w * w * std::sin(w * tc), 1e-2 * w * w);
}

TEST(DerivativeFilter, BadConfigurationsThrow) {
  EXPECT_THROW(DerivativeFilter({DerivativeKind::SavitzkyGolay, 200, 3}, 1e-3), bioaware::InputError);
  EXPECT_THROW(DerivativeFilter({DerivativeKind::SavitzkyGolay, 5, 2}, 1e-3), bioaware::InputError);
  EXPECT_THROW(DerivativeFilter({DerivativeKind::SavitzkyGolay, 1, 3}, 1e-3), bioaware::InputError);
  EXPECT_THROW(DerivativeFilter({DerivativeKind::BackwardDifference, 0, 3}, 0.0), bioaware::InputError);
}
