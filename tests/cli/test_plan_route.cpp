// `huygens plan` with `goal` and `map` end to end: the shipped maps plan, their files pass `huygens check` and end
// at the goal; the same seed and iterations give byte-identical files in separate processes; no route exits 3 with
// the reason, writing only approximate_trajectory.csv when there is an approximate route.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "huygens/model/csv.hpp"
#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::RunResult;

constexpr double kGoalTolM = 1e-9;  ///< the last row is at the goal position within this [m]
const char* const kMaps[] = {"map_office", "map_circles", "map_narrow"};

/// A 6 m x 4 m map with a wall across the whole box at x = 3 (no route from one side to the other).
std::string walled_scenario(const std::string& start, const std::string& goal) {
  return "limits: {v_max: 0.2, a_max: 0.2, omega_max: 0.7853981633974483, alpha_max: 0.7853981633974483}\n"
         "robot: {footprint_radius: 0.2}\n"
         "start: " +
         start + "\ngoal: " + goal +
         "\n"
         "map:\n  bounds: [0, 0, 6, 4]\n  obstacles:\n    - [[2.9, -1], [3.1, -1], [3.1, 5], [2.9, 5]]\n"
         "planner: {iterations: 400}\n";
}

class PlanRouteTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<testing::TempDir>("test_plan_route");
    for (const char* name : kMaps) {
      const RunResult r = run(std::string("plan ") + example(std::string(name) + ".yaml") + " -o " + out(name));
      ASSERT_EQ(r.exit_code, 0) << name << "\n" << r.out << r.err;
      ASSERT_TRUE(r.err.empty()) << r.err;  // OMPL prints nothing
    }
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static RunResult run(const std::string& args) { return testing::run_huygens(*dir_, args); }
  static std::string out(const std::string& name) { return dir_->file(name); }
  static nlohmann::json summary(const std::string& name) {
    return nlohmann::json::parse(dir_->read(name + "/summary.json"));
  }
  static std::unique_ptr<testing::TempDir> dir_;
};
std::unique_ptr<testing::TempDir> PlanRouteTest::dir_;

TEST_F(PlanRouteTest, ShippedMapsPassTheCheckerAndEndAtTheGoal) {
  for (const char* name : kMaps) {
    SCOPED_TRACE(name);
    for (const char* file : {"trajectory.csv", "summary.json", "plan.png", "plan.svg"}) {
      EXPECT_TRUE(fs::exists(out(name) + "/" + file)) << file;
    }
    EXPECT_FALSE(fs::exists(out(name) + "/approximate_trajectory.csv"));
    const RunResult check =
        run("check " + out(name) + "/trajectory.csv --scenario " + example(std::string(name) + ".yaml"));
    EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
    const nlohmann::json s = summary(name);
    EXPECT_EQ(s["status"], "ok");
    EXPECT_EQ(s["outcome"], "planned");
    const nlohmann::json& route = s["route"];
    EXPECT_EQ(route["approximate"], false);
    EXPECT_EQ(route["termination"], "exact");
    EXPECT_EQ(route["time_budget_hit"], false);
    EXPECT_EQ(route["iterations_run"], route["planner"]["iterations"]);
    EXPECT_EQ(route["clearance_check"]["ok"], true);
    EXPECT_GE(route["clearance_check"]["certified_lower_m"].get<double>(), route["required_distance_m"].get<double>());
    EXPECT_LE(route["route_length_m"].get<double>(), route["ompl_route_length_m"].get<double>() + 1e-12);
    CsvTable table;
    Trajectory t;
    ASSERT_TRUE(read_csv(out(name) + "/trajectory.csv", &table).ok());
    ASSERT_TRUE(trajectory_from_csv(table, &t, name).ok());
    const nlohmann::json& goal = s["end_pose"]["requested"];
    EXPECT_NEAR(t.samples.back().x_m, goal["x_m"].get<double>(), kGoalTolM);
    EXPECT_NEAR(t.samples.back().y_m, goal["y_m"].get<double>(), kGoalTolM);
    EXPECT_NEAR(std::remainder(t.samples.back().theta_rad - goal["theta_rad"].get<double>(), 2 * M_PI), 0.0, 1e-9);
  }
}

