#include "huygens/model/plant.hpp"

#include <vector>

#include <algorithm>
#include <cmath>

namespace huygens {
namespace {

/// Slack on the RK4 step count: an interval of exactly k max steps takes k steps, not k + 1.
constexpr double kStepCountSlack = 1e-9;

/// eq. (6) per wheel, p in param_table<WheelDynamics>() order.
void accelerations(const WheelDynamics& m, const double* w, const double* tau, double width, double* dw) {
  const double p[6] = {m.left.inertia_kgm2,  m.left.viscous_Nms,  m.left.coulomb_Nm,
                       m.right.inertia_kgm2, m.right.viscous_Nms, m.right.coulomb_Nm};
  wheel_accelerations(p, w, tau, width, dw);
}

/// eq. (6) per wheel angle, volts in (voltage_dynamics.hpp).
void accelerations(const VoltageDynamics& m, const double* w, const double* tau, double width, double* dw) {
  const WheelParams l = m.as_wheel_params(m.left), r = m.as_wheel_params(m.right);
  const double p[6] = {l.inertia_kgm2, l.viscous_Nms, l.coulomb_Nm, r.inertia_kgm2, r.viscous_Nms, r.coulomb_Nm};
  wheel_accelerations(p, w, tau, width, dw);
}

/// eq. (1), p in param_table<UnicycleDynamics>() order.
void accelerations(const UnicycleDynamics& u, const double* w, const double* tau, double width, double* dw) {
  const double p[9] = {u.m11_kgm2,      u.m12_kgm2,         u.coriolis_kgm2,  u.d11_Nms,        u.d22_Nms,
                       u.friction.a1_N, u.friction.b1_Nspm, u.friction.a2_Nm, u.friction.b2_Nms};
  unicycle_accelerations(p, w, tau, u.wheel_radius_m, u.half_track_m, width, dw);
}

}  // namespace

DynamicsModel model_of(const RobotDynamics& d) {
  return std::visit([](const auto& m) { return param_table(m).model; }, d);
}

RobotDynamics make_dynamics(DynamicsModel model) {
  RobotDynamics out;
  for_each_dynamics_model([&](const auto& m) {
    if (param_table(m).model == model) out = m;
  });
  return out;
}

bool is_valid(const RobotDynamics& d, std::string* error) {
  return std::visit([error](const auto& m) { return m.IsValid(error); }, d);
}

double input_limit(const RobotDynamics& d) {
  return std::visit([](const auto& m) { return m.*(param_table(m).input_limit.member); }, d);
}

void use_geometry(const DiffDriveGeometry& geometry, RobotDynamics* d) {
  std::visit([&](auto& m) { m.use_geometry(geometry); }, *d);
}

const char* to_string(DynamicsModel model) {
  const char* name = "";
  for_each_dynamics_model([&](const auto& m) {
    if (param_table(m).model == model) name = param_table(m).name;
  });
  return name;
}

bool parse_dynamics_model(const std::string& text, DynamicsModel* out) {
  bool found = false;
  for_each_dynamics_model([&](const auto& m) {
    if (text == param_table(m).name) *out = param_table(m).model, found = true;
  });
  return found;
}

void plant_accelerations(const RobotDynamics& d, const double* w, const double* tau, double width, double* dw) {
  std::visit([&](const auto& m) { accelerations(m, w, tau, width, dw); }, d);
}

void step_plant(const RobotDynamics& dynamics, PlantState* x, const std::array<double, 2>& inputs, double dt_s,
                const PlantSimOptions& options) {
  std::visit(
      [&](const auto& m) {
        const double limit = m.*(param_table(m).input_limit.member);
        const double tau[2] = {std::clamp(inputs[0], -limit, limit), std::clamp(inputs[1], -limit, limit)};
        const int n = std::max(1, static_cast<int>(std::ceil(dt_s / options.max_step_s - kStepCountSlack)));
        auto accel = [&](const double* w, double* dw) { accelerations(m, w, tau, options.coulomb_width_radps, dw); };
        for (int s = 0; s < n; ++s) rk4_step(accel, x->data(), dt_s / n);
      },
      dynamics);
}

double plant_stiffness_per_s(const RobotDynamics& dynamics, double width_radps) {
  std::vector<std::array<double, 2>> at = {{0.5, -0.5}, {5.0, 5.0}};
  if (width_radps > 0.0) at.push_back({0.0, 0.0});
  const double tau[2] = {0.0, 0.0};
  double worst = 0.0;
  for (const std::array<double, 2>& w : at) {
    double jacobian[2][2];
    for (int j = 0; j < 2; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(w[j]));
      double up[2] = {w[0], w[1]}, down[2] = {w[0], w[1]}, dw_up[2], dw_down[2];
      up[j] += h;
      down[j] -= h;
      plant_accelerations(dynamics, up, tau, width_radps, dw_up);
      plant_accelerations(dynamics, down, tau, width_radps, dw_down);
      for (int i = 0; i < 2; ++i) jacobian[i][j] = (dw_up[i] - dw_down[i]) / (2.0 * h);
    }
    for (int i = 0; i < 2; ++i) worst = std::max(worst, std::abs(jacobian[i][0]) + std::abs(jacobian[i][1]));
  }
  return worst;
}

Status simulate_plant(const RobotDynamics& dynamics, const std::vector<double>& t, const std::vector<double>& tau_left,
                      const std::vector<double>& tau_right, const PlantState& x0, const PlantSimOptions& options,
                      std::vector<PlantState>* states) {
  std::string why;
  if (!is_valid(dynamics, &why)) return Status::BadInput("dynamics: " + why);
  if (tau_left.size() != t.size() || tau_right.size() != t.size())
    return Status::BadInput("simulate_plant: torque and time series differ in length");
  if (!(options.max_step_s > 0.0)) return Status::BadInput("simulate_plant: max_step_s must be positive");
  states->assign(t.size(), x0);
  PlantState x = x0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double h = t[k + 1] - t[k];
    if (!(h > 0.0))
      return Status::BadInput("simulate_plant: t is not strictly increasing at sample " + std::to_string(k + 1));
    step_plant(dynamics, &x, {tau_left[k], tau_right[k]}, h, options);
    (*states)[k + 1] = x;
  }
  return Status::Ok();
}

}  // namespace huygens
