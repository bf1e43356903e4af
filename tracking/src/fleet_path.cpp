#include "huygens/tracking/fleet_path.hpp"

#include <cmath>

#include "huygens/model/csv.hpp"

namespace huygens {
namespace {

/// The geometry from the position and the first three derivatives of eta_d (docs/fleet.md, "Paths"):
/// sigma = |p'|, sigma' = p'.p'' / sigma, psi' = (x'y'' - y'x'') / sigma^2,
/// psi'' = (x'y''' - y'x''') / sigma^2 - 2 (x'y'' - y'x'') (p'.p'') / sigma^4.
PathGeometry from_derivatives(double x, double y, const double d1[2], const double d2[2], const double d3[2]) {
  PathGeometry g;
  g.x_m = x;
  g.y_m = y;
  g.psi_rad = std::atan2(d1[1], d1[0]);
  const double s2 = d1[0] * d1[0] + d1[1] * d1[1];
  const double dot12 = d1[0] * d2[0] + d1[1] * d2[1];
  const double cross12 = d1[0] * d2[1] - d1[1] * d2[0];
  const double cross13 = d1[0] * d3[1] - d1[1] * d3[0];
  g.sigma = std::sqrt(s2);
  g.dsigma = dot12 / g.sigma;
  g.dpsi = cross12 / s2;
  g.ddpsi = cross13 / s2 - 2.0 * cross12 * dot12 / (s2 * s2);
  return g;
}

PathGeometry composite_geometry(const ReferencePath& path, double s) {
  PathGeometry g;
  const double length = path.length_m();
  const double clamped = std::fmin(std::fmax(s, 0.0), length);
  const MotionState p = path.at_arc_length(clamped);
  const double beyond = s - clamped;  // straight continuation along the end tangent
  g.x_m = p.pose.x_m + beyond * std::cos(p.pose.theta_rad);
  g.y_m = p.pose.y_m + beyond * std::sin(p.pose.theta_rad);
  g.psi_rad = p.pose.theta_rad;
  if (beyond == 0.0) {
    g.dpsi = p.kappa_per_m;
    g.ddpsi = p.dkappa_ds_per_m2;
  }
  return g;
}

}  // namespace

const char* to_string(FleetPathType type) {
  switch (type) {
    case FleetPathType::kComposite:
      return "composite";
    case FleetPathType::kLine:
      return "line";
    case FleetPathType::kSinusoid:
      return "sinusoid";
    case FleetPathType::kTanh:
      return "tanh";
    case FleetPathType::kCircle:
      return "circle";
  }
  return "";
}

PathGeometry FleetPath::eval(double s) const {
  switch (type) {
    case FleetPathType::kComposite:
      return composite ? composite_geometry(*composite, s) : PathGeometry{};
    case FleetPathType::kLine: {
      const double c = std::cos(theta0_rad), n = std::sin(theta0_rad);
      const double d1[2] = {c, n}, d0[2] = {0.0, 0.0};
      return from_derivatives(x0_m + s * c, y0_m + s * n, d1, d0, d0);
    }
    case FleetPathType::kSinusoid: {
      const double u = wavenumber * s + phase_rad, k = wavenumber, a = amplitude_m;
      const double d1[2] = {1.0, a * k * std::cos(u)}, d2[2] = {0.0, -a * k * k * std::sin(u)},
                   d3[2] = {0.0, -a * k * k * k * std::cos(u)};
      return from_derivatives(x0_m + s, y0_m + a * std::sin(u), d1, d2, d3);
    }
    case FleetPathType::kTanh: {
      const double k = wavenumber, a = amplitude_m, th = std::tanh(k * s), sech2 = 1.0 - th * th;
      const double d1[2] = {1.0, a * k * sech2}, d2[2] = {0.0, -2.0 * a * k * k * sech2 * th},
                   d3[2] = {0.0, a * k * k * k * (4.0 * sech2 * th * th - 2.0 * sech2 * sech2)};
      return from_derivatives(x0_m + s, y0_m + a * th, d1, d2, d3);
    }
    case FleetPathType::kCircle: {
      const double u = phase_rad + rate * s, c = std::cos(u), n = std::sin(u), r = radius_m, q = rate;
      const double d1[2] = {-r * q * n, r * q * c}, d2[2] = {-r * q * q * c, -r * q * q * n},
                   d3[2] = {r * q * q * q * n, -r * q * q * q * c};
      return from_derivatives(cx_m + r * c, cy_m + r * n, d1, d2, d3);
    }
  }
  return {};
}

bool FleetPath::IsValid(std::string* error) const {
  const auto bad = [&](const std::string& what) {
    if (error) *error = std::string(to_string(type)) + " path: " + what;
    return false;
  };
  const double values[] = {x0_m, y0_m, theta0_rad, amplitude_m, wavenumber, phase_rad, cx_m, cy_m, radius_m, rate};
  for (double v : values) {
    if (!std::isfinite(v)) return bad("a parameter is not finite");
  }
  switch (type) {
    case FleetPathType::kComposite:
      if (!composite || !(composite->length_m() > 0.0)) return bad("has no length");
      return true;
    case FleetPathType::kCircle:
      if (!(radius_m > 0.0)) return bad("radius " + format_csv_number(radius_m) + " m must be positive");
      if (rate == 0.0) return bad("rate must be nonzero");
      return true;
    default:
      return true;  // x' = 1 (or the unit direction): regular for every amplitude and wavenumber
  }
}

}  // namespace huygens
