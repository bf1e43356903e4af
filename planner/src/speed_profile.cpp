#include "huygens/planner/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "huygens/model/tolerances.hpp"
#include "profile_pass.hpp"

namespace huygens {
namespace {

using detail::LocalArc;
using detail::Span;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kZeroCurvatureRel = 1e-9;  // |kappa| this small relative to the arc's other end counts as 0

/// A turn in place sitting at span boundary `boundary` (before span `boundary`).
struct TurnAt {
  std::size_t boundary = 0;
  std::size_t piece = 0;
  double angle = 0.0;
};

/// Spans (curve pieces split where kappa changes sign), turns, and the speed cap at each span boundary.
struct Layout {
  std::vector<Span> spans;
  std::vector<TurnAt> turns;
  std::vector<double> cap;  ///< u cap at boundary j (before span j); size spans + 1
  bool starts_with_turn = false, ends_with_turn = false;
};

Layout layout(const CompositePath& path, double u_start, double u_end) {
  Layout L;
  L.cap.push_back(u_start);
  bool stop_pending = false;
  double kappa_prev = 0.0;
  auto add_span = [&](std::size_t piece, double s0, double len, double kappa0, double sigma) {
    if (len <= tol::kLengthEps) return;
    const double kappa1 = kappa0 + sigma * len;
    const double sign = (kappa0 + kappa1) >= 0.0 ? 1.0 : -1.0;
    if (!L.spans.empty()) {
      const bool jump = std::abs(kappa0 - kappa_prev) > tol::kCurvatureEps;
      L.cap.push_back(stop_pending || jump ? 0.0 : kInf);
    }
    stop_pending = false;
    // |kappa| at the end, snapped to 0 where the piece ends on a zero of curvature (round-off otherwise).
    double k1 = std::abs(kappa1);
    if (k1 <= kZeroCurvatureRel * std::abs(kappa0)) k1 = 0.0;
    L.spans.push_back({piece, s0, len, std::abs(kappa0), sign * sigma, k1, sign, sigma});
    kappa_prev = kappa1;
  };
  const auto& pieces = path.pieces();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const PathPiece& p = pieces[i];
    if (p.kind == PieceKind::kTurn) {
      if (L.spans.empty()) L.starts_with_turn = true;
      L.turns.push_back({L.spans.size(), i, p.turn_angle_rad});
      stop_pending = true;
      continue;
    }
    const double k0 = p.kappa0_per_m, k1 = p.kappa1();
    if (k0 * k1 < 0.0) {  // split where kappa crosses zero so each span keeps one sign
      const double z = -k0 / p.sigma_per_m2;
      add_span(i, p.s0_m, z, k0, p.sigma_per_m2);
      add_span(i, p.s0_m + z, p.length_m - z, 0.0, p.sigma_per_m2);
    } else {
      add_span(i, p.s0_m, p.length_m, k0, p.sigma_per_m2);
    }
  }
  L.ends_with_turn = stop_pending;
  L.cap.push_back(u_end);
  return L;
}

ProfileArc curve_arc(const Span& sp, const LocalArc& a, double t0) {
  ProfileArc r;
  r.kind = a.c.kind == detail::Curve::kLin ? ProfileArc::Kind::kLinear : ProfileArc::Kind::kInverseSquare;
  r.constraint = a.c.constraint;
  r.piece = sp.piece;
  r.s0_m = sp.s0 + a.x0;
  r.s1_m = sp.s0 + a.x1;
  r.k0 = sp.k(a.x0);
  r.ks = sp.ks;
  r.kappa_sign = sp.sign;
  r.sigma = sp.sigma;
  r.v0_mps = std::sqrt(std::max(0.0, detail::value(a.c, sp, a.x0)));
  r.v1_mps = std::sqrt(std::max(0.0, detail::value(a.c, sp, a.x1)));
  r.m = a.c.m;
  r.B = a.c.B;
  // An alpha curve that reaches k = 0 is the constant speed v^2 = alpha_max/|kappa'| (any other member of
  // the family u = A + C/k^2 blows up there): keep it exactly constant rather than amplify round-off by 1/k^3.
  const double k_end = sp.k(a.x1);
  if (r.kind == ProfileArc::Kind::kInverseSquare &&
      std::min(r.k0, k_end) <= kZeroCurvatureRel * std::max(r.k0, k_end)) {
    r.kind = ProfileArc::Kind::kLinear;
    r.m = 0.0;
    r.v0_mps = r.v1_mps = std::max(r.v0_mps, r.v1_mps);
  }
  const double dx = a.x1 - a.x0;
  const double k1 = k_end;
  const double dt = (r.kind == ProfileArc::Kind::kLinear || r.k0 + k1 == 0.0)
                        ? 2.0 * dx / (r.v0_mps + r.v1_mps)
                        : dx * (r.k0 + k1) / (r.k0 * r.v0_mps + k1 * r.v1_mps);
  r.t0_s = t0;
  r.t1_s = t0 + dt;
  return r;
}

// Bang-bang rotation by `angle` under omega_max and alpha_max: a triangle or a trapezoid in omega.
void append_turn(const TurnAt& turn, const Limits& lim, std::vector<ProfileArc>* arcs, double* t) {
  const double sg = turn.angle > 0 ? 1.0 : -1.0, theta = std::abs(turn.angle);
  const double w = lim.omega_max_radps, al = lim.alpha_max_radps2;
  double t_acc = w / al, t_cruise = (theta - w * w / al) / w, peak = w;
  if (t_cruise <= 0.0) {
    t_acc = std::sqrt(theta / al);
    t_cruise = 0.0;
    peak = al * t_acc;
  }
  const double phases[3][3] = {{0.0, al, t_acc}, {peak, 0.0, t_cruise}, {peak, -al, t_acc}};
  double turned = 0.0;
  for (const auto& ph : phases) {
    if (ph[2] <= 0.0) continue;
    ProfileArc r;
    r.kind = ProfileArc::Kind::kTurn;
    r.constraint = ProfileConstraint::kTurn;
    r.piece = turn.piece;
    r.omega0 = sg * ph[0];
    r.alpha = sg * ph[1];
    r.turned0 = turned;
    r.t0_s = *t;
    r.t1_s = *t + ph[2];
    turned += r.omega0 * ph[2] + 0.5 * r.alpha * ph[2] * ph[2];
    *t = r.t1_s;
    arcs->push_back(r);
  }
}

}  // namespace

