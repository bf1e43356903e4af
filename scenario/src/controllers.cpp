#include "huygens/scenario/controller_names.hpp"

#include "scenario_tracking.hpp"
#include "yaml_schema.hpp"

namespace huygens {

std::vector<std::pair<std::string, double>> controller_gains(const std::string& name,
                                                             const TrackingSettings& settings) {
  if (name == kSynchronizationController) return synchronization_gain_list(settings.synchronization);
  std::vector<std::pair<std::string, double>> out;
  const ControllerRow* row = find_controller(name);
  if (!row || !row->gains) return out;
  ControllerGains copy = settings.gains;
  for (const GainSlot& slot : row->gains(copy)) out.emplace_back(slot.name, *slot.value);
  return out;
}

Status check_controller_name(const std::string& name, const std::string& what, bool synchronization_too) {
  schema::Keys names;
  for (const ControllerRow& row : controller_registry()) {
    if (row.level == ControllerLevel::kKinematic || synchronization_too) names.emplace_back(row.name);
  }
  for (const std::string& known : names) {
    if (name == known) return Status::Ok();
  }
  return Status::BadInput(what + " '" + excerpt(name) + "' is not a controller" +
                          schema::suggestion(name, names, "controllers"));
}

}  // namespace huygens
