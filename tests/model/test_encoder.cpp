#include "huygens/model/encoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "huygens/model/deadline.hpp"

namespace huygens {
namespace {

TEST(Encoder, QuantisesDownToWholeCounts) {
  Encoder e({8.0, 0.0, 1});
  const double q = 2.0 * M_PI / 8.0;
  EXPECT_DOUBLE_EQ(e.resolution_rad(), q);
  EXPECT_DOUBLE_EQ(e.read(0.99 * q), 0.0);
  EXPECT_DOUBLE_EQ(e.read(1.01 * q), q);
  EXPECT_DOUBLE_EQ(e.read(-0.01 * q), -q);  // down, not towards zero
  EXPECT_DOUBLE_EQ(e.counts(3.5 * q), 3.0);
  for (double phi = -10.0; phi < 10.0; phi += 0.0137) {
    const double err = e.quantise(phi) - phi;
    EXPECT_LE(err, 0.0);
    EXPECT_GT(err, -q);
  }
}

TEST(Encoder, ExactWithZeroCountsAndSeededNoise) {
  Encoder exact({0.0, 0.0, 1});
  EXPECT_EQ(exact.read(0.123456789), 0.123456789);
  Encoder a({0.0, 1e-3, 7}), b({0.0, 1e-3, 7}), c({0.0, 1e-3, 8});
  double sum2 = 0.0, differs = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double ra = a.read(1.0), rb = b.read(1.0), rc = c.read(1.0);
    EXPECT_EQ(ra, rb);  // same seed: same readings
    differs += ra != rc;
    sum2 += (ra - 1.0) * (ra - 1.0);
  }
  EXPECT_GT(differs, 1990);
  EXPECT_NEAR(std::sqrt(sum2 / 2000.0), 1e-3, 1e-4);  // 2000 draws: about 1.6 % std of the estimate
}

TEST(Encoder, OneValidationRule) {
  std::string why;
  EXPECT_TRUE((EncoderSpec{4096.0, 0.0, 1}.IsValid(&why)));
  EXPECT_TRUE((EncoderSpec{0.0, 0.0, 1}.IsValid(&why)));
  EXPECT_FALSE((EncoderSpec{1.5, 0.0, 1}.IsValid(&why)));
  EXPECT_NE(why.find("counts_per_rev 1.5"), std::string::npos) << why;
  EXPECT_FALSE((EncoderSpec{-1.0, 0.0, 1}.IsValid(&why)));
  EXPECT_FALSE((EncoderSpec{NAN, 0.0, 1}.IsValid(&why)));
  EXPECT_FALSE((EncoderSpec{2e9, 0.0, 1}.IsValid(&why)));
  EXPECT_FALSE((EncoderSpec{4096.0, -1e-3, 1}.IsValid(&why)));
  EXPECT_NE(why.find("noise_std"), std::string::npos) << why;
}

TEST(Deadline, ExpiresAfterItsBudgetOrWhenCancelled) {
  EXPECT_FALSE(Deadline().expired());
  EXPECT_FALSE(Deadline().has_budget());
  EXPECT_TRUE(Deadline::after(0.0).expired());
  EXPECT_TRUE(Deadline::after(-1.0).expired());
  const Deadline hour = Deadline::after(3600.0);
  EXPECT_FALSE(hour.expired());
  EXPECT_GT(hour.remaining_s(), 3500.0);
  EXPECT_LE(hour.within(10.0).remaining_s(), 10.0);
  EXPECT_GT(Deadline::after(5.0).within(3600.0).remaining_s(), 0.0);
  EXPECT_LE(Deadline::after(5.0).within(3600.0).remaining_s(), 5.0);
  std::atomic<bool> stop{false};
  const Deadline d = Deadline::after(3600.0, &stop);
  EXPECT_FALSE(d.expired());
  stop = true;
  EXPECT_TRUE(d.expired());
  EXPECT_TRUE(d.within(100.0).expired());  // the flag travels with it
  EXPECT_EQ(d.remaining_s(), 0.0);
}

}  // namespace
}  // namespace huygens