const char* profile_constraint_name(ProfileConstraint c) {
  switch (c) {
    case ProfileConstraint::kAccel:
      return "accel";
    case ProfileConstraint::kDecel:
      return "decel";
    case ProfileConstraint::kVelocity:
      return "v_max";
    case ProfileConstraint::kOmega:
      return "omega_max";
    case ProfileConstraint::kAlphaAccel:
      return "alpha_accel";
    case ProfileConstraint::kAlphaDecel:
      return "alpha_decel";
    case ProfileConstraint::kAlphaBand:
      return "alpha_band";
    case ProfileConstraint::kTurn:
      return "turn";
  }
  return "?";
}

bool ProfileOptions::IsValid(std::string* error) const {
  for (auto [name, v] : {std::pair{"v_start", v_start_mps}, std::pair{"v_end", v_end_mps}}) {
    if (!std::isfinite(v) || v < 0.0) {
      if (error) {
        std::ostringstream os;
        os << name << " " << v << " m/s must be finite and >= 0";
        *error = os.str();
      }
      return false;
    }
  }
  return true;
}

ProfileResult compute_speed_profile(const CompositePath& path, const Limits& limits, const ProfileOptions& options) {
  ProfileResult result;
  std::string why;
  if (!limits.IsValid(&why) || !options.IsValid(&why)) {
    result.status = Status::BadInput(why);
    return result;
  }
  const detail::PassLimits lim{limits.v_max_mps * limits.v_max_mps, limits.omega_max_radps * limits.omega_max_radps,
                               limits.a_max_mps2, limits.alpha_max_radps2};
  const double u_start = options.v_start_mps * options.v_start_mps;
  const double u_end = options.v_end_mps * options.v_end_mps;
  Layout L = layout(path, u_start, u_end);
  const std::size_t n = L.spans.size();
  result.length_m = path.length();
  if ((L.starts_with_turn && u_start > 0.0) || (L.ends_with_turn && u_end > 0.0)) {
    result.status = Status::BadInput(
        "a path that starts or ends with a turn in place starts and ends at rest: v_start and v_end must be 0");
    return result;
  }

  auto fail = [&](const char* what, double v, double vmax) {
    std::ostringstream os;
    os << what << " " << v << " m/s is not reachable within the limits (at most " << vmax << " m/s there)";
    result.status = Status::NoSolution(os.str());
    return result;
  };
  if (n == 0) {
    if (u_start > 0.0 || u_end > 0.0)
      return fail("v_start/v_end", std::max(options.v_start_mps, options.v_end_mps), 0.0);
  } else {
    const double cap0 = std::sqrt(detail::mvc(L.spans.front(), lim, 0.0)) * (1.0 + tol::kLimitRel);
    const double capn = std::sqrt(detail::mvc(L.spans.back(), lim, L.spans.back().len)) * (1.0 + tol::kLimitRel);
    if (std::sqrt(L.cap.front()) > cap0)
      return fail("v_start", options.v_start_mps, std::min(cap0, std::sqrt(L.cap.front())));
    if (std::sqrt(L.cap.back()) > capn)
      return fail("v_end", options.v_end_mps, std::min(capn, std::sqrt(L.cap.back())));
  }

  // Forward and backward bounds, span by span, then their lower envelope.
  std::vector<std::vector<LocalArc>> fwd(n), bwd(n);
  double u = L.cap.front();
  for (std::size_t j = 0; j < n; ++j) fwd[j] = detail::forward_pass(L.spans[j], lim, std::min(u, L.cap[j]), &u);
  u = L.cap.back();
  for (std::size_t j = n; j-- > 0;) bwd[j] = detail::backward_pass(L.spans[j], lim, std::min(u, L.cap[j + 1]), &u);

  double t = 0.0;
  std::size_t next_turn = 0;
  for (std::size_t j = 0; j <= n; ++j) {
    while (next_turn < L.turns.size() && L.turns[next_turn].boundary == j)
      append_turn(L.turns[next_turn++], limits, &result.arcs, &t);
    if (j == n) break;
    const Span& sp = L.spans[j];
    for (const LocalArc& a : detail::lower_envelope(sp, fwd[j], bwd[j])) {
      if (!(a.x1 - a.x0 > tol::kLengthEps)) continue;  // a touch point (the passes step past ties), not an arc
      result.arcs.push_back(curve_arc(sp, a, t));
      t = result.arcs.back().t1_s;
    }
  }
  // Fix the s of turn arcs (a turn sits at the s where it occurs).
  double s_here = 0.0;
  for (ProfileArc& a : result.arcs) {
    if (a.kind == ProfileArc::Kind::kTurn) {
      a.s0_m = a.s1_m = s_here;
    } else {
      s_here = a.s1_m;
    }
  }
  result.duration_s = t;
  if (n > 0) {
    const ProfileArc* first = nullptr;
    const ProfileArc* last = nullptr;
    for (const ProfileArc& a : result.arcs)
      if (a.kind != ProfileArc::Kind::kTurn) {
        if (!first) first = &a;
        last = &a;
      }
    if (first && first->v0_mps < options.v_start_mps * (1.0 - tol::kLimitRel) - 1e-12)
      return fail("v_start", options.v_start_mps, first->v0_mps);
    if (last && last->v1_mps < options.v_end_mps * (1.0 - tol::kLimitRel) - 1e-12)
      return fail("v_end", options.v_end_mps, last->v1_mps);
  }
  return result;
}

