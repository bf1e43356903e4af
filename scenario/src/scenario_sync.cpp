// The scenario keys of the synchronization controller (docs/scenario.md, docs/synchronization.md):
// tracking.gains.synchronization, tracking.initial_wheel_error and the top-level reference.time_law.
#include <cmath>
#include <string>

#include "scenario_tracking.hpp"
#include "schema_tables.hpp"
#include "yaml_schema.hpp"

namespace huygens {
namespace {

/// The gain keys of one wheel, each with its field, unit and whether 0 is allowed.
struct SyncGainKey {
  const char* key;
  const char* unit;
  double SyncWheelGains::*field;
  bool zero_ok;
};

const SyncGainKey kSyncGainKeys[] = {
    {"k_p", "N m/rad", &SyncWheelGains::kp_Nm_per_rad, false},
    {"k_d", "N m s/rad", &SyncWheelGains::kd_Nms_per_rad, false},
    {"beta", "1/s", &SyncWheelGains::beta_per_s, true},
    {"mu1", "1/s", &SyncWheelGains::mu1_per_s, false},
    {"mu2", "1/s^2", &SyncWheelGains::mu2_per_s2, false},
};

/// Reads the gain keys present in `node` into `out` (both wheels when `out2` is given).
void read_wheel_gains(const YAML::Node& node, const std::string& ctx, SyncWheelGains* out, SyncWheelGains* out2) {
  for (const SyncGainKey& k : kSyncGainKeys) {
    if (!node[k.key]) continue;
    const schema::Number n = schema::read_number(node, k.key, ctx, k.unit);
    schema::require(k.zero_ok ? n.value >= 0.0 : n.value > 0.0, n, ctx,
                    k.zero_ok ? "must be >= 0" : "must be positive");
    out->*k.field = n.value;
    if (out2) out2->*k.field = n.value;
  }
}

}  // namespace

std::vector<std::pair<std::string, double>> synchronization_gain_list(const SynchronizationOptions& o) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& [side, gains] : {std::pair{"left", &o.left}, std::pair{"right", &o.right}}) {
    for (const SyncGainKey& k : kSyncGainKeys) out.emplace_back(std::string(side) + "." + k.key, gains->*k.field);
  }
  return out;
}

void read_synchronization_gains(const YAML::Node& gains, const std::string& context, SynchronizationOptions* out) {
  const YAML::Node node = gains["synchronization"];
  if (!node) return;
  const std::string ctx = context + ".synchronization";
  schema::Keys keys{"beta_form", "coupling", "left", "right"};
  for (const SyncGainKey& k : kSyncGainKeys) keys.push_back(k.key);
  schema::check_keys(node, keys, ctx, schema::key_node(gains, "synchronization"));
  if (const YAML::Node form = node["beta_form"]) {
    const std::string text = form.IsScalar() ? form.Scalar() : "";
    if (text == "coupling_weighted")
      out->beta_form = BetaForm::kCouplingWeighted;
    else if (text == "extraction")
      out->beta_form = BetaForm::kExtraction;
    else {
      schema::fail(form, ctx + ": unknown beta_form '" + excerpt(text) + "'" +
                             schema::suggestion(text, {"coupling_weighted", "extraction"}, "beta forms"));
    }
  }
  if (const YAML::Node form = node["coupling"]) {
    const std::string text = form.IsScalar() ? form.Scalar() : "";
    bool known = false;
    for (CouplingForm f : {CouplingForm::kAuto, CouplingForm::kCurvature, CouplingForm::kAngle}) {
      if (text == coupling_form_name(f)) {
        out->coupling = f;
        known = true;
      }
    }
    if (!known) {
      schema::fail(form, ctx + ": unknown coupling '" + excerpt(text) + "'" +
                             schema::suggestion(text, {"auto", "curvature", "angle"}, "coupling forms"));
    }
  }
  read_wheel_gains(node, ctx, &out->left, &out->right);  // common values first, per-wheel blocks over them
  for (const auto& [side, wheel] : {std::pair{"left", &out->left}, std::pair{"right", &out->right}}) {
    const YAML::Node w = node[side];
    if (!w) continue;
    const std::string wctx = ctx + "." + side;
    schema::Keys wheel_keys;
    for (const SyncGainKey& k : kSyncGainKeys) wheel_keys.push_back(k.key);
    schema::check_keys(w, wheel_keys, wctx, schema::key_node(node, side));
    read_wheel_gains(w, wctx, wheel, nullptr);
  }
}

void read_initial_wheel_error(const YAML::Node& t, TrackingSettings* s) {
  const YAML::Node node = t["initial_wheel_error"];
  if (!node) return;
  schema::check_table_keys(node, schema::initial_wheel_error_table(), schema::key_node(t, "initial_wheel_error"));
  schema::read_fields(node, schema::initial_wheel_error_table(), s);
}

std::optional<TimeLawSpec> read_time_law(const YAML::Node& root) {
  const YAML::Node reference = root["reference"];
  if (!reference) return std::nullopt;
  schema::check_keys(reference, {"time_law"}, "reference", schema::key_node(root, "reference"));
  const YAML::Node node = schema::require_key(reference, "time_law", "reference");
  const std::string ctx = "reference.time_law";
  schema::check_table_keys(node, schema::time_law_table(), schema::key_node(reference, "time_law"));
  const YAML::Node c = schema::require_key(node, "coefficients", ctx);
  if (!c.IsSequence() || c.size() < 2) {
    schema::fail(schema::key_node(node, "coefficients"),
                 ctx + ".coefficients must be a list of at least 2 numbers [m, m/s, m/s^2, ...], got " +
                     (c.IsSequence() ? std::to_string(c.size()) + " entries" : schema::kind_of(c)));
  }
  TimeLawSpec spec;
  for (std::size_t k = 0; k < c.size(); ++k) {
    double value = 0.0;
    if (!schema::decode_number(c[k], &value) || !std::isfinite(value)) {
      schema::fail(c[k], ctx + ".coefficients[" + std::to_string(k) + "] '" +
                             (c[k].IsScalar() ? schema::text_of(c[k]) : "") + "' is not a finite number");
    }
    spec.coefficients.push_back(value);
  }
  schema::read_fields(node, schema::time_law_table(), &spec);  // duration
  return spec;
}

}  // namespace huygens
