#pragma once
// The controller registry: one row per controller (name, level, one-line summary, plot colour, factory, gain table),
// iterated by make_controller, the scenario parser (controller names and `tracking.gains` blocks), the help texts,
// `compare`, the tuner and the plots. Adding a kinematic controller is its file and one row in
// controller_registry.cpp (with its gains in ControllerGains, controllers.hpp).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "huygens/tracking/controllers.hpp"

namespace huygens {

/// The torque-level controller of the synchronization paper (synchronization.hpp): a row of its own level, run by
/// `huygens track` only (its own closed loop, wheel_simulator.hpp).
inline constexpr const char* kSynchronizationController = "synchronization";

enum class ControllerLevel {
  kKinematic,  ///< commands a body twist (KinematicController); simulate_tracking runs it
  kTorque,     ///< commands wheel torques; has its own loop
};
/// "kinematic", "torque".
const char* to_string(ControllerLevel level);

/// One gain of a row, as a view into a ControllerGains: its key in `tracking.gains.NAME`, the value, and the search
/// box of the gains `huygens tune` searches.
struct GainSlot {
  const char* name;
  double* value;
  bool tunable = false;
  double lower = 0.0, upper = 0.0;
};

struct ControllerRow {
  const char* name;
  ControllerLevel level;
  const char* summary;         ///< what the law is, for help texts
  std::uint8_t colour_rgb[3];  ///< its colour in the plots
  /// Kinematic rows: the controller with these gains; torque rows: nullptr.
  std::unique_ptr<KinematicController> (*make)(const ControllerGains& gains);
  /// Kinematic rows: the row's gains inside `gains`, in the order of docs/scenario.md; torque rows: nullptr (the
  /// synchronization gains are SynchronizationOptions, read by the scenario's own block reader).
  std::vector<GainSlot> (*gains)(ControllerGains& gains);
  /// Kinematic rows: the row's gains checked (their IsValid).
  bool (*valid)(const ControllerGains& gains, std::string* error);
  /// Kinematic rows, may be nullptr: restores relations between gains that the search box does not know (e.g.
  /// lookahead_min <= lookahead_max), after tuned values were written.
  void (*after_tuning)(ControllerGains* gains);
};

/// Every controller, kinematic ones first in the order `compare` runs them.
const std::vector<ControllerRow>& controller_registry();
/// The row of `name`, or nullptr.
const ControllerRow* find_controller(const std::string& name);
/// The names of the rows of `level`, in registry order.
const std::vector<std::string>& controller_names(ControllerLevel level);
/// "a, b or c": the names of the kinematic rows, and of the torque rows too with `torque_too` (for help texts).
std::string controller_names_text(bool torque_too);

}  // namespace huygens
