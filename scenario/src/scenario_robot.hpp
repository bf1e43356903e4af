#pragma once
// The `robot:` block of the scenario schema (private to scenario/src; part of the one scenario parser): geometry and
// the optional `robot.dynamics` block, read by scenarios and by robot.yaml files alike. Each model's parameter table
// (model/dynamics_params.hpp) names each dynamics key with its unit, its bound and the parameter it sets; the
// reader, the robot.yaml writer and the identify report all use it, so a key is spelled once.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "huygens/scenario/scenario.hpp"

namespace huygens {

/// Reads `root["robot"]` (optional: the default geometry without dynamics); throws schema::SchemaError.
RobotSpec read_robot(const YAML::Node& root);

}  // namespace huygens
