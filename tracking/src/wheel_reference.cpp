#include "huygens/tracking/wheel_reference.hpp"

#include <cmath>

namespace huygens {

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

CouplingForm resolve_coupling_form(CouplingForm form, const ReferencePath& path, const DiffDriveGeometry& g) {
  if (form != CouplingForm::kAuto) return form;
  const double R = 0.5 * g.track_width_m;
  const bool curvature_ok = !path.turns_in_place() && path.max_abs_kappa_per_m() * R <= kMaxCurvatureTrack;
  return curvature_ok ? CouplingForm::kCurvature : CouplingForm::kAngle;
}

WheelReference wheel_reference(const MotionState& m, const DiffDriveGeometry& g, CouplingForm form) {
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
