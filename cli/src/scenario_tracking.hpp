#pragma once
// The `tracking:` block of the scenario schema (private to cli/; part of the one scenario parser).
#include <yaml-cpp/yaml.h>

#include <utility>
#include <vector>

#include "huygens/cli/scenario.hpp"
#include "huygens/tracking/bang_bang.hpp"

namespace huygens {

/// The keys of one `tracking.gains.NAME` block, each paired with the field it sets. The parser reads them;
/// summary.json writes the values used under the same keys.
template <typename Gains>
using GainFields = std::vector<std::pair<const char*, double Gains::*>>;

const GainFields<LinearGains>& linear_gain_fields();        ///< tracking.gains.linear
const GainFields<PurePursuitGains>& pure_pursuit_gain_fields();  ///< tracking.gains.pure_pursuit
const GainFields<BangBangGains>& bang_bang_gain_fields();   ///< tracking.gains.bang_bang

/// Reads a gains block {linear: {...}, pure_pursuit: {...}, bang_bang: {...}} (every part optional) into
/// `out`: `tracking.gains` of a scenario, or a gains.yaml written by `huygens tune`.
void read_gains_block(const YAML::Node& gains, const std::string& context, const YAML::Node& owner, ControllerGains* out);

/// Reads `root["tracking"]` (all keys optional); throws schema::SchemaError on any bad key or value.
TrackingSettings read_tracking(const YAML::Node& root, const Limits& limits);

}  // namespace huygens
