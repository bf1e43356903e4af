#pragma once
// The keys of `robot.dynamics` (docs/scenario.md): one table per model names each key with its unit, its bound and
// the parameter it sets. The scenario reader, the robot.yaml writer and the identify report all use it, so a key is
// spelled once.
#include <vector>

#include "huygens/scenario/scenario.hpp"

namespace huygens {

/// The bound a dynamics value must satisfy (docs/scenario.md, `robot.dynamics`).
enum class DynamicsBound { kPositive, kNonNegative, kFinite };

/// One key of `robot.dynamics`.
struct DynamicsKey {
  const char* key;        ///< as written in the file: "H_left", "m12"
  const char* unit;       ///< "kg m^2"
  const char* parameter;  ///< the library's parameter name (identify.hpp parameter_names): "left.inertia_kgm2"
  DynamicsBound bound;
  double* (*field)(RobotDynamics*);  ///< the value it sets
};

/// The keys of one model in parameter_names() order (torque_limit excluded: it is not identified).
const std::vector<DynamicsKey>& dynamics_keys(DynamicsModel model);

}  // namespace huygens
