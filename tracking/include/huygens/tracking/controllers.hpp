#pragma once
// The kinematic controllers' gains together, each controller's gain table, and its tunable gains as a bounded
// vector (what `huygens tune` searches); the controllers by name are the registry's rows (controller_registry.hpp).
#include <memory>
#include <string>
#include <vector>

#include "huygens/tracking/bang_bang.hpp"
#include "huygens/tracking/linear_tracker.hpp"
#include "huygens/tracking/pure_pursuit.hpp"

namespace huygens {

struct ControllerGains {
  LinearGains linear;
  PurePursuitGains pure_pursuit;
  BangBangGains bang_bang;
};

/// The kinematic controller `name` of the registry (controller_registry.hpp); nullptr for any other name.
std::unique_ptr<KinematicController> make_controller(const std::string& name, const ControllerGains& gains);

/// One gain of a controller: its key in the scenario's `tracking.gains.<controller>` block (and in gains files),
/// the field it sets, and, for the gains `huygens tune` searches, the search box.
template <typename Gains>
struct GainField {
  const char* name;
  double Gains::*field;
  bool tunable = false;
  double lower = 0.0, upper = 0.0;
};
template <typename Gains>
using GainFields = std::vector<GainField<Gains>>;

/// Every gain of each controller, in the order of docs/scenario.md: the one table the scenario parser, the
/// summaries and the tuner read.
const GainFields<LinearGains>& linear_gain_fields();
const GainFields<PurePursuitGains>& pure_pursuit_gain_fields();
const GainFields<BangBangGains>& bang_bang_gain_fields();

/// One controller's tunable gains: names as in the scenario's `tracking.gains.<controller>` block, values,
/// and the search box.
struct GainVector {
  std::vector<std::string> names;
  std::vector<double> values, lower, upper;
};

/// The tunable gains of `controller` (empty for an unknown name).
GainVector tunable_gains(const std::string& controller, const ControllerGains& gains);
/// `gains` with `controller`'s tunable gains replaced by `values` (in tunable_gains' order).
ControllerGains with_tuned_values(const std::string& controller, ControllerGains gains,
                                  const std::vector<double>& values);

}  // namespace huygens
