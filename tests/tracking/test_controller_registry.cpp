// The controller registry (tracking/controller_registry.hpp): one row per controller, and what iterates it agrees
// with the rows (factory names, gain tables, tunable boxes, names text).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "huygens/tracking/controller_registry.hpp"

namespace huygens {
namespace {

TEST(ControllerRegistry, EveryKinematicRowBuildsItsControllerWithItsGains) {
  int kinematic = 0;
  for (const ControllerRow& row : controller_registry()) {
    if (row.level != ControllerLevel::kKinematic) continue;
    ++kinematic;
    ASSERT_TRUE(row.make && row.gains && row.valid) << row.name;
    const std::unique_ptr<KinematicController> c = make_controller(row.name, ControllerGains{});
    ASSERT_TRUE(c) << row.name;
    EXPECT_EQ(c->name(), row.name);
    ControllerGains g;
    std::set<std::string> names;
    for (const GainSlot& slot : row.gains(g)) {
      EXPECT_TRUE(names.insert(slot.name).second) << row.name << "." << slot.name << " twice";
      if (slot.tunable) {  // the default lies in the search box
        EXPECT_LE(slot.lower, *slot.value) << row.name << "." << slot.name;
        EXPECT_GE(slot.upper, *slot.value) << row.name << "." << slot.name;
      }
    }
    EXPECT_FALSE(names.empty()) << row.name;
    EXPECT_TRUE(row.valid(g, nullptr)) << row.name << ": the default gains are valid";
    EXPECT_FALSE(tunable_gains(row.name, g).names.empty()) << row.name;
  }
  EXPECT_EQ(kinematic, 3);
  EXPECT_EQ(controller_names(ControllerLevel::kKinematic),
            (std::vector<std::string>{"linear", "pure_pursuit", "bang_bang"}));  // compare's order
}

TEST(ControllerRegistry, SlotsWriteIntoTheGainsTheyViewAndTuningKeepsRelations) {
  ControllerGains g;
  for (const GainSlot& slot : find_controller("linear")->gains(g))
    if (std::string(slot.name) == "k_y") *slot.value = 7.5;
  EXPECT_EQ(g.linear.k_y_per_ms, 7.5);
  const GainVector v = tunable_gains("pure_pursuit", g);
  std::vector<double> values = v.lower;  // lookahead_max at its lower bound, below the default lookahead_min
  const ControllerGains tuned = with_tuned_values("pure_pursuit", g, values);
  EXPECT_LE(tuned.pure_pursuit.lookahead_min_m, tuned.pure_pursuit.lookahead_max_m);
}

TEST(ControllerRegistry, TheSynchronizationControllerIsATorqueRow) {
  const ControllerRow* sync = find_controller(kSynchronizationController);
  ASSERT_NE(sync, nullptr);
  EXPECT_EQ(sync->level, ControllerLevel::kTorque);
  EXPECT_EQ(make_controller(kSynchronizationController, {}), nullptr);
  EXPECT_EQ(find_controller("pure_persuit"), nullptr);
  EXPECT_EQ(controller_names_text(false), "linear, pure_pursuit or bang_bang");
  EXPECT_EQ(controller_names_text(true), "linear, pure_pursuit, bang_bang or synchronization");
}

}  // namespace
}  // namespace huygens
