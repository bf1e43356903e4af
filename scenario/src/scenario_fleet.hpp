#pragma once
// The `fleet:` block of the scenario schema (private to scenario/src; part of the one scenario parser; docs/scenario.md).
#include <yaml-cpp/yaml.h>

#include "huygens/scenario/scenario.hpp"

namespace huygens {

/// One entry of a `path:` list (scenario.cpp), `index` 1-based, for the composite paths of fleet robots too.
SegmentSpec read_segment(const YAML::Node& item, int index);

/// Reads `root["fleet"]` into the library's options, with the scenario's `robot` (robot.dynamics, model unicycle,
/// when given), `limits` and `transitions` already read into `scenario`; throws schema::SchemaError.
FleetOptions read_fleet(const YAML::Node& root, const Scenario& scenario);

}  // namespace huygens
