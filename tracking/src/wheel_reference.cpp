#include "huygens/tracking/wheel_reference.hpp"

#include <cmath>
#include <sstream>

#include "huygens/model/tolerances.hpp"
#include "huygens/planner/trajectory_sampler.hpp"

namespace huygens {
namespace {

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

BodyMotion PlannedMotion::at(double t) const {
  BodyMotion m;
  m.t_s = t;
  const CompositePath& path = ref_.path();
  if (ref_.profile().arcs.empty()) {
    m.pose = path.start_pose();
    return m;
  }
  const ProfileState st = ref_.profile().at(t);
  const TrajectorySample row = sample_at(path, st);
  m.s_m = row.s_m;
  m.pose = {row.x_m, row.y_m, row.theta_rad};
  m.heading_change_rad = row.theta_rad - path.start_pose().theta_rad;
  m.kappa_per_m = row.kappa_per_m;
  const PathPiece& piece = path.pieces()[st.piece];
  m.turning_in_place = piece.kind == PieceKind::kTurn && t > 0.0 && t < ref_.duration();
  if (m.turning_in_place) m.turn_sign = piece.turn_angle_rad > 0.0 ? 1.0 : -1.0;
  if (piece.kind == PieceKind::kCurve) m.dkappa_ds_per_m2 = piece.sigma_per_m2;
  if (t > 0.0 && t < ref_.duration()) {
    m.v_mps = row.v_mps;
    m.a_mps2 = row.a_mps2;
    m.omega_radps = row.omega_radps;
    m.alpha_radps2 = row.alpha_radps2;
  }
  return m;
}

BodyMotion TimeLawMotion::at(double t) const {
  BodyMotion m;
  m.t_s = t;
  const double tc = std::fmin(std::fmax(t, 0.0), duration_s_);
  double s, v, a;
  polynomial(c_, tc, &s, &v, &a);
  if (t <= 0.0 || t >= duration_s_) v = a = 0.0;
  const PathPoint p = path_.eval(s);
  m.s_m = s;
  m.v_mps = v;
  m.a_mps2 = a;
  m.pose = p.pose;
  m.heading_change_rad = p.pose.theta_rad - path_.start_pose().theta_rad;
  m.kappa_per_m = p.kappa_per_m;
  m.dkappa_ds_per_m2 = p.dkappa_ds_per_m2;
  m.omega_radps = p.kappa_per_m * v;                                // omega = kappa v
  m.alpha_radps2 = p.dkappa_ds_per_m2 * v * v + p.kappa_per_m * a;  // alpha = kappa' v^2 + kappa a
  return m;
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
  r.motion->path_ = std::move(path);
  r.motion->c_ = std::move(c);
  r.motion->duration_s_ = duration_s;
  return r;
}

const char* coupling_form_name(CouplingForm form) {
  switch (form) {
    case CouplingForm::kAuto:
      return "auto";
    case CouplingForm::kCurvature:
      return "curvature";
    case CouplingForm::kAngle:
      return "angle";
  }
  return "?";
}

CouplingForm resolve_coupling_form(CouplingForm form, const CompositePath& path, const DiffDriveGeometry& g) {
  if (form != CouplingForm::kAuto) return form;
  const double R = 0.5 * g.track_width_m;
  for (const PathPiece& piece : path.pieces()) {
    if (piece.kind == PieceKind::kTurn) return CouplingForm::kAngle;
    // Curvature is linear along a piece: its largest magnitude is at an end.
    if (std::fmax(std::abs(piece.kappa0_per_m), std::abs(piece.kappa1())) * R > kMaxCurvatureTrack)
      return CouplingForm::kAngle;
  }
  return CouplingForm::kCurvature;
}

WheelReference wheel_reference(const BodyMotion& m, const DiffDriveGeometry& g, CouplingForm form) {
  WheelReference w;
  const double R = 0.5 * g.track_width_m, rw = g.wheel_radius_m;
  w.t_s = m.t_s;
  w.pose = m.pose;
  w.kappa_per_m = m.kappa_per_m;
  const double sign[2] = {-1.0, 1.0};  // left: v - R omega, right: v + R omega
  for (int i = 0; i < 2; ++i) {
    w.phi[i] = (m.s_m + sign[i] * R * m.heading_change_rad) / rw;
    w.dphi[i] = (m.v_mps + sign[i] * R * m.omega_radps) / rw;
    w.ddphi[i] = (m.a_mps2 + sign[i] * R * m.alpha_radps2) / rw;
  }
  const double k = m.kappa_per_m, dk = m.dkappa_ds_per_m2 * m.v_mps, ddk = m.dkappa_ds_per_m2 * m.a_mps2;
  if (form == CouplingForm::kAngle) {
    double psi = 0.0, dpsi = 0.0, ddpsi = 0.0;
    if (m.turning_in_place) {
      psi = m.turn_sign > 0.0 ? 0.75 * M_PI : -0.25 * M_PI;  // the limits kappa -> +inf, -inf
    } else {
      const double q = 1.0 + k * k * R * R;
      psi = std::atan2(1.0 + k * R, 1.0 - k * R);
      dpsi = R * dk / q;
      ddpsi = R * ddk / q - 2.0 * R * R * R * k * dk * dk / (q * q);
    }
    const double sn = std::sin(psi), cs = std::cos(psi);
    w.c[0] = M_SQRT2 * sn;
    w.c[1] = -M_SQRT2 * cs;
    w.dc[0] = M_SQRT2 * dpsi * cs;
    w.dc[1] = M_SQRT2 * dpsi * sn;
    w.ddc[0] = M_SQRT2 * (ddpsi * cs - dpsi * dpsi * sn);
    w.ddc[1] = M_SQRT2 * (ddpsi * sn + dpsi * dpsi * cs);
    return w;
  }
  // Eqs. (11), (25) with signed curvature, and their time derivatives.
  const double dl = 1.0 - k * R, dr = 1.0 + k * R;
  w.c[0] = 1.0 / dl;
  w.c[1] = -1.0 / dr;
  w.dc[0] = R * dk / (dl * dl);
  w.dc[1] = R * dk / (dr * dr);
  w.ddc[0] = R * ddk / (dl * dl) + 2.0 * R * R * dk * dk / (dl * dl * dl);
  w.ddc[1] = R * ddk / (dr * dr) - 2.0 * R * R * dk * dk / (dr * dr * dr);
  return w;
}

}  // namespace huygens
