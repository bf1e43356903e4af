#pragma once
// Property checks of a minimum-time refinement (planner/min_time_refine.hpp), shared by the refinement's seeded
// campaigns. Header-only: the support library itself does not depend on the planner.
#include <gtest/gtest.h>

#include <string>

#include "huygens/planner/min_time_refine.hpp"
#include "support/random_maps.hpp"
#include "support/trajectory_properties.hpp"

namespace huygens::testing {

/// What a refinement that passed the checks gave.
enum class RefineOutcome {
  kGained,  ///< a faster trajectory, within limits, consistent, certified clear and clear by an independent check
  kKept,    ///< the warm start is kept: as fast as the transcription (no gain) or the transcription is slower
};

/// Fails the test (non-fatally) on any refinement that did not converge, or whose trajectory breaks a limit, the
/// kinematics or the clearance (certified, and row by row through independent_clearance()); returns the outcome.
inline RefineOutcome check_refinement(const RefineResult& r, const Limits& limits, const ObstacleMap* map,
                                      double footprint_radius_m, const std::string& label) {
  if (!r.status.ok() && r.status.message.find("slower than the warm start") != std::string::npos) {
    // A warm start that is already time-optimal (a line, a lane change) with switches between the grid's nodes:
    // the transcription's optimum is a little longer; the caller keeps the warm start (never slower).
    EXPECT_TRUE(r.trajectory.empty()) << label;
    EXPECT_GT(r.duration_s, r.warm_start_duration_s) << label;
    return RefineOutcome::kKept;
  }
  EXPECT_TRUE(r.status.ok()) << label << ": " << r.status.message;
  if (!r.status.ok() || !r.gained()) {
    EXPECT_TRUE(r.trajectory.empty()) << label;
    return RefineOutcome::kKept;
  }
  EXPECT_LT(r.duration_s, r.warm_start_duration_s) << label;
  EXPECT_TRUE(TrajectoryWithinLimits(r.trajectory, limits)) << label;
  EXPECT_TRUE(KinematicallyConsistent(r.trajectory, limits)) << label;
  EXPECT_LE(r.end_position_error_m, kGoalTolerance) << label;
  if (map) {
    EXPECT_TRUE(r.clearance.has_value() && r.clearance->ok) << label;
    const double required = required_distance(*map, footprint_radius_m);
    for (const TrajectorySample& s : r.trajectory.samples) {
      const double d = independent_clearance(*map, {s.x_m, s.y_m});
      if (d < required) {
        ADD_FAILURE() << label << ": t " << s.t_s << " s: clearance " << d << " m < " << required << " m";
        break;
      }
    }
  }
  return RefineOutcome::kGained;
}

}  // namespace huygens::testing
