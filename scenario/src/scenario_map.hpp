#pragma once
// The route-search blocks of the scenario schema (private to scenario/src; part of the one scenario parser): `goal`, `map`
// (bounds, circle and polygon obstacles, clearance) and `planner` (docs/scenario.md, "Route search").
#include <yaml-cpp/yaml.h>

#include "huygens/scenario/scenario.hpp"

namespace huygens {

/// Reads `goal`, `map` and `planner` of `root` when `goal` or `map` is there (both are then required, and `path` is
/// not allowed); std::nullopt when neither is. `planner` without `map` is an error. Throws schema::SchemaError.
std::optional<RouteScenario> read_route_scenario(const YAML::Node& root);

}  // namespace huygens
