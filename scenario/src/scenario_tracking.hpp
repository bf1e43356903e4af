#pragma once
// The `tracking:` block of the scenario schema (private to scenario/src; part of the one scenario parser).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "huygens/scenario/scenario.hpp"
#include "huygens/tracking/bang_bang.hpp"

namespace huygens {

// The keys of each `tracking.gains.NAME` block are the controllers' gain tables (GainFields in
// huygens/tracking/controllers.hpp), shared with the summaries and the tuner.

/// Reads a gains block {linear: {...}, pure_pursuit: {...}, bang_bang: {...}} (every part optional) into
/// `out`: `tracking.gains` of a scenario, or a gains.yaml written by `huygens tune`. With `sync` the block may
/// also hold `synchronization: {...}` (scenarios only).
void read_gains_block(const YAML::Node& gains, const std::string& context, const YAML::Node& owner,
                      ControllerGains* out, SynchronizationOptions* sync = nullptr);

// scenario_sync.cpp: the synchronization controller's keys.
/// `CONTEXT.synchronization` {beta_form, k_p, k_d, beta, mu1, mu2, left: {...}, right: {...}} into `out`.
void read_synchronization_gains(const YAML::Node& gains, const std::string& context, SynchronizationOptions* out);
/// The gains as ("left.k_p", value) pairs, for summary.json.
std::vector<std::pair<std::string, double>> synchronization_gain_list(const SynchronizationOptions& options);
/// `tracking.initial_wheel_error` {left, right} [rad] into s->initial_wheel_error_rad (unchanged when absent).
void read_initial_wheel_error(const YAML::Node& tracking, TrackingSettings* s);
/// The top-level `reference: {time_law: {coefficients: [...], duration}}`, if present.
std::optional<TimeLawSpec> read_time_law(const YAML::Node& root);

// scenario_plant.cpp: `tracking.estimator` and `tracking.plant` (robot_file relative to `source`'s folder).
void read_plant(const YAML::Node& tracking, const RobotSpec& robot, const std::string& source, TrackingSettings* s);

/// Reads `root["tracking"]` (all keys optional); throws schema::SchemaError on any bad key or value.
TrackingSettings read_tracking(const YAML::Node& root, const Limits& limits, const RobotSpec& robot,
                               const std::string& source = "");

}  // namespace huygens
