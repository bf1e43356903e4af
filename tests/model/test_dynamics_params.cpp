// The models' parameter tables (model/dynamics_params.hpp) and the RobotDynamics variant (plant.hpp): keys and
// names unique, table order is the order the acceleration templates read p in, every bound violation named by key
// and value, the definite pair and the input limit checked, and the model name / enum / variant round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "huygens/model/plant.hpp"

namespace huygens {
namespace {

/// A value of each model with every table parameter distinct and valid (i + 1 scaled down; m12 small).
template <typename Model>
Model distinct_values(const Model& base) {
  Model m = base;
  const ParamTable<Model>& t = param_table(m);
  for (std::size_t i = 0; i < t.params.size(); ++i) t.params[i].set(&m, 0.1 * static_cast<double>(i + 1));
  if (t.definite) t.params[t.definite->off_diagonal].set(&m, -0.01);
  return m;
}

TEST(ParamTable, KeysAndNamesAreUniqueAndTheModelsRoundTripByName) {
  std::set<int> models;
  for_each_dynamics_model([&](const auto& m) {
    const auto& t = param_table(m);
    std::set<std::string> keys{"model", t.input_limit.key}, names;
    for (const auto& p : t.params) {
      EXPECT_TRUE(keys.insert(p.key).second) << t.name << ": key " << p.key << " twice";
      EXPECT_TRUE(names.insert(p.name).second) << t.name << ": name " << p.name << " twice";
      EXPECT_FALSE(std::string(p.unit).empty()) << p.key;
    }
    DynamicsModel parsed;
    ASSERT_TRUE(parse_dynamics_model(t.name, &parsed)) << t.name;
    EXPECT_EQ(parsed, t.model);
    EXPECT_STREQ(to_string(t.model), t.name);
    EXPECT_EQ(model_of(make_dynamics(t.model)), t.model);
    EXPECT_EQ(model_of(RobotDynamics{m}), t.model);
    EXPECT_TRUE(models.insert(static_cast<int>(t.model)).second) << t.name;
  });
  EXPECT_EQ(models.size(), std::variant_size_v<RobotDynamics>);
  DynamicsModel unused;
  EXPECT_FALSE(parse_dynamics_model("wheel", &unused));
}

TEST(ParamTable, OnlyTheUnicyclesB1IsHeldAndOnlyItsMassMatrixIsADefinitePair) {
  for_each_dynamics_model([&](const auto& m) {
    const auto& t = param_table(m);
    for (const auto& p : t.params) EXPECT_EQ(p.held, std::string(p.key) == "b1") << t.name << " " << p.key;
    EXPECT_EQ(t.definite.has_value(), t.model == DynamicsModel::kUnicycle) << t.name;
  });
  const auto& u = param_table<UnicycleDynamics>();
  ASSERT_TRUE(u.definite);
  EXPECT_STREQ(u.params[u.definite->diagonal].key, "m11");
  EXPECT_STREQ(u.params[u.definite->off_diagonal].key, "m12");
}

// Table order is the order of p in wheel_accelerations / unicycle_accelerations (what the fit integrates): the
// plant's accelerations equal those of the templates fed with the table's values.
TEST(ParamTable, TableOrderIsTheAccelerationTemplatesOrder) {
  const double w[2] = {0.7, -1.3}, tau[2] = {0.4, -0.2}, width = 0.01;
  double want[2], got[2];
  const WheelDynamics wheels = distinct_values(synchronization_wheels());
  std::vector<double> p = param_table(wheels).values(wheels);
  wheel_accelerations(p.data(), w, tau, width, want);
  plant_accelerations(wheels, w, tau, width, got);
  EXPECT_EQ(got[0], want[0]);
  EXPECT_EQ(got[1], want[1]);
  const UnicycleDynamics uni = distinct_values(table1_unicycle());
  p = param_table(uni).values(uni);
  unicycle_accelerations(p.data(), w, tau, uni.wheel_radius_m, uni.half_track_m, width, want);
  plant_accelerations(uni, w, tau, width, got);
  EXPECT_EQ(got[0], want[0]);
  EXPECT_EQ(got[1], want[1]);
  // The voltage model per wheel angle: the wheels' template on (kA r, kV r, kS) of each side, in table order.
  const VoltageDynamics volts = distinct_values(VoltageDynamics{});
  p = param_table(volts).values(volts);
  const double r = volts.wheel_radius_m;
  const double pw[6] = {p[0] * r, p[1] * r, p[2], p[3] * r, p[4] * r, p[5]};
  wheel_accelerations(pw, w, tau, width, want);
  plant_accelerations(volts, w, tau, width, got);
  EXPECT_EQ(got[0], want[0]);
  EXPECT_EQ(got[1], want[1]);
  EXPECT_EQ(VoltageDynamics::from_wheels(volts.as_wheels(), r).left.kA_Vs2pm, volts.left.kA_Vs2pm);
}

/// A value that breaks `bound` and its text as format_csv_number writes it.
std::pair<double, std::string> breaking(ParamBound bound) {
  switch (bound) {
    case ParamBound::kPositive:
      return {0.0, "0"};
    case ParamBound::kNonNegative:
      return {-0.25, "-0.25"};
    case ParamBound::kFinite:
      return {std::numeric_limits<double>::infinity(), "inf"};
  }
  return {0.0, ""};
}

TEST(ParamTable, EveryBoundViolationNamesKeyValueUnitAndRule) {
  int checked = 0;
  for_each_dynamics_model([&](const auto& model) {
    const auto& t = param_table(model);
    const auto good = distinct_values(model);
    std::string why;
    ASSERT_TRUE(good.IsValid(&why)) << t.name << ": " << why;
    for (const auto& p : t.params) {
      auto bad = good;
      const auto [value, text] = breaking(p.bound);
      p.set(&bad, value);
      ASSERT_FALSE(bad.IsValid(&why)) << t.name << " " << p.key;
      EXPECT_EQ(why, std::string(p.key) + " " + text + " " + p.unit + " " + bound_text(p.bound)) << why;
      EXPECT_FALSE(is_valid(RobotDynamics{bad}, nullptr)) << p.key;
      ++checked;
    }
    auto bad = good;
    bad.*(t.input_limit.member) = 0.0;
    ASSERT_FALSE(bad.IsValid(&why));
    EXPECT_EQ(why, std::string(t.input_limit.key) + " 0 " + t.input_limit.unit + " must be positive");
  });
  EXPECT_EQ(checked, 6 + 9 + 6);
  UnicycleDynamics u = distinct_values(table1_unicycle());
  u.m12_kgm2 = -0.1;  // |m12| = m11 = 0.1: M singular
  std::string why;
  EXPECT_FALSE(u.IsValid(&why));
  EXPECT_EQ(why, "m12 -0.1 kg m^2 must satisfy |m12| < m11 (M positive definite)");
}

TEST(Plant, InputLimitIsTheModelsOwnAndStepPlantIsOneIntervalOfSimulatePlant) {
  WheelDynamics w = synchronization_wheels();
  w.torque_limit_Nm = 0.3;
  VoltageDynamics v;
  v.voltage_limit_V = 6.0;
  EXPECT_EQ(input_limit(w), 0.3);
  EXPECT_EQ(input_limit(v), 6.0);
  EXPECT_TRUE(std::isinf(input_limit(table1_unicycle())));
  const std::vector<double> t = {0.0, 0.013, 0.021}, tl = {1.0, -1.0, 0.0}, tr = {0.2, 0.1, 0.0};
  for (const RobotDynamics& d : {RobotDynamics{w}, RobotDynamics{table1_unicycle()}, RobotDynamics{v}}) {
    std::vector<PlantState> x;
    const PlantSimOptions o{2e-3, 0.0};
    ASSERT_TRUE(simulate_plant(d, t, tl, tr, {0.1, 0.2, 0.5, -0.5}, o, &x).ok());
    PlantState s{0.1, 0.2, 0.5, -0.5};
    for (std::size_t k = 0; k + 1 < t.size(); ++k) {
      step_plant(d, &s, {tl[k], tr[k]}, t[k + 1] - t[k], o);
      EXPECT_EQ(s, x[k + 1]) << to_string(model_of(d)) << " interval " << k;
    }
  }
  // The clamp: 1 N m held on a wheel limited to 0.3 N m is 0.3 N m.
  PlantState clamped{}, limit{};
  step_plant(w, &clamped, {1.0, 1.0}, 0.01, {});
  step_plant(w, &limit, {0.3, 0.3}, 0.01, {});
  EXPECT_EQ(clamped, limit);
}

}  // namespace
}  // namespace huygens
