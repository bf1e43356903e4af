#pragma once
// The path of one robot of a fleet (coordinated path following, ../shared/papers/README.md §3): a regular planar
// curve eta_d(s) = (x_d(s), y_d(s)) in the path parameter s, which need not be arc length (condition C1 of the
// paper: |d eta_d / ds| >= k1 > 0). Either a reference path (a composite path of the planner as a ReferencePath,
// planner/planned_motion.hpp; s = arc length; before 0 and after its
// end the path continues as the straight line along its end tangent, so a virtual target may run past either end)
// or one of the parametric curves of the paper's simulations (Section 6):
//   line      x = x0 + s cos(theta0),          y = y0 + s sin(theta0)
//   sinusoid  x = x0 + s,                      y = y0 + A sin(k s + phi)
//   tanh      x = x0 + s,                      y = y0 + A tanh(k s)
//   circle    x = cx + R cos(phi + rho s),     y = cy + R sin(phi + rho s)   (rho signed: > 0 counter-clockwise)
// The controller needs, at s, the position, the tangent heading psi_d, the speed factor sigma = |eta_d'| (a target
// moving at s' has speed sigma s') and the derivatives d sigma/ds, d psi_d/ds, d^2 psi_d/ds^2 (docs/fleet.md).
#include <memory>
#include <string>

#include "huygens/model/motion_reference.hpp"

namespace huygens {

enum class FleetPathType { kComposite, kLine, kSinusoid, kTanh, kCircle };

/// "composite", "line", "sinusoid", "tanh", "circle".
const char* to_string(FleetPathType type);

/// What the path-following law needs of the path at one s.
struct PathGeometry {
  double x_m = 0.0, y_m = 0.0;
  double psi_rad = 0.0;  ///< tangent heading atan2(y', x')
  double sigma = 1.0;    ///< |eta_d'(s)| [m per unit of s]
  double dsigma = 0.0;   ///< d sigma / ds
  double dpsi = 0.0;     ///< d psi_d / ds [rad per unit of s]
  double ddpsi = 0.0;    ///< d^2 psi_d / ds^2
};

struct FleetPath {
  FleetPathType type = FleetPathType::kLine;
  std::shared_ptr<const ReferencePath> composite;  ///< kComposite (planner/planned_motion.hpp's adapter)
  double x0_m = 0.0, y0_m = 0.0;  ///< line, sinusoid, tanh: the point at s = 0 (sinusoid, tanh: without the wave)
  double theta0_rad = 0.0;        ///< line: direction
  double amplitude_m = 0.0;       ///< sinusoid, tanh: A
  double wavenumber = 0.0;        ///< sinusoid, tanh: k [rad per unit of s]
  double phase_rad = 0.0;         ///< sinusoid, circle: phi
  double cx_m = 0.0, cy_m = 0.0;  ///< circle: centre
  double radius_m = 0.0;          ///< circle: R > 0
  double rate = 0.0;              ///< circle: rho [rad per unit of s], nonzero

  /// The geometry at s (any real s).
  PathGeometry eval(double s) const;
  /// Checks the parameters (C1: a regular curve); names the first bad one.
  bool IsValid(std::string* error) const;
};

}  // namespace huygens
