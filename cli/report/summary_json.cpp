#include "report/summary_json.hpp"

#include <cmath>

namespace huygens::summary {

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json pose_json(const Pose2& p) {
  return {{"x_m", number(p.x_m)}, {"y_m", number(p.y_m)}, {"theta_rad", number(p.theta_rad)}};
}

Json limits_json(const Limits& l) {
  Json limits = {{"v_max_mps", number(l.v_max_mps)}, {"a_max_mps2", number(l.a_max_mps2)}};
  limits["omega_max_radps"] = number(l.omega_max_radps);
  limits["alpha_max_radps2"] = number(l.alpha_max_radps2);
  return limits;
}

std::string dump(const Json& j) { return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"; }

}  // namespace huygens::summary
