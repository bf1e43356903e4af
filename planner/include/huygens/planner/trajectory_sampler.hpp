#pragma once
// Sampling a (path, profile) pair into a Trajectory: rows every dt, plus a row at every switch of the
// profile (every arc boundary, which includes every piece and segment boundary), the last row at the
// exact end time. Every row is evaluated exactly from the closed-form profile and path.
#include "huygens/model/trajectory.hpp"
#include "huygens/planner/composite_path.hpp"
#include "huygens/planner/speed_profile.hpp"

namespace huygens {

struct SampleOptions {
  double dt_s = 0.01;           ///< regular row spacing [s], > 0
  double min_spacing_s = 1e-9;  ///< rows closer than this to the previous one are merged [s]
};

Trajectory sample_trajectory(const CompositePath& path, const ProfileResult& profile,
                             const SampleOptions& options = {});

/// One row at profile state `st` (exact pose from the path).
TrajectorySample sample_at(const CompositePath& path, const ProfileState& st);

}  // namespace huygens
