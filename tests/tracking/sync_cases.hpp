#pragma once
// The synchronization paper's robot, gains and circle (../shared/papers/README.md §2), and a composite path with
// curvature changes, shared by test_synchronization.cpp and test_synchronization_repro.cpp.
#include <gtest/gtest.h>

#include <memory>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "huygens/tracking/wheel_simulator.hpp"

namespace huygens::testing {

/// r_w = 0.04 m, 2R = 0.29 m.
inline DiffDriveGeometry paper_robot() { return {0.04, 0.29}; }

/// s(t) = r_w (0.3571 t^2 - 0.0119 t^3) along an arc of radius 2 m (kappa_sign -1: clockwise, +1: CCW, 0: straight).
inline std::shared_ptr<TimeLawMotion> paper_circle(double kappa_sign = -1.0) {
  const double rw = paper_robot().wheel_radius_m;
  PieceDesc arc;
  arc.length_m = 2.0;  // s(20.006 s) = 1.905 m
  arc.kappa0_per_m = 0.5 * kappa_sign;
  TimeLawResult r = make_time_law(CompositePath(Pose2{}, {arc}), {0.0, 0.0, 0.3571 * rw, -0.0119 * rw});
  EXPECT_TRUE(r.status.ok()) << r.status.message;
  return r.motion;
}

/// Gains of the paper, with the model H equal to the plant's (scaled by `model_scale`).
inline SynchronizationOptions paper_gains(double beta = 500.0, double model_scale = 1.0) {
  SynchronizationOptions o;
  o.left.beta_per_s = o.right.beta_per_s = beta;
  o.left.inertia_kgm2 = 0.50 * model_scale;
  o.right.inertia_kgm2 = 0.52 * model_scale;
  return o;
}

/// The paper's initial wheel errors e(0) = (0.2, 0.1) rad, frictionless plant H phi'' = tau (22).
inline WheelSimOptions paper_sim(double e1 = 0.2, double e2 = 0.1) {
  WheelSimOptions o;
  o.initial_error_rad[0] = e1;
  o.initial_error_rad[1] = e2;
  o.settle_time_s = 2.0;
  return o;
}

/// `segments` from the origin with clothoid transitions, time-optimal under v 0.3 m/s, a 0.5 m/s^2, omega 0.6 rad/s,
/// alpha 1 rad/s^2.
inline SegmentSpec segment(SegmentType type, double length, double radius, double angle, double offset) {
  SegmentSpec s;
  s.type = type;
  s.length_m = length;
  s.radius_m = radius;
  s.angle_rad = angle;
  s.offset_m = offset;
  return s;
}

inline std::shared_ptr<PlannedMotion> planned_motion(const std::vector<SegmentSpec>& segments) {
  PathSpec spec;
  spec.segments = segments;
  const Limits limits{0.3, 0.5, 0.6, 1.0};
  BuildPathResult b = build_path(spec, limits);
  EXPECT_TRUE(b.status.ok()) << b.status.message;
  ProfileResult p = compute_speed_profile(b.path, limits);
  EXPECT_TRUE(p.status.ok()) << p.status.message;
  return std::make_shared<PlannedMotion>(std::move(b.path), std::move(p));
}

/// Line 1 m, CCW arc r = 1 m by 90 deg, lane change 0.4 m over 2 m, CW arc r = 1.5 m by 90 deg, line 1 m.
inline std::shared_ptr<PlannedMotion> composite_motion() {
  const auto seg = segment;
  return planned_motion({seg(SegmentType::kLine, 1.0, 0, 0, 0), seg(SegmentType::kArc, 0, 1.0, M_PI / 2, 0),
                         seg(SegmentType::kLaneChange, 2.0, 0, 0, 0.4), seg(SegmentType::kArc, 0, 1.5, -M_PI / 2, 0),
                         seg(SegmentType::kLine, 1.0, 0, 0, 0)});
}

/// A path the coefficients (11) cannot take: line 0.5 m, turn in place +90 deg, line 0.5 m, clockwise arc r = 0.12 m by
/// 90 deg
/// (|kappa| R = 1.21 with the paper's R = 0.145 m: the inner wheel turns backwards), line 0.3 m, turn -45 deg,
/// CCW arc r = 0.145 m (|kappa| R = 1: the left wheel stands still) by 60 deg, line 0.5 m.
inline std::shared_ptr<PlannedMotion> tight_motion() {
  const auto seg = segment;
  return planned_motion({seg(SegmentType::kLine, 0.5, 0, 0, 0), seg(SegmentType::kTurn, 0, 0, M_PI / 2, 0),
                         seg(SegmentType::kLine, 0.5, 0, 0, 0), seg(SegmentType::kArc, 0, 0.12, -M_PI / 2, 0),
                         seg(SegmentType::kLine, 0.3, 0, 0, 0), seg(SegmentType::kTurn, 0, 0, -M_PI / 4, 0),
                         seg(SegmentType::kArc, 0, 0.145, M_PI / 3, 0), seg(SegmentType::kLine, 0.5, 0, 0, 0)});
}

}  // namespace huygens::testing
