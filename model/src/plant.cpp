#include "huygens/model/plant.hpp"

#include <algorithm>
#include <cmath>

namespace huygens {

const char* to_string(DynamicsModel model) {
  switch (model) {
    case DynamicsModel::kWheels:
      return "wheels";
    case DynamicsModel::kUnicycle:
      return "unicycle";
    case DynamicsModel::kVoltage:
      return "voltage";
  }
  return "";
}

bool parse_dynamics_model(const std::string& text, DynamicsModel* out) {
  if (text == "wheels")
    *out = DynamicsModel::kWheels;
  else if (text == "unicycle")
    *out = DynamicsModel::kUnicycle;
  else if (text == "voltage")
    *out = DynamicsModel::kVoltage;
  else
    return false;
  return true;
}

bool RobotDynamics::IsValid(std::string* error) const {
  if (model == DynamicsModel::kVoltage) return voltage.IsValid(error);
  return model == DynamicsModel::kWheels ? wheels.IsValid(error) : unicycle.IsValid(error);
}

double RobotDynamics::torque_limit_Nm() const {
  if (model == DynamicsModel::kVoltage) return voltage.voltage_limit_V;
  return model == DynamicsModel::kWheels ? wheels.torque_limit_Nm : unicycle.torque_limit_Nm;
}

void plant_accelerations(const RobotDynamics& d, const double* w, const double* tau, double width, double* dw) {
  if (d.model == DynamicsModel::kWheels) {
    const double p[6] = {d.wheels.left.inertia_kgm2,  d.wheels.left.viscous_Nms,  d.wheels.left.coulomb_Nm,
                         d.wheels.right.inertia_kgm2, d.wheels.right.viscous_Nms, d.wheels.right.coulomb_Nm};
    wheel_accelerations(p, w, tau, width, dw);
  } else if (d.model == DynamicsModel::kVoltage) {  // eq. (6) per wheel angle, volts in (voltage_dynamics.hpp)
    const WheelParams l = d.voltage.as_wheel_params(d.voltage.left), r = d.voltage.as_wheel_params(d.voltage.right);
    const double p[6] = {l.inertia_kgm2, l.viscous_Nms, l.coulomb_Nm, r.inertia_kgm2, r.viscous_Nms, r.coulomb_Nm};
    wheel_accelerations(p, w, tau, width, dw);
  } else {
    const UnicycleDynamics& u = d.unicycle;
    const double p[9] = {u.m11_kgm2,      u.m12_kgm2,         u.coriolis_kgm2,  u.d11_Nms,        u.d22_Nms,
                         u.friction.a1_N, u.friction.b1_Nspm, u.friction.a2_Nm, u.friction.b2_Nms};
    unicycle_accelerations(p, w, tau, u.wheel_radius_m, u.half_track_m, width, dw);
  }
}

Status simulate_plant(const RobotDynamics& dynamics, const std::vector<double>& t, const std::vector<double>& tau_left,
                      const std::vector<double>& tau_right, const PlantState& x0, const PlantSimOptions& options,
                      std::vector<PlantState>* states) {
  std::string why;
  if (!dynamics.IsValid(&why)) return Status::BadInput("dynamics: " + why);
  if (tau_left.size() != t.size() || tau_right.size() != t.size())
    return Status::BadInput("simulate_plant: torque and time series differ in length");
  if (!(options.max_step_s > 0.0)) return Status::BadInput("simulate_plant: max_step_s must be positive");
  const double limit = dynamics.torque_limit_Nm();
  states->assign(t.size(), x0);
  PlantState x = x0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double h = t[k + 1] - t[k];
    if (!(h > 0.0))
      return Status::BadInput("simulate_plant: t is not strictly increasing at sample " + std::to_string(k + 1));
    const double tau[2] = {std::clamp(tau_left[k], -limit, limit), std::clamp(tau_right[k], -limit, limit)};
    const int n = std::max(1, static_cast<int>(std::ceil(h / options.max_step_s - 1e-9)));
    auto accel = [&](const double* w, double* dw) {
      plant_accelerations(dynamics, w, tau, options.coulomb_width_radps, dw);
    };
    for (int s = 0; s < n; ++s) rk4_step(accel, x.data(), h / n);
    (*states)[k + 1] = x;
  }
  return Status::Ok();
}

}  // namespace huygens
