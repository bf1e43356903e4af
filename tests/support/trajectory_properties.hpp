#pragma once
// Property checks for every planner and controller test (STYLE.md item 8, after Ceres'
// manifold_test_utils.h): thin GoogleTest wrappers over check_trajectory, whose conditions and tolerances
// are derived in huygens/model/trajectory_check.hpp. On failure the message is the full check report.
//
//   EXPECT_TRUE(huygens::testing::TrajectoryWithinLimits(trajectory, limits));
//   EXPECT_TRUE(huygens::testing::KinematicallyConsistent(trajectory, limits));
#include <gtest/gtest.h>

#include "huygens/model/limits.hpp"
#include "huygens/model/trajectory.hpp"
#include "huygens/model/trajectory_check.hpp"

namespace huygens::testing {

/// Success when the trajectory is not empty, all values are finite, time strictly increases, every row is
/// within every limit and every interval satisfies |dv| <= a_max h, |domega| <= alpha_max h (conditions 1-3).
/// `options.check_consistency` is ignored (forced off).
::testing::AssertionResult TrajectoryWithinLimits(const Trajectory& trajectory, const Limits& limits,
                                                  const CheckOptions& options = {});

/// Success when the trajectory is not empty, all values are finite, time strictly increases, and positions,
/// heading, s (unless options.check_arc_length is off) and kappa (unless options.check_curvature is off)
/// agree with the v and omega columns (conditions 1, 4, 5). The limits give the trapezoid bounds.
::testing::AssertionResult KinematicallyConsistent(const Trajectory& trajectory, const Limits& limits,
                                                   const CheckOptions& options = {});

}  // namespace huygens::testing
