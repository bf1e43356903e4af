#pragma once
// The controllers `huygens track` and `huygens compare` run, by the names of kTrackingControllers
// (`tracking.controller`, `--controller`): built by huygens::make_controller (tracking/controllers.hpp)
// with the scenario's `tracking.gains`; here, their names checked and their gains listed for summary.json.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "huygens/scenario/scenario.hpp"
#include "huygens/model/status.hpp"
#include "huygens/tracking/controller.hpp"

namespace huygens {

/// The gains that controller runs with, as (key of `tracking.gains.NAME`, value) pairs in the order of
/// docs/scenario.md; empty for a name that is not a controller.
std::vector<std::pair<std::string, double>> controller_gains(const std::string& name, const TrackingSettings& settings);

/// Ok when `name` is a controller (or, with `synchronization_too`, kSynchronizationController, which only
/// `huygens track` runs), else kBadInput "WHAT 'NAME' is not a controller; did you mean ...".
Status check_controller_name(const std::string& name, const std::string& what, bool synchronization_too = false);

}  // namespace huygens
