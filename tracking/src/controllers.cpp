#include "huygens/tracking/controllers.hpp"

#include "huygens/tracking/controller_registry.hpp"

#include <algorithm>

namespace huygens {

const GainFields<LinearGains>& linear_gain_fields() {
  static const GainFields<LinearGains> fields = {{"k_x", &LinearGains::k_x_per_s, true, 0.1, 10.0},
                                                 {"k_y", &LinearGains::k_y_per_ms, true, 0.1, 50.0},
                                                 {"k_phi", &LinearGains::k_phi_per_s, true, 0.1, 10.0}};
  return fields;
}

const GainFields<PurePursuitGains>& pure_pursuit_gain_fields() {
  static const GainFields<PurePursuitGains> fields = {
      {"lookahead_time", &PurePursuitGains::lookahead_time_s, true, 0.2, 4.0},
      {"lookahead_min", &PurePursuitGains::lookahead_min_m},
      {"lookahead_max", &PurePursuitGains::lookahead_max_m, true, 0.1, 2.0},
      {"regulation_radius", &PurePursuitGains::regulation_radius_m, true, 0.02, 2.0},
      {"k_progress", &PurePursuitGains::k_progress_per_s, true, 0.0, 5.0},
      {"rotate_threshold", &PurePursuitGains::rotate_threshold_rad},
      {"rotate_release", &PurePursuitGains::rotate_release_rad},
      {"k_rotate", &PurePursuitGains::k_rotate_per_s}};
  return fields;
}

const GainFields<BangBangGains>& bang_bang_gain_fields() {
  static const GainFields<BangBangGains> fields = {
      {"cx_fraction", &BangBangGains::cx_fraction, true, 0.02, 1.0},
      {"cx_min_fraction", &BangBangGains::cx_min_fraction},
      {"v_floor", &BangBangGains::v_floor_mps},
      {"v_rest", &BangBangGains::v_rest_mps},
      {"settle_samples", &BangBangGains::settle_samples, true, 1.0, 10.0},
      {"landing_layer", &BangBangGains::landing_layer_m, true, 0.0005, 0.05},
      {"park_enter", &BangBangGains::park_enter_m},
      {"park_leave", &BangBangGains::park_leave_m},
      {"park_drive_bearing", &BangBangGains::park_drive_bearing_rad},
      {"park_reach", &BangBangGains::park_reach_m}};
  return fields;
}

std::unique_ptr<KinematicController> make_controller(const std::string& name, const ControllerGains& g) {
  const ControllerRow* row = find_controller(name);
  return row && row->make ? row->make(g) : nullptr;
}

GainVector tunable_gains(const std::string& controller, const ControllerGains& g) {
  GainVector v;
  const ControllerRow* row = find_controller(controller);
  if (!row || !row->gains) return v;
  ControllerGains copy = g;
  for (const GainSlot& slot : row->gains(copy)) {
    if (!slot.tunable) continue;
    v.names.push_back(slot.name);
    v.values.push_back(std::clamp(*slot.value, slot.lower, slot.upper));
    v.lower.push_back(slot.lower);
    v.upper.push_back(slot.upper);
  }
  return v;
}

ControllerGains with_tuned_values(const std::string& controller, ControllerGains g, const std::vector<double>& values) {
  const ControllerRow* row = find_controller(controller);
  if (!row || !row->gains) return g;
  std::size_t i = 0;
  for (const GainSlot& slot : row->gains(g)) {
    if (slot.tunable && i < values.size()) *slot.value = values[i++];
  }
  if (row->after_tuning) row->after_tuning(&g);
  return g;
}

}  // namespace huygens
