#include "huygens/scenario/controller_names.hpp"

#include <iterator>

#include "scenario_tracking.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

template <typename Gains>
std::vector<std::pair<std::string, double>> listed(const GainFields<Gains>& fields, const Gains& gains) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& f : fields) out.emplace_back(f.name, gains.*(f.field));
  return out;
}

}  // namespace

std::vector<std::pair<std::string, double>> controller_gains(const std::string& name,
                                                             const TrackingSettings& settings) {
  if (name == "linear") return listed(linear_gain_fields(), settings.gains.linear);
  if (name == "pure_pursuit") return listed(pure_pursuit_gain_fields(), settings.gains.pure_pursuit);
  if (name == "bang_bang") return listed(bang_bang_gain_fields(), settings.gains.bang_bang);
  if (name == kSynchronizationController) return synchronization_gain_list(settings.synchronization);
  return {};
}

Status check_controller_name(const std::string& name, const std::string& what, bool synchronization_too) {
  schema::Keys names(std::begin(kTrackingControllers), std::end(kTrackingControllers));
  if (synchronization_too) names.push_back(kSynchronizationController);
  for (const std::string& known : names) {
    if (name == known) return Status::Ok();
  }
  return Status::BadInput(what + " '" + excerpt(name) + "' is not a controller" +
                          schema::suggestion(name, names, "controllers"));
}

}  // namespace huygens
