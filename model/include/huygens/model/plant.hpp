#pragma once
// A robot's dynamics as one plant (one of the models of wheel_dynamics.hpp and voltage_dynamics.hpp) and its
// integration on logged, possibly jittered timestamps.
//
// RobotDynamics is a std::variant of the models: read it with std::visit (every model) or std::get_if (one
// model); each model carries its own input limit (WheelDynamics / UnicycleDynamics::torque_limit_Nm in N m,
// VoltageDynamics::voltage_limit_V in V) and its ParamTable (dynamics_params.hpp) names its parameters.
//
// Integration: the input of sample k (torques, or volts for the voltage model) is held constant over
// [t_k, t_{k+1}) (zero-order hold, as a sampled controller applies it) and the interval is split into
// ceil((t_{k+1} - t_k) / max_step_s) equal classical RK4 steps (rk4_step). The model's input limit clamps the held
// input.
#include <array>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "huygens/model/dynamics_params.hpp"
#include "huygens/model/status.hpp"
#include "huygens/model/voltage_dynamics.hpp"
#include "huygens/model/wheel_dynamics.hpp"

namespace huygens {

/// The plant: one of the models. Default: WheelDynamics{} (the synchronization paper's inertias, no friction).
using RobotDynamics = std::variant<WheelDynamics, UnicycleDynamics, VoltageDynamics>;

/// `overloaded{[](const WheelDynamics&) {...}, [](const auto&) {...}}`: one lambda per model for std::visit.
template <typename... F>
struct overloaded : F... {
  using F::operator()...;
};
template <typename... F>
overloaded(F...) -> overloaded<F...>;

namespace detail {
template <typename F, std::size_t... I>
void for_each_alternative(F& f, std::index_sequence<I...>) {
  (f(std::variant_alternative_t<I, RobotDynamics>{}), ...);
}
}  // namespace detail

/// Calls f(Model{}) once for each model of RobotDynamics, in the variant's order.
template <typename F>
void for_each_dynamics_model(F&& f) {
  detail::for_each_alternative(f, std::make_index_sequence<std::variant_size_v<RobotDynamics>>{});
}

/// Which model `d` holds.
DynamicsModel model_of(const RobotDynamics& d);
/// The default parameters of `model` (its struct's defaults).
RobotDynamics make_dynamics(DynamicsModel model);
/// The model's IsValid.
bool is_valid(const RobotDynamics& d, std::string* error);
/// The model's input limit in its input unit: torque_limit_Nm (N m) or voltage_limit_V (V); infinity for none.
double input_limit(const RobotDynamics& d);
/// Sets the geometry the model uses (unicycle: r, b = track / 2; voltage: r; wheels: none).
void use_geometry(const DiffDriveGeometry& geometry, RobotDynamics* d);

/// "wheels" / "unicycle" / "voltage" (the models' ParamTable::name).
const char* to_string(DynamicsModel model);
/// Parses "wheels" / "unicycle" / "voltage"; false otherwise.
bool parse_dynamics_model(const std::string& text, DynamicsModel* out);

/// x = (phi_L, phi_R, w_L, w_R) [rad, rad/s].
using PlantState = std::array<double, 4>;

struct PlantSimOptions {
  double max_step_s = 1e-3;          ///< RK4 step bound; each sample interval is split into equal steps
  double coulomb_width_radps = 0.0;  ///< 0: exact sgn(); > 0: tanh smoothing (wheel_dynamics.hpp)
};

/// Wheel accelerations of the plant for speeds w = (w_L, w_R) and inputs tau = (tau_L, tau_R) (N m, or V for the
/// voltage model).
void plant_accelerations(const RobotDynamics& dynamics, const double* w, const double* tau, double width_radps,
                         double* dw);

/// An upper bound on how fast the plant's speeds can change on their own [1/s]: the largest absolute row sum of the
/// Jacobian d(dw)/dw (which bounds its spectral radius), by central differences at zero input, at speeds
/// (0.5, -0.5) and (5, 5) rad/s, and at rest when Coulomb friction is smoothed (width_radps > 0). Its inverse is the
/// fastest time constant: classical RK4 is stable only for steps below about 2.8 times it.
double plant_stiffness_per_s(const RobotDynamics& dynamics, double width_radps);

/// One logged interval of simulate_plant: integrates *x over dt_s > 0 with the inputs (tau_L, tau_R) clamped to the
/// input limit and held, in ceil(dt_s / max_step_s) equal RK4 steps. The dynamics are not validated here.
void step_plant(const RobotDynamics& dynamics, PlantState* x, const std::array<double, 2>& inputs, double dt_s,
                const PlantSimOptions& options);

/// Integrates from x0 at t[0] through every t[k] with tau_*[k] held over [t_k, t_{k+1}). Returns one state per
/// timestamp (front() == x0). kBadInput when sizes differ, t is not strictly increasing, or the dynamics are invalid.
Status simulate_plant(const RobotDynamics& dynamics, const std::vector<double>& t, const std::vector<double>& tau_left,
                      const std::vector<double>& tau_right, const PlantState& x0, const PlantSimOptions& options,
                      std::vector<PlantState>* states);

}  // namespace huygens
