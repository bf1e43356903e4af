#include "huygens/model/voltage_dynamics.hpp"

namespace huygens {

template <>
const ParamTable<VoltageDynamics>& param_table<VoltageDynamics>() {
  using B = ParamBound;
  using V = VoltageDynamics;
  static const ParamTable<V> table{
      DynamicsModel::kVoltage,
      "voltage",
      {
          // issue 10, V = kS sgn(v) + kV v + kA a per side
          {"kA_left", "left.kA_Vs2pm", "V s^2/m", B::kPositive, [](V* v) { return &v->left.kA_Vs2pm; }},
          {"kV_left", "left.kV_Vspm", "V s/m", B::kPositive, [](V* v) { return &v->left.kV_Vspm; }},
          {"kS_left", "left.kS_V", "V", B::kNonNegative, [](V* v) { return &v->left.kS_V; }},
          {"kA_right", "right.kA_Vs2pm", "V s^2/m", B::kPositive, [](V* v) { return &v->right.kA_Vs2pm; }},
          {"kV_right", "right.kV_Vspm", "V s/m", B::kPositive, [](V* v) { return &v->right.kV_Vspm; }},
          {"kS_right", "right.kS_V", "V", B::kNonNegative, [](V* v) { return &v->right.kS_V; }},
      },
      {"voltage_limit", "V", &V::voltage_limit_V},
      std::nullopt};
  return table;
}

bool VoltageDynamics::IsValid(std::string* error) const {
  if (!within_bound(ParamBound::kPositive, wheel_radius_m)) {
    if (error) *error = detail::param_message("wheel_radius", wheel_radius_m, "m", "must be positive");
    return false;
  }
  return param_table(*this).IsValid(*this, error);
}

}  // namespace huygens
