// Gain tuning: the search improves the stated cost on held-out offsets, not only on the tuning set, and
// rejected gains are rejected.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/tuning.hpp"
#include "support/planned_references.hpp"

namespace huygens {
namespace {

const Limits kPaper{0.2, 0.2, M_PI / 4, M_PI / 4};

PlannedMotion paper_like_reference() {
  PathSpec spec;
  spec.segments = {{SegmentType::kLine, 1.0},
                   {SegmentType::kArc, 0.0, 0.6, M_PI / 2},
                   {SegmentType::kLaneChange, 1.2, 0.0, 0.0, -0.3},
                   {SegmentType::kTurn, 0.0, 0.0, -M_PI / 2},
                   {SegmentType::kLine, 0.8}};
  return testing::planned_reference(spec, kPaper.scaled(0.5));
}

TEST(Tuning, ImprovesTheCostOnHeldOutOffsets) {
  const PlannedMotion ref = paper_like_reference();
  TrackingProblem problem{&ref, {0.05, 0.4}, kPaper, {}};
  problem.simulation.settle_time_s = 3.0;
  const std::vector<Pose2> tuning = seeded_offsets(3, 1), held_out = seeded_offsets(5, 2);
  for (const char* controller : {"linear", "bang_bang"}) {
    problem.simulation.estimator = std::string(controller) == "bang_bang" ? Estimator::kBanded : Estimator::kOdometry;
    TuneOptions o;
    o.controller = controller;
    o.offsets = tuning;
    o.max_evaluations = 40;
    const TuneReport r = tune_gains(problem, {}, o);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_LT(r.best_cost, r.initial_cost) << controller;
    EXPECT_LE(r.evaluations, 40);
    const double before = tracking_cost(problem, controller, {}, held_out).cost;
    const double after = tracking_cost(problem, controller, r.gains, held_out).cost;
    EXPECT_LT(after, before) << controller << ": held-out cost " << before << " -> " << after;
    std::printf("%s: tuning cost %.4g -> %.4g, held-out %.4g -> %.4g in %d evaluations\n", controller, r.initial_cost,
                r.best_cost, before, after, r.evaluations);
  }
}

// The deadline reaches the search: cancelled after the 3rd evaluation, the tuner stops there and says so, and
// without it the same search runs on to its own end.
TEST(Tuning, StopsAtTheDeadlineAndSaysSo) {
  const PlannedMotion ref = paper_like_reference();
  TrackingProblem problem{&ref, {0.05, 0.4}, kPaper, {}};
  problem.simulation.settle_time_s = 1.0;
  std::atomic<bool> cancel{false};
  TuneOptions o;
  o.controller = "linear";
  o.offsets = seeded_offsets(1, 1);
  o.max_evaluations = 8;
  o.deadline = Deadline::after(std::numeric_limits<double>::infinity(), &cancel);
  o.progress = [&](int evaluations, double) {
    if (evaluations == 3) cancel = true;
  };
  const TuneReport stopped = tune_gains(problem, {}, o);
  ASSERT_TRUE(stopped.status.ok()) << stopped.status.message;
  EXPECT_EQ(stopped.outcome, TuneTermination::kDeadline) << to_string(stopped.outcome);
  EXPECT_TRUE(stopped.hit_deadline);
  EXPECT_EQ(stopped.evaluations, 3);
  EXPECT_LE(stopped.best_cost, stopped.initial_cost);  // never worse than the start
  cancel = false;
  o.progress = nullptr;
  const TuneReport full = tune_gains(problem, {}, o);
  EXPECT_EQ(full.outcome, TuneTermination::kEvaluationBudget) << to_string(full.outcome);
  EXPECT_FALSE(full.hit_deadline);
  EXPECT_EQ(full.evaluations, 8);
}

TEST(Tuning, RejectsGainsWhoseRunDiverges) {
  const PlannedMotion ref = paper_like_reference();
  TrackingProblem problem{&ref, {0.05, 0.4}, kPaper, {}};
  ControllerGains g;
  g.linear = {0.0, 0.0, 0.0};  // no feedback at all: a 0.9 m offset is never corrected
  const CostBreakdown c = tracking_cost(problem, "linear", g, {{0.0, 0.9, 0.5}});
  EXPECT_EQ(c.cost, kRejectedCost);
  EXPECT_EQ(c.rejected, 1);
  EXPECT_NE(c.rejection.find("diverged"), std::string::npos) << c.rejection;
}

TEST(Tuning, GainVectorsRoundTrip) {
  ControllerGains g;
  const GainVector v = tunable_gains("linear", g);
  ASSERT_EQ(v.names.size(), 3u);
  EXPECT_EQ(v.names[1], "k_y");
  const ControllerGains h = with_tuned_values("linear", g, {1.5, 2.5, 3.5});
  EXPECT_EQ(h.linear.k_y_per_ms, 2.5);
  EXPECT_TRUE(tunable_gains("nonsense", g).names.empty());
  EXPECT_EQ(make_controller("nonsense", g), nullptr);
}

}  // namespace
}  // namespace huygens
