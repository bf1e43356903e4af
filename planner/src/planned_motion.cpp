#include "huygens/planner/planned_motion.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "huygens/model/tolerances.hpp"
#include "huygens/planner/trajectory_sampler.hpp"

namespace huygens {
namespace {

constexpr double kAtRest_mps = 1e-9;  // a profile arc ending slower than this ends at rest

// p(t), p'(t), p''(t) of sum_k c_k t^k (Horner).
void polynomial(const std::vector<double>& c, double t, double* p, double* dp, double* ddp) {
  *p = *dp = *ddp = 0.0;
  for (std::size_t k = c.size(); k-- > 0;) {
    *ddp = *ddp * t + 2.0 * *dp;
    *dp = *dp * t + *p;
    *p = *p * t + c[k];
  }
}

double time_law_speed(const std::vector<double>& c, double t) {
  double p, dp, ddp;
  polynomial(c, t, &p, &dp, &ddp);
  return dp;
}

}  // namespace

CompositeReferencePath::CompositeReferencePath(CompositePath path) : path_(std::move(path)) {
  const auto& pieces = path_.pieces();
  travel_end_ = path_.end_pose();
  for (std::size_t i = pieces.size(); i-- > 0;) {
    if (pieces[i].kind == PieceKind::kCurve) {
      travel_end_ = path_.eval_piece(i, pieces[i].length_m).pose;
      break;
    }
  }
  for (const PathPiece& piece : pieces) {
    if (piece.kind == PieceKind::kTurn) {
      turns_ = true;
      continue;
    }
    // Curvature is linear along a piece: its largest magnitude is at an end.
    max_abs_kappa_ = std::fmax(max_abs_kappa_, std::fmax(std::abs(piece.kappa0_per_m), std::abs(piece.kappa1())));
  }
}

MotionState CompositeReferencePath::at_arc_length(double s) const {
  const PathPoint p = path_.eval(s);
  MotionState m;
  m.s_m = std::fmin(std::fmax(s, 0.0), path_.length());
  m.pose = p.pose;
  m.kappa_per_m = p.kappa_per_m;
  m.dkappa_ds_per_m2 = p.dkappa_ds_per_m2;
  m.heading_change_rad = p.pose.theta_rad - path_.start_pose().theta_rad;
  return m;
}

PlannedMotion::PlannedMotion(CompositePath path, ProfileResult profile)
    : path_(std::move(path)), profile_(std::move(profile)) {}

MotionState PlannedMotion::at(double t) const {
  const CompositePath& path = composite();
  if (profile_.arcs.empty()) {
    MotionState m;
    m.t_s = t;
    m.pose = path.start_pose();
    return m;
  }
  const ProfileState st = profile_.at(t);
  MotionState m = from_sample(sample_at(path, st));
  m.t_s = t;
  const bool moving = t > 0.0 && t < profile_.duration_s;
  if (!moving) m.v_mps = m.a_mps2 = m.omega_radps = m.alpha_radps2 = 0.0;  // at rest before the start and after the end
  m.heading_change_rad = m.pose.theta_rad - path.start_pose().theta_rad;
  const PathPiece& piece = path.pieces()[st.piece];
  m.turning_in_place = piece.kind == PieceKind::kTurn && moving;
  if (m.turning_in_place) m.turn_sign = piece.turn_angle_rad > 0.0 ? 1.0 : -1.0;
  if (piece.kind == PieceKind::kCurve) m.dkappa_ds_per_m2 = piece.sigma_per_m2;
  return m;
}

double PlannedMotion::next_rest_m(double s) const {
  const double length = path_.length_m();
  for (const ProfileArc& a : profile_.arcs)
    if (a.kind != ProfileArc::Kind::kTurn && a.v1_mps <= kAtRest_mps && a.s1_m > s) return std::min(a.s1_m, length);
  return length;
}

MotionState TimeLawMotion::at(double t) const {
  const double tc = std::fmin(std::fmax(t, 0.0), duration_s_);
  double s, v, a;
  polynomial(c_, tc, &s, &v, &a);
  if (t <= 0.0 || t >= duration_s_) v = a = 0.0;
  MotionState m = path_.at_arc_length(s);
  m.t_s = t;
  m.s_m = s;
  m.v_mps = v;
  m.a_mps2 = a;
  m.omega_radps = m.kappa_per_m * v;                                // omega = kappa v
  m.alpha_radps2 = m.dkappa_ds_per_m2 * v * v + m.kappa_per_m * a;  // alpha = kappa' v^2 + kappa a
  return m;
}

double TimeLawMotion::next_rest_m(double s_m) const {
  double s_end, v, a;
  polynomial(c_, duration_s_, &s_end, &v, &a);
  return s_end > s_m ? s_end : path_.length_m();
}

TimeLawResult make_time_law(CompositePath path, std::vector<double> c, double duration_s) {
  TimeLawResult r;
  auto bad = [&](const std::string& m) {
    r.status = Status::BadInput("time law: " + m);
    return r;
  };
  for (const PathPiece& piece : path.pieces())
    if (piece.kind == PieceKind::kTurn) return bad("the path has a turn in place, which s(t) cannot drive");
  if (c.empty()) c.push_back(0.0);
  if (std::abs(c[0]) > tol::kLengthEps) return bad("s(0) = c0 = " + std::to_string(c[0]) + " m must be 0");
  if (!(duration_s > 0.0)) {  // the first rest point: scan s' for its first sign change after it became positive
    const double dt = 1e-3, horizon = 1e4;
    bool moving = false;
    for (double t = dt; t < horizon; t += dt) {
      const double v = time_law_speed(c, t);
      if (v > 0.0) moving = true;
      if (moving && v <= 0.0) {
        double lo = t - dt, hi = t;
        for (int it = 0; it < 60; ++it) (time_law_speed(c, 0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
        duration_s = 0.5 * (lo + hi);
        break;
      }
    }
    if (!(duration_s > 0.0)) return bad("s(t) has no rest point t > 0 within 1e4 s; give the duration");
  }
  constexpr int kChecks = 2000;  // s must not decrease on [0, duration]
  for (int i = 0; i <= kChecks; ++i) {
    const double t = duration_s * i / kChecks, v = time_law_speed(c, t);
    if (v < -1e-9) {
      std::ostringstream m;
      m << "s'(" << t << " s) = " << v << " m/s: s(t) must not decrease";
      return bad(m.str());
    }
  }
  double s_end, v_end, a_end;
  polynomial(c, duration_s, &s_end, &v_end, &a_end);
  if (s_end > path.length() + 1e-9) {
    std::ostringstream m;
    m << "s(" << duration_s << " s) = " << s_end << " m is beyond the path's length " << path.length() << " m";
    return bad(m.str());
  }
  r.motion = std::make_shared<TimeLawMotion>();
  r.motion->path_ = CompositeReferencePath(std::move(path));
  r.motion->c_ = std::move(c);
  r.motion->duration_s_ = duration_s;
  return r;
}

}  // namespace huygens
