#pragma once
// The scenario schema's keys as data (docs/scenario.md lists the same): every block's field table, flattened, for
// the docs test and for tools that describe the schema. The tables themselves live in scenario/src/schema_tables.cpp.
#include <string>
#include <utility>
#include <vector>

#include "huygens/tracking/fleet.hpp"

namespace huygens {

/// One key of one block of the scenario schema.
struct SchemaKey {
  std::string block;         ///< "limits", "fleet.gains", "tracking.start_offset"
  std::string key;           ///< as written in the file ("v_max"); an angle key also accepts KEY_deg
  std::string unit;          ///< "m/s^2", "" for none; an angle key's unit is "rad"
  std::string default_text;  ///< "0.02", "required", or how the default is derived ("half of `limits`"); "" none
  std::string rule;          ///< "> 0", ">= 0", "finite", "angle", or "" (a map, a list or a name: see its block)
  std::string meaning;       ///< one line
  bool angle = false;        ///< KEY in rad or KEY_deg in deg, never both
};

/// Every key of the table-driven blocks, block by block in file order.
const std::vector<SchemaKey>& scenario_schema_keys();

/// Values of a block as summary.json's values_used names them: the key and its unit ("k1_per_s", "b1_Nspm"), in the
/// table's order.
using SchemaValues = std::vector<std::pair<std::string, double>>;
SchemaValues fleet_gains_values(const FleetOptions& options);     ///< fleet.gains: k1_per_s ... gamma
SchemaValues fleet_friction_values(const FleetOptions& options);  ///< fleet.friction: a1_N ... b2_Nms
/// fleet.divergence: divergence_position_m, divergence_coordination
SchemaValues fleet_divergence_values(const FleetOptions& options);

}  // namespace huygens
