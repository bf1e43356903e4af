#pragma once
// Gain tuning: a stated tracking cost over a scenario and a set of seeded start offsets, minimised over a
// controller's bounded gains by a derivative-free method (Subplex, see solvers/bounded_minimize.hpp).
//
// Cost of one run:  J = rms(e_y) / 1 cm + rms(e_theta) / 0.05 rad + final distance to the end pose / 1 cm,
// averaged over the offsets. A run that diverges, clips a command or whose true motion fails the checker
// is rejected: its gains cost kRejectedCost, whatever the other runs did. On the dynamic plant (simulation.plant)
// the checker is not applied (a physical robot's motion is not bounded by the limits); a run whose servo saturates
// most of the time ends kNotConverged and is rejected.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "huygens/model/deadline.hpp"
#include "huygens/tracking/controllers.hpp"
#include "huygens/tracking/simulator.hpp"

namespace huygens {

inline constexpr double kRejectedCost = 1e6;

/// `count` start offsets drawn uniformly in |x|, |y| <= position_m and |theta| <= heading_rad.
std::vector<Pose2> seeded_offsets(int count, std::uint64_t seed, double position_m = 0.05, double heading_rad = 0.15);

struct TrackingProblem {
  const MotionReference* reference = nullptr;
  DiffDriveGeometry robot;
  Limits limits;                 ///< actuator limits
  SimulationOptions simulation;  ///< start_offset is replaced by each offset in turn
};

struct CostBreakdown {
  double cost = 0.0;  ///< mean J, or kRejectedCost
  int runs = 0, rejected = 0;
  std::string rejection;  ///< why the first rejected run was rejected
};

CostBreakdown tracking_cost(const TrackingProblem& problem, const std::string& controller, const ControllerGains& gains,
                            const std::vector<Pose2>& offsets);

struct TuneOptions {
  std::string controller = "linear";
  std::vector<Pose2> offsets;  ///< the tuning set
  int max_evaluations = 150;
  /// Wall-clock budget of the search (model/deadline.hpp; default none), passed down to the minimiser, which polls it
  /// before every cost evaluation (an evaluation runs every offset once).
  Deadline deadline;
  std::function<void(int, double)> progress;  ///< (evaluations, best cost) after each evaluation
};

/// Why the search stopped.
enum class TuneTermination {
  kConverged,         ///< the minimiser's own criteria (step or value tolerance, or round-off) ended it
  kEvaluationBudget,  ///< max_evaluations spent
  kDeadline,          ///< options.deadline expired (or was cancelled)
  kFailed,            ///< the search itself failed (status not ok): no usable point
};
/// "converged", "evaluation_budget", "deadline", "failed" (tune_report.json's `outcome`).
const char* to_string(TuneTermination termination);

struct TuneReport {
  Status status;
  GainVector initial, best;
  ControllerGains gains;  ///< the input gains with the best values
  double initial_cost = 0.0, best_cost = 0.0;
  int evaluations = 0;
  double seconds = 0.0;
  TuneTermination outcome = TuneTermination::kFailed;
  bool hit_deadline = false;  ///< outcome == kDeadline
  std::string termination;    ///< the minimiser's reason, in words
};

TuneReport tune_gains(const TrackingProblem& problem, const ControllerGains& start, const TuneOptions& options);

}  // namespace huygens
