#pragma once
// The planner's adapters to model/motion_reference.hpp: a composite path as a ReferencePath, and the two motions
// along it that the controllers follow: the exact time-optimal profile (PlannedMotion) and a polynomial time law
// s(t) = sum_k c_k t^k (TimeLawMotion; the synchronization paper's circle is driven by s(t) = r_w (0.3571 t^2 -
// 0.0119 t^3)). Both are exact: every state comes from the closed-form profile or polynomial and the exact path.
#include <memory>
#include <vector>

#include "huygens/model/motion_reference.hpp"
#include "huygens/model/status.hpp"
#include "huygens/planner/composite_path.hpp"
#include "huygens/planner/speed_profile.hpp"

namespace huygens {

/// A CompositePath as a ReferencePath.
class CompositeReferencePath final : public ReferencePath {
 public:
  CompositeReferencePath() = default;
  explicit CompositeReferencePath(CompositePath path);

  double length_m() const override { return path_.length(); }
  MotionState at_arc_length(double s_m) const override;
  Pose2 start_pose() const override { return path_.start_pose(); }
  Pose2 end_pose() const override { return path_.end_pose(); }
  Pose2 travel_end_pose() const override { return travel_end_; }
  double max_abs_kappa_per_m() const override { return max_abs_kappa_; }
  bool turns_in_place() const override { return turns_; }

  const CompositePath& composite() const { return path_; }

 private:
  CompositePath path_;
  Pose2 travel_end_;
  double max_abs_kappa_ = 0.0;
  bool turns_ = false;
};

/// The time-optimal profile along its path (compute_speed_profile).
class PlannedMotion final : public MotionReference {
 public:
  PlannedMotion(CompositePath path, ProfileResult profile);

  MotionState at(double t_s) const override;
  double duration() const override { return profile_.duration_s; }
  const ReferencePath& path() const override { return path_; }
  Pose2 end_pose() const override { return path_.end_pose(); }
  double next_rest_m(double s_m) const override;

  const CompositePath& composite() const { return path_.composite(); }
  const ProfileResult& profile() const { return profile_; }

 private:
  CompositeReferencePath path_;
  ProfileResult profile_;
};

/// A path driven by s(t) = sum_k coefficients[k] t^k on [0, duration], at rest at s(duration) afterwards:
/// omega = kappa v, alpha = kappa' v^2 + kappa a.
struct TimeLawResult;
class TimeLawMotion final : public MotionReference {
 public:
  MotionState at(double t_s) const override;
  double duration() const override { return duration_s_; }
  const ReferencePath& path() const override { return path_; }
  Pose2 end_pose() const override { return at(duration_s_).pose; }
  /// s(duration): the law rests only at its end.
  double next_rest_m(double s_m) const override;

  const CompositePath& composite() const { return path_.composite(); }
  const std::vector<double>& coefficients() const { return c_; }

 private:
  friend TimeLawResult make_time_law(CompositePath path, std::vector<double> coefficients, double duration_s);
  CompositeReferencePath path_;
  std::vector<double> c_;
  double duration_s_ = 0.0;
};

struct TimeLawResult {
  Status status;  ///< kBadInput: turn in place on the path, s(0) != 0, s decreasing, or s(duration) beyond the path
  std::shared_ptr<TimeLawMotion> motion;
};

/// duration_s <= 0: the first rest point t > 0 of s (the first positive root of s'), e.g. 20.006 s for the paper's law.
TimeLawResult make_time_law(CompositePath path, std::vector<double> coefficients, double duration_s = 0.0);

}  // namespace huygens
