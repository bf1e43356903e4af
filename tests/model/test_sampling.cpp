// model/sampling.hpp: the one sample count, and the round-off case that two rules used to disagree on.
#include "huygens/model/sampling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace huygens {
namespace {

TEST(SampleCount, RoundOffAboveAWholeNumberDoesNotAddASample) {
  ASSERT_GT(0.14 / 0.02, 7.0);             // 7.000000000000001: plain ceil would give 8
  EXPECT_EQ(sample_count(0.14, 0.02), 7);  // issue 17's example
  EXPECT_EQ(sample_count(20.0, 0.02), 1000);
  EXPECT_EQ(sample_count(1.0, 0.1), 10);
}

TEST(SampleCount, CoversTheDuration) {
  EXPECT_EQ(sample_count(0.0, 0.02), 0);
  EXPECT_EQ(sample_count(1e-12, 0.02), 0);  // within the tolerance of 0 samples
  EXPECT_EQ(sample_count(0.0201, 0.02), 2);
  EXPECT_EQ(sample_count(0.03, 0.02), 2);
  // Every count n covers d (n T >= d up to the tolerance) and n - 1 does not.
  for (int i = 1; i <= 2000; ++i) {
    const double d = 0.001 * i * std::sqrt(2.0), T = 0.02;
    const long long n = sample_count(d, T);
    EXPECT_GE(static_cast<double>(n) * T, d - tol::kSampleCountEps * T) << d;
    EXPECT_LT(static_cast<double>(n - 1) * T, d) << d;
  }
}

}  // namespace
}  // namespace huygens