ProfileState ProfileResult::at_arc(std::size_t i, double tau) const {
  const ProfileArc& r = arcs.at(i);
  tau = std::clamp(tau, 0.0, r.t1_s - r.t0_s);
  ProfileState st;
  st.t_s = r.t0_s + tau;
  st.arc = i;
  st.piece = r.piece;
  if (r.kind == ProfileArc::Kind::kTurn) {
    st.s_m = r.s0_m;
    st.omega_radps = r.omega0 + r.alpha * tau;
    st.alpha_radps2 = r.alpha;
    st.turned_rad = r.turned0 + r.omega0 * tau + 0.5 * r.alpha * tau * tau;
    return st;
  }
  double x = 0.0, k = r.k0;
  if (r.kind == ProfileArc::Kind::kLinear) {
    st.a_mps2 = 0.5 * r.m;
    st.v_mps = std::max(0.0, r.v0_mps + st.a_mps2 * tau);
    x = r.v0_mps * tau + 0.5 * st.a_mps2 * tau * tau;
    k = r.k0 + r.ks * std::clamp(x, 0.0, r.s1_m - r.s0_m);
  } else {
    // w = k v is linear in time: w = w0 + B tau; k^2 = k0^2 + ks tau (2 w0 + B tau).
    const double w0 = r.k0 * r.v0_mps, w = w0 + r.B * tau;
    const double xi = tau * (2.0 * w0 + r.B * tau);
    k = std::sqrt(std::max(0.0, r.k0 * r.k0 + r.ks * xi));
    x = (k + r.k0 > 0.0) ? xi / (k + r.k0) : 0.0;
    st.v_mps = (k > 0.0 && tau > 0.0) ? w / k : r.v0_mps;
    // a = (B - ks u)/k, which on this curve equals a(s0) (k0/k)^3: stable where k -> 0.
    st.a_mps2 = k > 0.0 ? r.k0 * r.k0 * (r.B - r.ks * r.v0_mps * r.v0_mps) / (k * k * k) : 0.0;
  }
  x = std::clamp(x, 0.0, r.s1_m - r.s0_m);
  if (tau >= r.t1_s - r.t0_s) {  // exact end values
    x = r.s1_m - r.s0_m;
    st.v_mps = r.v1_mps;
  }
  st.s_m = r.s0_m + x;
  st.kappa_per_m = r.kappa_sign * k;
  st.omega_radps = st.kappa_per_m * st.v_mps;
  st.alpha_radps2 = r.sigma * st.v_mps * st.v_mps + st.kappa_per_m * st.a_mps2;
  return st;
}

ProfileState ProfileResult::at(double t) const {
  if (arcs.empty()) return {};
  auto it =
      std::upper_bound(arcs.begin(), arcs.end(), t, [](double value, const ProfileArc& a) { return value < a.t0_s; });
  const std::size_t i = (it == arcs.begin()) ? 0 : static_cast<std::size_t>(it - arcs.begin()) - 1;
  return at_arc(i, t - arcs[i].t0_s);
}

}  // namespace huygens
