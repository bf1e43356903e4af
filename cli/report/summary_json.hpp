#pragma once
// JSON of the commands' summary.json files (plan, track): keys carry their units, objects keep the order
// written, and a number that is not finite is written as null, never as invalid JSON.
#include <nlohmann/json.hpp>
#include <string>

#include "huygens/model/limits.hpp"
#include "huygens/model/pose.hpp"

namespace huygens::summary {

using Json = nlohmann::ordered_json;

/// A finite number, or null.
Json number(double x);
/// {x_m, y_m, theta_rad}.
Json pose_json(const Pose2& p);
/// {v_max_mps, a_max_mps2, omega_max_radps, alpha_max_radps2}.
Json limits_json(const Limits& l);
/// The text of a summary file: indented by 2, ending in a newline.
std::string dump(const Json& j);

}  // namespace huygens::summary
