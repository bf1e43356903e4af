// Encoder resolution from the data (issue 20; angle_lattice.hpp): quantised angles give their counts per revolution,
// whatever their offset; exact angles and a log without steps give none.
#include <gtest/gtest.h>

#include "huygens/estimation/angle_lattice.hpp"
#include "support/identify_cases.hpp"

namespace huygens {
namespace {

WheelLog quantised_log(double counts_per_rev) {
  WheelLog log;
  EXPECT_TRUE(simulate_log(testing::wheel_robot(), testing::log_options(1, counts_per_rev, 20.0), &log).ok());
  log.angle_resolution_rad = 0.0;  // as a CSV of phi_* columns without --counts-per-rev reads
  return log;
}

TEST(AngleLattice, FindsTheCountsOfQuantisedAngles) {
  for (double counts : {4096.0, 1024.0, 360.0}) {
    SCOPED_TRACE(counts);
    const AngleLattice l = detect_angle_lattice(quantised_log(counts));
    ASSERT_TRUE(l.found);
    EXPECT_EQ(l.counts_per_rev, counts);
    EXPECT_DOUBLE_EQ(l.resolution_rad, 2.0 * M_PI / counts);
    EXPECT_GE(l.steps, kMinLatticeSteps);
    EXPECT_LE(l.worst_residual_counts, kLatticeTolerance);
  }
}

TEST(AngleLattice, AnOffsetDoesNotMatter) {
  WheelLog log = quantised_log(4096.0);
  for (double& x : log.phi_left_rad) x += 0.123456789;
  for (double& x : log.phi_right_rad) x -= 2.5;
  const AngleLattice l = detect_angle_lattice(log);
  ASSERT_TRUE(l.found);
  EXPECT_EQ(l.counts_per_rev, 4096.0);
}

TEST(AngleLattice, ExactAnglesLookContinuous) {
  const AngleLattice l = detect_angle_lattice(quantised_log(0.0));  // 0 counts: exact angles
  EXPECT_FALSE(l.found);
  EXPECT_EQ(l.counts_per_rev, 0.0);
  EXPECT_GT(l.worst_residual_counts, 0.1);
}

TEST(AngleLattice, TooFewStepsFindNothing) {
  WheelLog log = quantised_log(4096.0);
  for (std::size_t k = kMinLatticeSteps / 2; k < log.size(); ++k) {  // standing still after a few rows
    log.phi_left_rad[k] = log.phi_left_rad[kMinLatticeSteps / 2 - 1];
    log.phi_right_rad[k] = log.phi_right_rad[kMinLatticeSteps / 2 - 1];
  }
  EXPECT_FALSE(detect_angle_lattice(log).found);
}

}  // namespace
}  // namespace huygens
