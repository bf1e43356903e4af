#pragma once
// A tracking reference from a path, planned through the library's one entry point (header-only, for tests/ and
// bench/): plan_trajectory's path and time-optimal profile under `limits` (the reference limits), as the
// PlannedMotion the controllers follow. A plan that is not kPlanned is a test failure, reported with its message.
#include <gtest/gtest.h>

#include <utility>

#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/planned_motion.hpp"

namespace huygens::testing {

inline PlannedMotion planned_reference(const PathSpec& spec, const Limits& limits) {
  PlanResult plan = plan_trajectory({spec, limits});
  EXPECT_EQ(plan.outcome, PlanOutcome::kPlanned) << plan.status.message;
  return PlannedMotion(std::move(plan.built.path), std::move(plan.profile));
}

}  // namespace huygens::testing