TEST_F(PlanRouteTest, SameSeedGivesByteIdenticalFilesInAnotherProcess) {
  const std::string again = out("office_again"), other = out("office_seed2");
  ASSERT_EQ(run("plan " + example("map_office.yaml") + " -o " + again).exit_code, 0);
  for (const char* file : {"trajectory.csv", "summary.json"}) {
    EXPECT_EQ(dir_->read(std::string("map_office/") + file), dir_->read(std::string("office_again/") + file)) << file;
  }
  // Another seed (a copy of the scenario with seed 2) draws another route.
  std::ifstream in(example("map_office.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::size_t at = yaml.find("seed: 1}");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 8, "seed: 2}");
  ASSERT_EQ(run("plan " + dir_->write("office_seed2.yaml", yaml) + " -o " + other + " --no-plot").exit_code, 0);
  EXPECT_NE(summary("map_office")["route"]["ompl_route"], summary("office_seed2")["route"]["ompl_route"]);
}

TEST_F(PlanRouteTest, StopTransitionsTurnInPlaceAtEveryCorner) {
  const RunResult r =
      run("plan " + example("map_circles.yaml") + " -o " + out("circles_stop") + " --transitions stop --no-plot");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json s = summary("circles_stop");
  EXPECT_EQ(s["route"]["fillets"], 0);
  EXPECT_EQ(s["route"]["turns_in_place_at_corners"], s["route"]["corners"].size());
  EXPECT_EQ(run("check " + out("circles_stop") + "/trajectory.csv --scenario " + example("map_circles.yaml")).exit_code,
            0);
}

TEST_F(PlanRouteTest, NoRouteExitsThreeAndWritesOnlyTheApproximateTrajectory) {
  const std::string scenario =
      dir_->write("walled.yaml", walled_scenario("{x: 1, y: 2, theta: 0}", "{x: 5, y: 2, theta: 0}"));
  const RunResult r = run("plan " + scenario + " -o " + out("walled"));
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;
  EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("no route to the goal (5, 2) within 400 iterations"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("walled") + "/trajectory.csv"));
  ASSERT_TRUE(fs::exists(out("walled") + "/approximate_trajectory.csv"));
  const nlohmann::json s = summary("walled");
  EXPECT_EQ(s["status"], "approximate");
  EXPECT_EQ(s["outcome"], "planned_approximate_route");
  EXPECT_EQ(s["route"]["approximate"], true);
  EXPECT_EQ(s["route"]["termination"], "approximate");
  EXPECT_TRUE(s["route"]["first_solution_iteration"].is_null());
  EXPECT_NE(r.out.find("no exact solution"), std::string::npos) << r.out;
  const double gap = s["route"]["goal_distance_m"].get<double>();
  EXPECT_GT(gap, 2.0 - 0.1 - 0.2);  // from x <= 3 - 0.1 - 0.2 to x = 5
  EXPECT_NE(r.err.find("the closest route ends"), std::string::npos);
  EXPECT_EQ(run("check " + out("walled") + "/approximate_trajectory.csv --scenario " + scenario).exit_code, 0);
}

// huygens track follows the same route search (under tracking's reference limits) and tracks it; no route is exit 3
// there too, with nothing written.
TEST_F(PlanRouteTest, TrackFollowsTheSearchedRoute) {
  const RunResult r =
      run("track " + example("map_circles.yaml") + " --controller linear --no-plot -o " + out("track_circles"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json s = summary("track_circles");
  EXPECT_EQ(s["status"], "ok");
  EXPECT_LT(s["final_distance_m"].get<double>(), 0.02);
  const std::string scenario =
      dir_->write("walled_track.yaml", walled_scenario("{x: 1, y: 2, theta: 0}", "{x: 5, y: 2, theta: 0}"));
  const RunResult none = run("track " + scenario + " --no-plot -o " + out("walled_track"));
  EXPECT_EQ(none.exit_code, 3) << none.err;
  EXPECT_EQ(testing::line_count(none.err), 1) << none.err;
  EXPECT_FALSE(fs::exists(out("walled_track")));
}

TEST_F(PlanRouteTest, StartOrGoalInCollisionOrOutsideExitsThreeAndWritesNothing) {
  const std::string in_wall =
      dir_->write("in_wall.yaml", walled_scenario("{x: 3, y: 2, theta: 0}", "{x: 5, y: 2, theta: 0}"));
  RunResult r = run("plan " + in_wall + " -o " + out("in_wall"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("start (3, 2) is in collision"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("in_wall")));
  const std::string outside =
      dir_->write("outside.yaml", walled_scenario("{x: 1, y: 2, theta: 0}", "{x: 7, y: 2, theta: 0}"));
  r = run("plan " + outside + " -o " + out("outside"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("goal (7, 2) is outside map.bounds"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out("outside")));
}

}  // namespace
}  // namespace huygens
