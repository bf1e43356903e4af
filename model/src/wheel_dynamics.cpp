#include "huygens/model/wheel_dynamics.hpp"

#include <cmath>
#include <utility>

#include "huygens/model/csv.hpp"

namespace huygens {

const char* bound_text(ParamBound bound) {
  switch (bound) {
    case ParamBound::kPositive:
      return "must be positive";
    case ParamBound::kNonNegative:
      return "must be >= 0";
    case ParamBound::kFinite:
      return "must be finite";
  }
  return "";
}

bool within_bound(ParamBound bound, double x) {
  if (!std::isfinite(x)) return false;
  return bound == ParamBound::kPositive ? x > 0.0 : bound == ParamBound::kNonNegative ? x >= 0.0 : true;
}

namespace detail {
std::string param_message(const char* key, double value, const char* unit, const std::string& rule) {
  return std::string(key) + " " + format_csv_number(value) + " " + unit + " " + rule;
}
}  // namespace detail

template <>
const ParamTable<WheelDynamics>& param_table<WheelDynamics>() {
  using B = ParamBound;
  using W = WheelDynamics;
  static const ParamTable<W> table{
      DynamicsModel::kWheels,
      "wheels",
      {
          {"H_left", "left.inertia_kgm2", "kg m^2", B::kPositive, [](W* w) { return &w->left.inertia_kgm2; }},
          {"viscous_left", "left.viscous_Nms", "N m s", B::kNonNegative, [](W* w) { return &w->left.viscous_Nms; }},
          {"coulomb_left", "left.coulomb_Nm", "N m", B::kNonNegative, [](W* w) { return &w->left.coulomb_Nm; }},
          {"H_right", "right.inertia_kgm2", "kg m^2", B::kPositive, [](W* w) { return &w->right.inertia_kgm2; }},
          {"viscous_right", "right.viscous_Nms", "N m s", B::kNonNegative, [](W* w) { return &w->right.viscous_Nms; }},
          {"coulomb_right", "right.coulomb_Nm", "N m", B::kNonNegative, [](W* w) { return &w->right.coulomb_Nm; }},
      },
      {"torque_limit", "N m", &W::torque_limit_Nm},
      std::nullopt};
  return table;
}

template <>
const ParamTable<UnicycleDynamics>& param_table<UnicycleDynamics>() {
  using B = ParamBound;
  using U = UnicycleDynamics;
  static const ParamTable<U> table{
      DynamicsModel::kUnicycle,
      "unicycle",
      {
          {"m11", "m11_kgm2", "kg m^2", B::kPositive, [](U* u) { return &u->m11_kgm2; }},
          {"m12", "m12_kgm2", "kg m^2", B::kFinite, [](U* u) { return &u->m12_kgm2; }},
          {"c", "coriolis_kgm2", "kg m^2", B::kFinite, [](U* u) { return &u->coriolis_kgm2; }},
          {"d11", "d11_Nms", "N m s", B::kNonNegative, [](U* u) { return &u->d11_Nms; }},
          {"d22", "d22_Nms", "N m s", B::kNonNegative, [](U* u) { return &u->d22_Nms; }},
          {"a1", "a1_N", "N", B::kNonNegative, [](U* u) { return &u->friction.a1_N; }},
          {"b1", "b1_Nspm", "N s/m", B::kNonNegative, [](U* u) { return &u->friction.b1_Nspm; }, true},
          {"a2", "a2_Nm", "N m", B::kNonNegative, [](U* u) { return &u->friction.a2_Nm; }},
          {"b2", "b2_Nms", "N m s", B::kNonNegative, [](U* u) { return &u->friction.b2_Nms; }},
      },
      {"torque_limit", "N m", &U::torque_limit_Nm},
      DefinitePair{0, 1, "M"}};
  return table;
}

bool WheelDynamics::IsValid(std::string* error) const { return param_table(*this).IsValid(*this, error); }

bool UnicycleDynamics::IsValid(std::string* error) const {
  for (const auto& [name, value] : {std::pair{"wheel_radius", wheel_radius_m}, std::pair{"half_track", half_track_m}})
    if (!within_bound(ParamBound::kPositive, value)) {
      if (error) *error = detail::param_message(name, value, "m", "must be positive");
      return false;
    }
  return param_table(*this).IsValid(*this, error);
}

UnicycleDynamics UnicycleInertia::to_dynamics(double d11_Nms, double d22_Nms, const BodyFriction& friction) const {
  const double m = m_c + 2.0 * m_w;
  const double inertia = m_c * a * a + 2.0 * m_w * b * b + I_c + 2.0 * I_m;
  UnicycleDynamics d;
  d.wheel_radius_m = r;
  d.half_track_m = b;
  d.m11_kgm2 = r * r * (m * b * b + inertia) / (4.0 * b * b) + I_w;
  d.m12_kgm2 = r * r * (m * b * b - inertia) / (4.0 * b * b);
  d.coriolis_kgm2 = r * r * m_c * a / (2.0 * b);
  d.d11_Nms = d11_Nms;
  d.d22_Nms = d22_Nms;
  d.friction = friction;
  return d;
}

UnicycleDynamics table1_unicycle() { return UnicycleInertia{}.to_dynamics(0.20, 0.22, {0.05, 0.01, 0.25, 0.3}); }

WheelDynamics synchronization_wheels() {
  WheelDynamics w;
  w.left = {0.50, 0.05, 0.10};
  w.right = {0.52, 0.06, 0.12};
  return w;
}

}  // namespace huygens
