#pragma once
// A robot's dynamics as one plant (either model of wheel_dynamics.hpp) and its integration on logged,
// possibly jittered timestamps.
//
// Integration: the torque of sample k is held constant over [t_k, t_{k+1}) (zero-order hold, as a sampled
// controller applies it) and the interval is split into ceil((t_{k+1} - t_k) / max_step_s) equal classical
// RK4 steps (rk4_step). The torque limit of the dynamics clamps the held torque.
#include <array>
#include <string>
#include <vector>

#include "huygens/model/status.hpp"
#include "huygens/model/voltage_dynamics.hpp"
#include "huygens/model/wheel_dynamics.hpp"

namespace huygens {

enum class DynamicsModel { kWheels, kUnicycle, kVoltage };

/// "wheels" / "unicycle" / "voltage".
const char* to_string(DynamicsModel model);
/// Parses "wheels" / "unicycle" / "voltage"; false otherwise.
bool parse_dynamics_model(const std::string& text, DynamicsModel* out);

/// The plant: `model` says which of the two parameter sets is used.
struct RobotDynamics {
  DynamicsModel model = DynamicsModel::kWheels;
  WheelDynamics wheels;
  UnicycleDynamics unicycle;
  VoltageDynamics voltage;  ///< kVoltage: the inputs are motor voltages [V] (voltage_dynamics.hpp)

  bool IsValid(std::string* error) const;
  /// The input limit: N m, or V for kVoltage.
  double torque_limit_Nm() const;
};

/// x = (phi_L, phi_R, w_L, w_R) [rad, rad/s].
using PlantState = std::array<double, 4>;

struct PlantSimOptions {
  double max_step_s = 1e-3;          ///< RK4 step bound; each sample interval is split into equal steps
  double coulomb_width_radps = 0.0;  ///< 0: exact sgn(); > 0: tanh smoothing (wheel_dynamics.hpp)
};

/// Wheel accelerations of the plant for speeds w = (w_L, w_R) and torques tau = (tau_L, tau_R).
void plant_accelerations(const RobotDynamics& dynamics, const double* w, const double* tau, double width_radps,
                         double* dw);

/// Integrates from x0 at t[0] through every t[k] with tau_*[k] held over [t_k, t_{k+1}). Returns one state per
/// timestamp (front() == x0). kBadInput when sizes differ, t is not strictly increasing, or the dynamics are invalid.
Status simulate_plant(const RobotDynamics& dynamics, const std::vector<double>& t, const std::vector<double>& tau_left,
                      const std::vector<double>& tau_right, const PlantState& x0, const PlantSimOptions& options,
                      std::vector<PlantState>* states);

}  // namespace huygens
