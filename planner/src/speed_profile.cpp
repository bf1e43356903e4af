#include "huygens/planner/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "huygens/model/tolerances.hpp"
#include "profile_pass.hpp"

namespace huygens {
namespace detail {

/// A turn in place sitting at span boundary `boundary` (before span `boundary`).
struct TurnAt {
  std::size_t boundary = 0;
  std::size_t piece = 0;
  double angle = 0.0;
};

}  // namespace detail

/// Spans (curve pieces split where kappa changes sign), turns, the speed cap at each span boundary, and the
/// arcs of both passes: cleared, never shrunk, by every call.
struct ProfileWorkspace::Impl {
  std::vector<detail::Span> spans;
  std::vector<detail::TurnAt> turns;
  std::vector<double> cap;  ///< u cap at boundary j (before span j); size spans + 1
  bool starts_with_turn = false, ends_with_turn = false;
  std::vector<detail::LocalArc> fwd, bwd, env;
  std::vector<std::size_t> fwd_begin;                       ///< span j's forward arcs: [fwd_begin[j], fwd_begin[j + 1])
  std::vector<std::pair<std::size_t, std::size_t>> bwd_at;  ///< span j's backward arcs: [first, second)
};

ProfileWorkspace::ProfileWorkspace() = default;  // storage made on first use
ProfileWorkspace::~ProfileWorkspace() = default;
ProfileWorkspace::ProfileWorkspace(ProfileWorkspace&&) noexcept = default;
ProfileWorkspace& ProfileWorkspace::operator=(ProfileWorkspace&&) noexcept = default;
ProfileWorkspace::Impl& ProfileWorkspace::impl() {
  if (!impl_) impl_ = std::make_unique<Impl>();
  return *impl_;
}

namespace {

using detail::LocalArc;
using detail::Span;
using detail::TurnAt;
using Layout = ProfileWorkspace::Impl;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kZeroCurvatureRel = 1e-9;   // |kappa| this small relative to the arc's other end counts as 0
constexpr double kCurvatureJumpRel = 1e-12;  // kappa1 = kappa0 + sigma len is rounded to this (relative)

void layout(const CompositePath& path, double u_start, double u_end, Layout* L) {
  L->spans.clear();
  L->turns.clear();
  L->cap.clear();
  L->starts_with_turn = L->ends_with_turn = false;
  L->cap.push_back(u_start);
  bool stop_pending = false;
  double kappa_prev = 0.0;
  auto add_span = [&](std::size_t piece, double s0, double len, double kappa0, double sigma) {
    if (len <= tol::kLengthEps) return;
    const double kappa1 = kappa0 + sigma * len;
    const double sign = (kappa0 + kappa1) >= 0.0 ? 1.0 : -1.0;
    if (!L->spans.empty()) {
      const bool jump = std::abs(kappa0 - kappa_prev) >
                        tol::kCurvatureEps + kCurvatureJumpRel * std::max(std::abs(kappa0), std::abs(kappa_prev));
      L->cap.push_back(stop_pending || jump ? 0.0 : kInf);
    }
    stop_pending = false;
    // |kappa| at the end, snapped to 0 where the piece ends on a zero of curvature (round-off otherwise).
    double k1 = std::abs(kappa1);
    if (k1 <= kZeroCurvatureRel * std::abs(kappa0)) k1 = 0.0;
    L->spans.push_back({piece, s0, len, std::abs(kappa0), sign * sigma, k1, sign, sigma});
    kappa_prev = k1 == 0.0 ? 0.0 : kappa1;
  };
  const auto& pieces = path.pieces();
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const PathPiece& p = pieces[i];
    if (p.kind == PieceKind::kTurn) {
      if (L->spans.empty()) L->starts_with_turn = true;
      // Turns in place of one sign with nothing between them are one rotation, driven as one bang-bang turn
      // (rest to rest once, not once per segment); its rows keep the first turn's piece, whose start pose the
      // sampler adds the turned angle to. Turns of opposite signs stay apart: the path turns back.
      detail::TurnAt* previous = L->turns.empty() ? nullptr : &L->turns.back();
      if (previous && previous->boundary == L->spans.size() && (previous->angle > 0.0) == (p.turn_angle_rad > 0.0)) {
        previous->angle += p.turn_angle_rad;
      } else {
        L->turns.push_back({L->spans.size(), i, p.turn_angle_rad});
      }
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
  L->ends_with_turn = stop_pending;
  L->cap.push_back(u_end);
}

/// t0 + dt rounded up where needed, so that the stored duration t1 - t0 is not shorter than dt: rows of an
/// arc then satisfy |dv| <= a_max (t1 - t0) to round-off of v, not of t (speed_profile.hpp).
double end_time(double t0, double dt) {
  double t1 = t0 + dt;
  while (t1 - t0 < dt) t1 = std::nextafter(t1, kInf);
  return t1;
}

ProfileArc curve_arc(const Span& sp, const LocalArc& a, const detail::PassLimits& lim, double t0) {
  ProfileArc r;
  r.kind = a.c.kind == detail::Curve::kLin ? ProfileArc::Kind::kLinear : ProfileArc::Kind::kInverseSquare;
  r.constraint = a.c.constraint;
  r.piece = sp.piece;
  r.s0_m = sp.s0 + a.x0;
  r.s1_m = sp.s0 + a.x1;
  r.ks = sp.ks;
  r.kappa_sign = sp.sign;
  r.sigma = sp.sigma;
  r.m = a.c.m;
  r.B = a.c.B;
  // Curvature and u at an end: at the curve's own anchor, the pass's values. A backward arc is anchored at
  // its end x = len - x', where k recomputed here is off by ulp(len) / (len - x) relative, and an alpha
  // curve amplifies an error in k or u into a by alpha_max / (a_max k) where k -> 0 (1e-12 in k is 4e-8 in
  // a at k = 4e-5). Elsewhere from the span; u clamped to the MVC: where an end is an intersection with
  // the MVC, found in absolute arc length, the curve's value may exceed it by |u'| ulp(s).
  auto end_at = [&](double x, double* k, double* v) {
    const bool anchor = a.c.kind == detail::Curve::kInv && x == a.c.xs && a.c.kx > 0.0;
    *k = anchor ? a.c.kx : sp.k(x);
    const double u = anchor ? a.c.W / (a.c.kx * a.c.kx) : detail::value(a.c, sp, x);
    *v = std::sqrt(std::max(0.0, std::min(u, detail::mvc(sp, lim, x))));
  };
  end_at(a.x0, &r.k0, &r.v0_mps);
  end_at(a.x1, &r.k1, &r.v1_mps);
  // An alpha curve that reaches k = 0 is the constant speed v^2 = alpha_max/|kappa'| (any other member of
  // the family u = A + C/k^2 blows up there): keep it exactly constant, at the speed of its end of larger
  // curvature (at the other end the value is round-off amplified by 1/k^2), within the MVC at both ends.
  if (r.kind == ProfileArc::Kind::kInverseSquare && std::min(r.k0, r.k1) <= kZeroCurvatureRel * std::max(r.k0, r.k1)) {
    r.kind = ProfileArc::Kind::kLinear;
    r.m = 0.0;
    const double small_end = r.k0 >= r.k1 ? a.x1 : a.x0;
    r.v0_mps = r.v1_mps = std::min(r.k0 >= r.k1 ? r.v0_mps : r.v1_mps, std::sqrt(detail::mvc(sp, lim, small_end)));
  }
  const double dx = a.x1 - a.x0;
  const double dt = (r.kind == ProfileArc::Kind::kLinear || r.k0 + r.k1 == 0.0)
                        ? 2.0 * dx / (r.v0_mps + r.v1_mps)
                        : dx * (r.k0 + r.k1) / (r.k0 * r.v0_mps + r.k1 * r.v1_mps);
  r.t0_s = t0;
  r.t1_s = end_time(t0, dt);
  return r;
}

// Bang-bang rotation by `angle` under omega_max and alpha_max: a triangle or a trapezoid in omega. Each
// phase stores the angular acceleration of its rounded duration (never above alpha_max).
void append_turn(const TurnAt& turn, const Limits& lim, std::vector<ProfileArc>* arcs, double* t) {
  const double sg = turn.angle > 0 ? 1.0 : -1.0, theta = std::abs(turn.angle);
  const double w = lim.omega_max_radps, al = lim.alpha_max_radps2;
  double t_acc = w / al, t_cruise = (theta - w * w / al) / w, peak = w;
  if (t_cruise <= 0.0) {
    t_acc = std::sqrt(theta / al);
    t_cruise = 0.0;
    peak = al * t_acc;
  }
  const double phases[3][3] = {{0.0, peak, t_acc}, {peak, peak, t_cruise}, {peak, 0.0, t_acc}};  // omega0, omega1, T
  double turned = 0.0;
  for (const auto& ph : phases) {
    if (ph[2] <= 0.0) continue;
    ProfileArc r;
    r.kind = ProfileArc::Kind::kTurn;
    r.constraint = ProfileConstraint::kTurn;
    r.piece = turn.piece;
    r.t0_s = *t;
    r.t1_s = end_time(*t, ph[2]);
    const double T = r.t1_s - r.t0_s;
    r.omega0 = sg * ph[0];
    r.alpha = sg * (ph[1] - ph[0]) / T;
    r.turned0 = turned;
    turned += r.omega0 * T + 0.5 * r.alpha * T * T;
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
  compute_speed_profile(path, limits, options, nullptr, &result);
  return result;
}

Status compute_speed_profile(const CompositePath& path, const Limits& limits, const ProfileOptions& options,
                             ProfileWorkspace* workspace, ProfileResult* out) {
  ProfileResult& result = *out;
  result.status = Status::Ok();
  result.arcs.clear();
  result.duration_s = 0.0;
  result.length_m = path.length();
  std::string why;
  if (!limits.IsValid(&why) || !options.IsValid(&why)) {
    result.status = Status::BadInput(why);
    return result.status;
  }
  const detail::PassLimits lim{limits.v_max_mps * limits.v_max_mps, limits.omega_max_radps * limits.omega_max_radps,
                               limits.a_max_mps2, limits.alpha_max_radps2};
  const double u_start = options.v_start_mps * options.v_start_mps;
  const double u_end = options.v_end_mps * options.v_end_mps;
  ProfileWorkspace temporary;
  Layout& L = (workspace ? workspace : &temporary)->impl();
  layout(path, u_start, u_end, &L);
  const std::size_t n = L.spans.size();
  if ((L.starts_with_turn && u_start > 0.0) || (L.ends_with_turn && u_end > 0.0)) {
    result.status = Status::BadInput(
        "a path that starts or ends with a turn in place starts and ends at rest: v_start and v_end must be 0");
    return result.status;
  }

  auto fail = [&](const char* what, double v, double vmax) {
    std::ostringstream os;
    os << what << " " << v << " m/s is not reachable within the limits (at most " << vmax << " m/s there)";
    result.status = Status::NoSolution(os.str());
    return result.status;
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
  L.fwd.clear();
  L.bwd.clear();
  L.fwd_begin.clear();
  L.bwd_at.resize(n);
  double u = L.cap.front();
  for (std::size_t j = 0; j < n; ++j) {
    L.fwd_begin.push_back(L.fwd.size());
    detail::forward_pass(L.spans[j], lim, std::min(u, L.cap[j]), &u, &L.fwd);
  }
  L.fwd_begin.push_back(L.fwd.size());
  u = L.cap.back();
  for (std::size_t j = n; j-- > 0;) {
    L.bwd_at[j].first = L.bwd.size();
    detail::backward_pass(L.spans[j], lim, std::min(u, L.cap[j + 1]), &u, &L.bwd);
    L.bwd_at[j].second = L.bwd.size();
  }

  double t = 0.0;
  std::size_t next_turn = 0;
  for (std::size_t j = 0; j <= n; ++j) {
    while (next_turn < L.turns.size() && L.turns[next_turn].boundary == j)
      append_turn(L.turns[next_turn++], limits, &result.arcs, &t);
    if (j == n) break;
    const Span& sp = L.spans[j];
    L.env.clear();
    detail::lower_envelope(sp, L.fwd.data() + L.fwd_begin[j], L.fwd_begin[j + 1] - L.fwd_begin[j],
                           L.bwd.data() + L.bwd_at[j].first, L.bwd_at[j].second - L.bwd_at[j].first, &L.env);
    for (const LocalArc& a : L.env) {
      if (!(a.x1 - a.x0 > detail::touch_length(sp))) continue;
      result.arcs.push_back(curve_arc(sp, a, lim, t));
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
  return result.status;
}

ProfileState ProfileResult::at_arc(std::size_t i, double tau) const {
  const ProfileArc& r = arcs.at(i);
  const double T = r.t1_s - r.t0_s;
  tau = std::clamp(tau, 0.0, T);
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
  const double dx = r.s1_m - r.s0_m;
  double x = 0.0, k = r.k0;
  if (r.kind == ProfileArc::Kind::kLinear) {
    st.a_mps2 = 0.5 * r.m;
    // Between the end speeds: the end speeds are clamped to the MVC (speed_profile.hpp).
    st.v_mps = std::clamp(r.v0_mps + st.a_mps2 * tau, std::min(r.v0_mps, r.v1_mps), std::max(r.v0_mps, r.v1_mps));
    x = std::clamp(r.v0_mps * tau + 0.5 * st.a_mps2 * tau * tau, 0.0, dx);
    k = r.k0 + r.ks * x;
  } else {
    // w = k v is linear in time (dw/dt = B) and d(k^2)/dt = 2 ks w. w is taken from its smaller end and k^2
    // from the end of smaller curvature, so that both are sums of non-negative terms (from the other end
    // k^2 = k0^2 - |ks| xi cancels, and v = w / k inherits the cancellation).
    const double w0 = r.k0 * r.v0_mps, w1 = r.k1 * r.v1_mps, back = T - tau;
    const double w = r.B >= 0.0 ? w0 + r.B * tau : w1 - r.B * back;
    if (r.k1 < r.k0) {
      const double xi = back * (w1 + w);  // (k^2 - k1^2) / (-ks) >= 0
      k = std::sqrt(r.k1 * r.k1 - r.ks * xi);
      x = std::clamp(dx - (k + r.k1 > 0.0 ? xi / (k + r.k1) : 0.0), 0.0, dx);
    } else {
      const double xi = tau * (w0 + w);  // (k^2 - k0^2) / ks >= 0
      k = std::sqrt(r.k0 * r.k0 + r.ks * xi);
      x = std::clamp(k + r.k0 > 0.0 ? xi / (k + r.k0) : 0.0, 0.0, dx);
    }
    st.v_mps = k > 0.0 ? w / k : r.v0_mps;
  }
  if (tau <= 0.0) {  // exact end values
    x = 0.0;
    k = r.k0;
    st.v_mps = r.v0_mps;
  } else if (tau >= T) {
    x = dx;
    k = r.k1;
    st.v_mps = r.v1_mps;
  }
  // a = (B - ks u) / k on an inverse-square arc (the derivative of u k^2 = W + B (s - s_a)(k + k_a)).
  if (r.kind == ProfileArc::Kind::kInverseSquare) st.a_mps2 = k > 0.0 ? (r.B - r.ks * st.v_mps * st.v_mps) / k : 0.0;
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
