#pragma once
// The parameter tables of the dynamics models (wheel_dynamics.hpp, voltage_dynamics.hpp), in the style of
// tracking's GainFields: one table per model names each parameter as the robot file writes it, as the library
// names it, with its unit, the field it sets, its bound and whether identification holds it. The robot-file
// reader and writer (scenario/), the models' IsValid, the identification (estimation/identify.hpp: the parameter
// vector, names, bounds, Ceres blocks, held parameters, the report) and the CLI's report and plots all iterate the
// same table, so a parameter is spelled, bounded and ordered once.
//
// Table order is the order of the parameter vector p that the models' acceleration templates take
// (wheel_accelerations: (H, b, c) left then right; unicycle_accelerations: (m11, m12, c, d11, d22, a1, b1, a2, b2)),
// and the order of identify()'s ParameterEstimate list.
#include <optional>
#include <string>
#include <vector>

namespace huygens {

/// The dynamics models by name (robot.dynamics.model, --model): one per alternative of RobotDynamics (plant.hpp).
enum class DynamicsModel { kWheels, kUnicycle, kVoltage };

/// The bound a parameter must satisfy (docs/scenario.md, `robot.dynamics`); every bound also requires a finite value.
enum class ParamBound { kPositive, kNonNegative, kFinite };

/// "must be positive", "must be >= 0", "must be finite".
const char* bound_text(ParamBound bound);
/// True when x is finite and satisfies `bound`.
bool within_bound(ParamBound bound, double x);

/// One parameter of a model.
template <typename Model>
struct ParamField {
  const char* key;   ///< as written in robot.yaml and report.json: "H_left", "m12"
  const char* name;  ///< the library's name (ParameterEstimate::name): "left.inertia_kgm2", "m12_kgm2"
  const char* unit;  ///< "kg m^2"
  ParamBound bound;
  double* (*field)(Model*);  ///< the member it sets (a lambda: [](Model* m) { return &m->left.inertia_kgm2; })
  /// Identification holds it at its initial value: structurally unidentifiable from wheel logs (the unicycle's b1).
  bool held = false;

  double get(const Model& m) const { return *field(const_cast<Model*>(&m)); }  // field() only forms the address
  void set(Model* m, double value) const { *field(m) = value; }
};

/// The model's input limit: optional in robot.yaml (absent: none, infinity), > 0, not identified.
template <typename Model>
struct InputLimitField {
  const char* key;   ///< "torque_limit", "voltage_limit"
  const char* unit;  ///< "N m", "V": the unit of the model's inputs
  double Model::*member;
};

/// A symmetric 2 x 2 matrix [[d, o], [o, d]] that must be positive definite (the unicycle's mass matrix M):
/// |o| < d. Identification optimises its eigenvalues d + o and d - o, each >= kPositiveFloor (identify.hpp).
struct DefinitePair {
  int diagonal;        ///< index of d (m11) in the table
  int off_diagonal;    ///< index of o (m12)
  const char* matrix;  ///< its name in messages: "M"
};

template <typename Model>
struct ParamTable {
  DynamicsModel model;
  const char* name;  ///< robot.dynamics.model: "wheels", "unicycle", "voltage"
  std::vector<ParamField<Model>> params;
  InputLimitField<Model> input_limit;
  std::optional<DefinitePair> definite;

  /// The parameters of `m` in table order.
  std::vector<double> values(const Model& m) const {
    std::vector<double> v;
    v.reserve(params.size());
    for (const ParamField<Model>& p : params) v.push_back(p.get(m));
    return v;
  }
  /// Sets the parameters of *m from `v` (table order; v.size() == params.size()).
  void assign(const std::vector<double>& v, Model* m) const {
    for (std::size_t i = 0; i < params.size() && i < v.size(); ++i) params[i].set(m, v[i]);
  }
  /// Every parameter within its bound, the definite pair positive definite and the input limit > 0; otherwise
  /// *error names the first bad one by key, value and unit ("H_left 0 kg m^2 must be positive").
  bool IsValid(const Model& m, std::string* error) const;
};

/// The table of each model; defined in wheel_dynamics.cpp and voltage_dynamics.cpp.
template <typename Model>
const ParamTable<Model>& param_table();
/// The table of m's model (deduced).
template <typename Model>
const ParamTable<Model>& param_table(const Model&) {
  return param_table<Model>();
}

namespace detail {
/// "KEY VALUE UNIT RULE" (format_csv_number's shortest round-trip VALUE), the message of a bound violation.
std::string param_message(const char* key, double value, const char* unit, const std::string& rule);
}  // namespace detail

template <typename Model>
bool ParamTable<Model>::IsValid(const Model& m, std::string* error) const {
  const auto fail = [error](const char* key, double value, const char* unit, const std::string& rule) {
    if (error) *error = detail::param_message(key, value, unit, rule);
    return false;
  };
  for (const ParamField<Model>& p : params)
    if (!within_bound(p.bound, p.get(m))) return fail(p.key, p.get(m), p.unit, bound_text(p.bound));
  if (definite) {
    const ParamField<Model>&d = params[definite->diagonal], &o = params[definite->off_diagonal];
    const double dv = d.get(m), ov = o.get(m);
    if (!(ov < dv && -ov < dv))
      return fail(
          o.key, ov, o.unit,
          std::string("must satisfy |") + o.key + "| < " + d.key + " (" + definite->matrix + " positive definite)");
  }
  const double limit = m.*(input_limit.member);
  if (!(limit > 0.0)) return fail(input_limit.key, limit, input_limit.unit, "must be positive");
  return true;
}

}  // namespace huygens
