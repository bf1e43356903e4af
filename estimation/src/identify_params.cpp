// Parameter vectors of the two models and the derivative filter of the equation-error step.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "identify_internal.hpp"

namespace huygens {

std::vector<std::string> parameter_names(DynamicsModel model) {
  if (model == DynamicsModel::kVoltage)  // the order of the wheels model they map to (voltage_dynamics.hpp)
    return {"left.kA_Vs2pm", "left.kV_Vspm", "left.kS_V", "right.kA_Vs2pm", "right.kV_Vspm", "right.kS_V"};
  if (model == DynamicsModel::kWheels)
    return {"left.inertia_kgm2",  "left.viscous_Nms",  "left.coulomb_Nm",
            "right.inertia_kgm2", "right.viscous_Nms", "right.coulomb_Nm"};
  return {"m11_kgm2", "m12_kgm2", "coriolis_kgm2", "d11_Nms", "d22_Nms", "a1_N", "b1_Nspm", "a2_Nm", "b2_Nms"};
}

std::vector<double> parameter_values(const RobotDynamics& d) {
  if (d.model == DynamicsModel::kVoltage) {
    const VoltageDynamics& v = d.voltage;
    return {v.left.kA_Vs2pm, v.left.kV_Vspm, v.left.kS_V, v.right.kA_Vs2pm, v.right.kV_Vspm, v.right.kS_V};
  }
  if (d.model == DynamicsModel::kWheels) {
    const WheelDynamics& w = d.wheels;
    return {w.left.inertia_kgm2,  w.left.viscous_Nms,  w.left.coulomb_Nm,
            w.right.inertia_kgm2, w.right.viscous_Nms, w.right.coulomb_Nm};
  }
  const UnicycleDynamics& u = d.unicycle;
  return {u.m11_kgm2,      u.m12_kgm2,         u.coriolis_kgm2,  u.d11_Nms,        u.d22_Nms,
          u.friction.a1_N, u.friction.b1_Nspm, u.friction.a2_Nm, u.friction.b2_Nms};
}

namespace detail {

RobotDynamics to_dynamics(DynamicsModel model, const std::vector<double>& p, const DiffDriveGeometry& g) {
  RobotDynamics d;
  d.model = model;
  if (model == DynamicsModel::kWheels) {
    d.wheels.left = {p[0], p[1], p[2]};
    d.wheels.right = {p[3], p[4], p[5]};
    return d;
  }
  UnicycleDynamics& u = d.unicycle;
  u.wheel_radius_m = g.wheel_radius_m;
  u.half_track_m = 0.5 * g.track_width_m;
  u.m11_kgm2 = p[0];
  u.m12_kgm2 = p[1];
  u.coriolis_kgm2 = p[2];
  u.d11_Nms = p[3];
  u.d22_Nms = p[4];
  u.friction = {p[5], p[6], p[7], p[8]};
  return d;
}

void differentiate(const std::vector<double>& t, const std::vector<double>& phi, int half, std::vector<double>* speed,
                   std::vector<double>* accel) {
  const int n = static_cast<int>(t.size());
  const int w = std::min(half, (n - 1) / 2);
  speed->assign(n, 0.0);
  accel->assign(n, 0.0);
  const int degree = std::min(3, 2 * w);
  if (degree < 1) return;
  Eigen::MatrixXd a(2 * w + 1, degree + 1);
  Eigen::VectorXd y(2 * w + 1);
  for (int k = 0; k < n; ++k) {
    const int lo = std::clamp(k - w, 0, n - 1 - 2 * w);
    const double scale = t[lo + 2 * w] - t[lo];  // conditioning: fit in tau = (t - t_k) / scale
    for (int j = 0; j <= 2 * w; ++j) {
      const double tau = (t[lo + j] - t[k]) / scale;
      double m = 1.0;
      for (int c = 0; c <= degree; ++c, m *= tau) a(j, c) = m;
      y(j) = phi[lo + j] - phi[k];
    }
    const Eigen::VectorXd c = a.colPivHouseholderQr().solve(y);
    (*speed)[k] = c(1) / scale;
    if (degree >= 2) (*accel)[k] = 2.0 * c(2) / (scale * scale);
  }
}

void differentiate_runs(const WheelLog& log, std::size_t n, bool right, int half, std::vector<double>* speed,
                        std::vector<double>* accel) {
  const std::vector<double>& phi = right ? log.phi_right_rad : log.phi_left_rad;
  speed->assign(n, 0.0);
  accel->assign(n, 0.0);
  std::vector<double> s, a;
  for (auto [begin, end] : log.runs()) {
    end = std::min(end, n);
    if (end <= begin) continue;
    differentiate(std::vector<double>(log.t_s.begin() + begin, log.t_s.begin() + end),
                  std::vector<double>(phi.begin() + begin, phi.begin() + end), half, &s, &a);
    std::copy(s.begin(), s.end(), speed->begin() + begin);
    std::copy(a.begin(), a.end(), accel->begin() + begin);
  }
}

}  // namespace detail
}  // namespace huygens
