// The Python module `huygens` (docs/python.md): scenarios, paths, plan_trajectory, the checker and the kinematic
// controllers of the registry, with the C++ API's names and units. The library never throws: every Status that is
// not ok becomes a Python exception of the hierarchy below, carrying the status kind and the library's one-line
// message. Trajectories come back as dicts of 1-D NumPy arrays keyed by the trajectory.csv columns.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "huygens/model/csv.hpp"
#include "huygens/model/limits.hpp"
#include "huygens/model/status.hpp"
#include "huygens/model/trajectory.hpp"
#include "huygens/model/trajectory_check.hpp"
#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/planned_motion.hpp"
#include "huygens/scenario/scenario.hpp"
#include "huygens/tracking/controller.hpp"
#include "huygens/tracking/controller_registry.hpp"
#include "huygens/tracking/controllers.hpp"
#include "huygens/tracking/reference.hpp"
#include "run/track_run.hpp"  // cli/: huygens track's set-up, run and tracking.csv table

namespace py = pybind11;

namespace huygens {
namespace {

// ---------------------------------------------------------------------------------------------------------------
// Errors: huygens.Error(ValueError) and one subclass per StatusCode; ScenarioError for scenario files.

struct Errors {
  py::object base, violation, bad_input, scenario, no_solution, not_converged, internal;
};
Errors& errors() {
  static Errors* e = new Errors();  // lives as long as the interpreter (never destroyed after it)
  return *e;
}

const char* status_kind(StatusCode code) {
  switch (code) {
    case StatusCode::kOk:
      return "Ok";
    case StatusCode::kViolation:
      return "Violation";
    case StatusCode::kBadInput:
      return "BadInput";
    case StatusCode::kNoSolution:
      return "NoSolution";
    case StatusCode::kNotConverged:
      return "NotConverged";
    case StatusCode::kInternal:
      return "Internal";
  }
  return "Internal";
}

/// Raises the exception of `status` (not ok): an instance of `type` (or the kind's class) with .kind and .message.
[[noreturn]] void raise(const Status& status, const py::object* type = nullptr) {
  const Errors& e = errors();
  const py::object* cls = type;
  if (!cls) {
    switch (status.code) {
      case StatusCode::kViolation:
        cls = &e.violation;
        break;
      case StatusCode::kBadInput:
        cls = &e.bad_input;
        break;
      case StatusCode::kNoSolution:
        cls = &e.no_solution;
        break;
      case StatusCode::kNotConverged:
        cls = &e.not_converged;
        break;
      default:
        cls = &e.internal;
        break;
    }
  }
  py::object instance = (*cls)(status.message);
  instance.attr("kind") = status_kind(status.code);
  instance.attr("message") = status.message;
  PyErr_SetObject(cls->ptr(), instance.ptr());
  throw py::error_already_set();
}

void require(const Status& status) {
  if (!status.ok()) raise(status);
}

py::object make_error(py::module_& m, const char* name, const py::object& base, const char* doc) {
  py::object cls = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc((std::string("huygens.") + name).c_str(), doc, base.ptr(), nullptr));
  if (!cls) throw py::error_already_set();
  cls.attr("kind") = py::none();
  m.attr(name) = cls;
  return cls;
}

// ---------------------------------------------------------------------------------------------------------------
// Arrays: a CsvTable's columns as read-only 1-D views, each keeping the table alive (no copy, no dangling view).

py::dict table_arrays(std::shared_ptr<const CsvTable> table) {
  py::dict out;
  for (std::size_t c = 0; c < table->columns.size(); ++c) {
    const std::vector<double>& column = table->data[c];
    auto* owner = new std::shared_ptr<const CsvTable>(table);
    py::capsule keep(owner, [](void* p) { delete static_cast<std::shared_ptr<const CsvTable>*>(p); });
    py::array_t<double> a({static_cast<py::ssize_t>(column.size())}, {static_cast<py::ssize_t>(sizeof(double))},
                          column.data(), keep);
    a.attr("flags").attr("writeable") = false;
    out[py::str(table->columns[c])] = std::move(a);
  }
  return out;
}

py::dict trajectory_arrays(const Trajectory& trajectory) {
  return table_arrays(std::make_shared<const CsvTable>(trajectory_to_csv(trajectory)));
}

/// A dict (or mapping) of 1-D arrays keyed by column name -> Trajectory, as `huygens check` reads trajectory.csv.
Trajectory trajectory_from_arrays(const py::handle& columns, TrajectoryCsvColumns* present) {
  if (!py::isinstance<py::dict>(columns)) {
    raise(Status::BadInput("check: trajectory must be a dict of 1-D arrays keyed by the trajectory.csv columns"));
  }
  CsvTable table;
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(columns)) {
    const std::string name = py::str(key);
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a || a.ndim() != 1) raise(Status::BadInput("check: column '" + name + "' is not a 1-D numeric array"));
    if (!table.columns.empty() && static_cast<std::size_t>(a.shape(0)) != table.rows()) {
      raise(Status::BadInput("check: column '" + name + "' has " + std::to_string(a.shape(0)) + " rows, not " +
                             std::to_string(table.rows())));
    }
    table.add_column(name, std::vector<double>(a.data(), a.data() + a.shape(0)));
  }
  Trajectory trajectory;
  require(trajectory_from_csv(table, &trajectory, "trajectory", present));
  return trajectory;
}

py::dict report_dict(const CheckReport& report) {
  static const char* kinds[] = {"sampling", "limit", "increment", "consistency"};
  py::list worst, violations;
  for (const QuantityWorst& w : report.worst) {
    py::dict d;
    d["name"] = w.name;
    d["unit"] = w.unit;
    d["kind"] = kinds[static_cast<int>(w.kind)];
    d["worst_abs"] = w.worst_abs;
    d["limit"] = w.limit;
    d["ratio"] = w.ratio;
    d["time_s"] = w.time_s;
    d["row"] = w.row;
    d["violated"] = w.violated;
    worst.append(d);
    if (w.violated) violations.append(d);
  }
  py::dict out;
  out["ok"] = report.ok;
  out["violations"] = violations;
  out["violation_count"] = report.violation_count;
  out["messages"] = report.violations;
  out["worst"] = worst;
  return out;
}

// ---------------------------------------------------------------------------------------------------------------
// Limits, segments, paths, scenarios.

Limits make_limits(double v_max, double a_max, double omega_max, double alpha_max) {
  Limits limits{v_max, a_max, omega_max, alpha_max};
  std::string error;
  if (!limits.IsValid(&error)) raise(Status::BadInput("limits: " + error));
  return limits;
}

TransitionMode transition_mode(const std::string& name) {
  if (name == "clothoid") return TransitionMode::kClothoid;
  if (name == "stop") return TransitionMode::kStop;
  raise(Status::BadInput("transitions '" + name + "' must be 'clothoid' or 'stop'"));
}

const char* transition_name(TransitionMode mode) { return mode == TransitionMode::kStop ? "stop" : "clothoid"; }

ScenarioResult load_scenario_any(const py::object& source) {
  if (py::isinstance<py::dict>(source)) {  // YAML is a superset of JSON: the dict as JSON text, one parser
    const std::string text =
        py::module_::import("json").attr("dumps")(source, py::arg("indent") = 1).cast<std::string>();
    py::gil_scoped_release release;
    return parse_scenario(text, "<dict>");
  }
  const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
  py::gil_scoped_release release;
  return load_scenario_file(path);
}

Scenario load_scenario(const py::object& source) {
  ScenarioResult loaded = load_scenario_any(source);
  if (!loaded.status.ok()) {
    raise(loaded.status, loaded.status.code == StatusCode::kBadInput ? &errors().scenario : nullptr);
  }
  return std::move(loaded.scenario);
}

// ---------------------------------------------------------------------------------------------------------------
// plan_trajectory and its result.

/// A PlanResult shared by the Python result object, its arrays and the references made from it.
struct PyPlan {
  PlanResult plan;
  Limits limits;
  py::dict arrays;  ///< trajectory columns, made once
};

/// What the scenario, or the PathSpec, asks to plan (the route search of a scenario with `goal` and `map`, as
/// `huygens plan` does: cli/run/plan_route.cpp).
PlanRequest request_of(const py::object& what, const std::optional<Limits>& limits, const ProfileOptions& speeds) {
  if (py::isinstance<PathSpec>(what)) {
    if (!limits) raise(Status::BadInput("plan_trajectory: limits are required with a Path"));
    return {what.cast<PathSpec>(), *limits, speeds};
  }
  const Scenario scenario = py::isinstance<Scenario>(what) ? what.cast<Scenario>() : load_scenario(what);
  const Limits used = limits ? *limits : scenario.limits;
  if (!scenario.route) return {scenario.path, used, speeds};
  return {
      RouteSearch{{scenario.route->map, scenario.path.start, scenario.route->goal, scenario.robot.footprint_radius()},
                  scenario.route->planner},
      used, speeds};
}

std::shared_ptr<PyPlan> plan(const py::object& what, const std::optional<Limits>& limits, double dt_s,
                             const std::optional<std::string>& transitions, double v_start_mps, double v_end_mps,
                             bool refine, double refine_time_budget_s) {
  const PlanRequest request = request_of(what, limits, {v_start_mps, v_end_mps});
  PlanOptions options;
  options.dt_s = dt_s;
  if (transitions) options.transitions = transition_mode(*transitions);
  if (refine) {
    RefineOptions r;
    r.time_budget_s = refine_time_budget_s;
    options.refine = r;
  }
  std::string error;
  if (!options.IsValid(&error)) raise(Status::BadInput("plan_trajectory: " + error));
  auto result = std::make_shared<PyPlan>();
  result->limits = request.limits;
  {
    py::gil_scoped_release release;
    result->plan = plan_trajectory(request, options);
  }
  if (!result->plan.has_trajectory()) raise(result->plan.status);
  result->arrays = trajectory_arrays(result->plan.trajectory);
  return result;
}

/// The reference a controller follows: the exact profile along the planned path (planner/planned_motion.hpp).
std::shared_ptr<const MotionReference> reference_of(const PyPlan& p) {
  return std::make_shared<PlannedMotion>(p.plan.built.path, p.plan.profile);
}

py::dict state_dict(const MotionState& m) {
  py::dict d;
  d["t"] = m.t_s;
  d["s"] = m.s_m;
  d["x"] = m.pose.x_m;
  d["y"] = m.pose.y_m;
  d["theta"] = m.pose.theta_rad;
  d["kappa"] = m.kappa_per_m;
  d["v"] = m.v_mps;
  d["a"] = m.a_mps2;
  d["omega"] = m.omega_radps;
  d["alpha"] = m.alpha_radps2;
  return d;
}

// ---------------------------------------------------------------------------------------------------------------
// Controller: a registry row, its gains, a reference and the limits; step() is one TrackingContext call.

class PyController {
 public:
  PyController(const std::string& name, std::shared_ptr<const MotionReference> reference, const Limits& limits,
               const std::optional<py::dict>& gains, double dt_s)
      : reference_(std::move(reference)), limits_(limits), dt_s_(dt_s) {
    const ControllerRow* row = find_controller(name);
    if (!row || row->level != ControllerLevel::kKinematic) {
      raise(Status::BadInput("controller '" + name + "' is not one of " + controller_names_text(false)));
    }
    if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
      raise(Status::BadInput("controller: dt " + format_csv_number(dt_s) + " s must be positive"));
    }
    if (gains) {
      std::vector<GainSlot> slots = row->gains(gains_);
      for (const auto& [key, value] : *gains) {
        const std::string gain = py::str(key);
        auto slot = std::find_if(slots.begin(), slots.end(), [&](const GainSlot& s) { return gain == s.name; });
        if (slot == slots.end()) raise(Status::BadInput("controller '" + name + "': no gain '" + gain + "'"));
        *slot->value = value.cast<double>();
      }
    }
    std::string error;
    if (!row->valid(gains_, &error)) raise(Status::BadInput("controller '" + name + "': " + error));
    law_ = row->make(gains_);
    name_ = name;
  }

  Twist step(double t_s, double x_m, double y_m, double theta_rad, const std::optional<Twist>& previous) {
    const TrackingContext ctx{t_s,    dt_s_, {x_m, y_m, theta_rad}, previous ? *previous : last_, reference_.get(),
                              limits_};
    last_ = law_->step(ctx);
    return last_;
  }

  void reset() {
    law_->reset();
    last_ = {};
  }

  py::dict gains() {
    py::dict d;
    for (const GainSlot& s : find_controller(name_)->gains(gains_)) d[s.name] = *s.value;
    return d;
  }

  const std::string& name() const { return name_; }
  const MotionReference& reference() const { return *reference_; }
  double dt_s() const { return dt_s_; }

 private:
  std::shared_ptr<const MotionReference> reference_;
  Limits limits_;
  double dt_s_;
  ControllerGains gains_;
  std::unique_ptr<KinematicController> law_;
  std::string name_;
  Twist last_;
};

struct PyReference {
  std::shared_ptr<const MotionReference> motion;
};

// ---------------------------------------------------------------------------------------------------------------
// track: `huygens track`'s set-up and run (cli/run/track_run.hpp), its tracking.csv columns as arrays.

struct PyTrack {
  ControllerRun run;
  py::dict arrays;  ///< tracking.csv columns
  py::dict metrics;
};

std::shared_ptr<PyTrack> track(const py::object& scenario_file, const std::string& controller,
                               const std::optional<double>& sample_time_s) {
  const std::string path = py::str(py::module_::import("os").attr("fspath")(scenario_file));
  TrackingFlags flags;
  flags.sample_time_s = sample_time_s;
  auto out = std::make_shared<PyTrack>();
  Status status;
  std::optional<CsvTable> table;
  {
    py::gil_scoped_release release;
    TrackSetup setup;
    status = prepare_tracking("track", path, flags, controller, &setup);
    if (status.ok() && setup.scenario.tracking.controller == kSynchronizationController) {
      status = prepare_synchronization("track", &setup);
    }
    if (status.ok()) {
      out->run = run_controller(setup, setup.scenario.tracking.controller);
      table = tracking_table(out->run.result);
      if (out->run.wheels) add_synchronization_columns(*out->run.wheels, &*table);
    }
  }
  if (!status.ok()) raise(status, status.code == StatusCode::kBadInput ? &errors().scenario : nullptr);
  out->arrays = table_arrays(std::make_shared<const CsvTable>(std::move(*table)));
  const TrackingMetrics& m = out->run.result.metrics;
  py::dict d;  // the keys of summary.json (cli/report/track_summary.cpp)
  d["rms_lateral_error_m"] = m.rms_lateral_m;
  d["max_lateral_error_m"] = m.max_lateral_m;
  d["max_heading_error_rad"] = m.max_heading_rad;
  d["settling_time_s"] = m.settling_time_s;
  d["completion_time_s"] = m.completion_time_s;
  d["final_distance_m"] = m.final_position_error_m;
  d["clipped_commands"] = m.clipped_commands;
  out->metrics = d;
  return out;
}

}  // namespace
}  // namespace huygens

PYBIND11_MODULE(huygens, m) {
  using namespace huygens;
  m.doc() =
      "huygens: time-optimal planning, checking and tracking for differential-drive robots (docs/python.md).\n"
      "SI units throughout: m, s, rad, m/s, m/s^2, rad/s, rad/s^2. Errors raise huygens.Error subclasses.";

  Errors& e = errors();
  e.base = make_error(m, "Error", py::reinterpret_borrow<py::object>(PyExc_ValueError),
                      "A huygens status that is not ok: .kind is the StatusCode name, .message the one-line message.");
  e.bad_input = make_error(m, "BadInputError", e.base, "A bad file, value or option (kind 'BadInput').");
  e.scenario = make_error(m, "ScenarioError", e.bad_input,
                          "A scenario that does not parse or validate: the message is 'FILE:LINE:COL: ...'.");
  e.violation = make_error(m, "ViolationError", e.base, "A check found a violation (kind 'Violation').");
  e.no_solution = make_error(m, "NoSolutionError", e.base, "No route, or an infeasible request (kind 'NoSolution').");
  e.not_converged =
      make_error(m, "NotConvergedError", e.base, "A solver did not converge, or a route was not certified.");
  e.internal = make_error(m, "InternalError", e.base, "A result failed the library's own check of it (a bug).");

  py::class_<Limits>(m, "Limits",
                     "Hard symmetric limits |v| <= v_max, |a| <= a_max, |omega| <= omega_max, "
                     "|alpha| <= alpha_max (the scenario's `limits:` block).")
      .def(py::init(&make_limits), py::arg("v_max"), py::arg("a_max"), py::arg("omega_max"), py::arg("alpha_max"),
           "Limits in m/s, m/s^2, rad/s, rad/s^2; each finite and positive, else BadInputError.")
      .def_readonly("v_max_mps", &Limits::v_max_mps, "linear speed limit [m/s]")
      .def_readonly("a_max_mps2", &Limits::a_max_mps2, "linear acceleration limit [m/s^2]")
      .def_readonly("omega_max_radps", &Limits::omega_max_radps, "angular velocity limit [rad/s]")
      .def_readonly("alpha_max_radps2", &Limits::alpha_max_radps2, "angular acceleration limit [rad/s^2]")
      .def("scaled", &Limits::scaled, py::arg("factor"), "Every limit multiplied by factor.")
      .def("__repr__", [](const Limits& l) {
        return "huygens.Limits(v_max=" + format_csv_number(l.v_max_mps) + ", a_max=" + format_csv_number(l.a_max_mps2) +
               ", omega_max=" + format_csv_number(l.omega_max_radps) +
               ", alpha_max=" + format_csv_number(l.alpha_max_radps2) + ")";
      });

  py::class_<SegmentSpec>(m, "Segment", "One segment of a path, as a scenario's `path:` entry (see line, arc, ...).")
      .def_property_readonly("type", [](const SegmentSpec& s) { return segment_type_name(s.type); })
      .def_readonly("length_m", &SegmentSpec::length_m)
      .def_readonly("radius_m", &SegmentSpec::radius_m)
      .def_readonly("angle_rad", &SegmentSpec::angle_rad)
      .def_readonly("offset_m", &SegmentSpec::offset_m)
      .def("__repr__",
           [](const SegmentSpec& s) { return std::string("huygens.Segment(") + segment_type_name(s.type) + ")"; });
  m.def(
      "line",
      [](double length) {
        return SegmentSpec{SegmentType::kLine, length, 0.0, 0.0, 0.0};
      },
      py::arg("length"), "A straight segment of `length` [m] (scenario key `line`).");
  m.def(
      "arc",
      [](double radius, double angle) {
        return SegmentSpec{SegmentType::kArc, 0.0, radius, angle, 0.0};
      },
      py::arg("radius"), py::arg("angle"),
      "A circular arc of `radius` [m] turning by `angle` [rad], CCW positive (scenario key `arc`).");
  m.def(
      "lane_change",
      [](double length, double offset) {
        return SegmentSpec{SegmentType::kLaneChange, length, 0.0, 0.0, offset};
      },
      py::arg("length"), py::arg("offset"),
      "A lane change: `length` [m] forward along the initial heading, `offset` [m] to the left (scenario key "
      "`lane_change`).");
  m.def(
      "turn",
      [](double angle) {
        return SegmentSpec{SegmentType::kTurn, 0.0, 0.0, angle, 0.0};
      },
      py::arg("angle"), "A turn in place by `angle` [rad], CCW positive (scenario key `turn`).");

  py::class_<PathSpec>(m, "Path", "A composite path: start pose, segments, transitions (a scenario's path).")
      .def(py::init([](std::vector<SegmentSpec> segments, std::tuple<double, double, double> start,
                       const std::string& transitions) {
             PathSpec spec;
             spec.start = {std::get<0>(start), std::get<1>(start), std::get<2>(start)};
             spec.segments = std::move(segments);
             spec.transitions = transition_mode(transitions);
             return spec;
           }),
           py::arg("segments"), py::arg("start") = std::make_tuple(0.0, 0.0, 0.0), py::arg("transitions") = "clothoid",
           "segments: list of huygens.Segment; start: (x [m], y [m], theta [rad]); transitions: 'clothoid' "
           "(transitions sized from the limits) or 'stop' (exact geometry, stops at curvature jumps).")
      .def_readonly("segments", &PathSpec::segments)
      .def_property_readonly(
          "start", [](const PathSpec& p) { return py::make_tuple(p.start.x_m, p.start.y_m, p.start.theta_rad); })
      .def_property_readonly("transitions", [](const PathSpec& p) { return transition_name(p.transitions); });

  py::class_<Scenario>(m, "Scenario", "A loaded scenario (docs/scenario.md): its path or route, limits, tracking.")
      .def_readonly("source", &Scenario::source, "the file it was read from")
      .def_readonly("limits", &Scenario::limits, "the hard limits (`limits:`)")
      .def_readonly("path", &Scenario::path, "start, segments and transitions (no segments for a route scenario)")
      .def_property_readonly(
          "has_route", [](const Scenario& s) { return s.route.has_value(); },
          "True when the scenario searches a route (`goal`, `map`)")
      .def_property_readonly(
          "controller", [](const Scenario& s) { return s.tracking.controller; }, "tracking.controller")
      .def_property_readonly(
          "reference_limits", [](const Scenario& s) { return s.tracking.reference_limits; },
          "the limits the tracking reference is planned under (default half of `limits`)")
      .def_property_readonly(
          "sample_time_s", [](const Scenario& s) { return s.tracking.simulation.sample_time_s; },
          "tracking.sample_time [s]");

  m.def("load_scenario", &load_scenario, py::arg("source"),
        "Reads and validates a scenario: a path (str or os.PathLike) to a YAML file, or a dict in the same schema.\n"
        "Raises huygens.ScenarioError with the toolkit's one-line 'FILE:LINE:COL: message' (for a dict, the\n"
        "line and column of its JSON text, source '<dict>').");

  py::class_<PyReference>(m, "Reference", "The exact time-optimal motion along a planned path, for controllers.")
      .def(
          "at", [](const PyReference& r, double t) { return state_dict(r.motion->at(t)); }, py::arg("t"),
          "State at time t [s] as a dict with the trajectory.csv names (t, s, x, y, theta, kappa, v, a, omega, "
          "alpha);\n"
          "before 0 the start at rest, after duration_s the end at rest.")
      .def_property_readonly(
          "duration_s", [](const PyReference& r) { return r.motion->duration(); }, "when the motion ends [s]");

  py::class_<PyPlan, std::shared_ptr<PyPlan>>(m, "PlanResult", "What plan_trajectory returned.")
      .def_property_readonly(
          "outcome", [](const PyPlan& p) { return plan_outcome_name(p.plan.outcome); },
          "'planned', 'planned_approximate_route' or 'planned_refine_fell_back' (the others raise)")
      .def_property_readonly(
          "duration_s", [](const PyPlan& p) { return p.plan.trajectory.duration(); }, "duration of the trajectory [s]")
      .def_property_readonly(
          "length_m", [](const PyPlan& p) { return p.plan.profile.length_m; }, "length of the planned path [m]")
      .def_property_readonly(
          "message", [](const PyPlan& p) { return p.plan.status.message; }, "the status message (empty for 'planned')")
      .def_property_readonly(
          "refined", [](const PyPlan& p) { return p.plan.refined(); }, "the refinement replaced the planned rows")
      .def_readonly("limits", &PyPlan::limits, "the limits it was planned under")
      .def_property_readonly(
          "trajectory", [](const PyPlan& p) { return py::dict(p.arrays); },
          "dict of read-only 1-D float64 NumPy arrays keyed by the trajectory.csv columns\n"
          "(t, s, x, y, theta, kappa, v, a, omega, alpha), the values `huygens plan` writes. They are views\n"
          "of the result's rows (no copy) and keep them alive: an array outlives the result object.")
      .def_property_readonly(
          "check", [](const PyPlan& p) { return report_dict(p.plan.report); },
          "the checker's report of the trajectory (see huygens.check)")
      .def(
          "reference", [](const PyPlan& p) { return PyReference{reference_of(p)}; },
          "The exact profile along the planned path as a huygens.Reference (the planned, not the refined, motion).");

  m.def("plan_trajectory", &plan, py::arg("what"), py::arg("limits") = py::none(), py::arg("dt") = 0.01,
        py::arg("transitions") = py::none(), py::arg("v_start") = 0.0, py::arg("v_end") = 0.0,
        py::arg("refine") = false, py::arg("refine_time_budget") = 10.0,
        "Plans the time-optimal trajectory (planner/plan_trajectory.hpp), as `huygens plan` does.\n\n"
        "what: a huygens.Path, a huygens.Scenario, or a scenario file path / dict (a route scenario searches\n"
        "  its route); limits: huygens.Limits (default: the scenario's); dt: row spacing [s] (rows also at\n"
        "  every switch of the profile); transitions: 'clothoid' or 'stop' (default: the path's);\n"
        "  v_start, v_end: end speeds [m/s]; refine: the Ipopt minimum-time refinement, within\n"
        "  refine_time_budget [s].\n"
        "Returns a huygens.PlanResult; raises BadInputError, NoSolutionError, NotConvergedError or\n"
        "InternalError when there is no trajectory. The GIL is released while planning.");

  m.def(
      "check",
      [](const py::object& trajectory, const Limits& limits) {
        TrajectoryCsvColumns present;
        const Trajectory t = trajectory_from_arrays(trajectory, &present);
        CheckOptions options;  // as `huygens check` reads a CSV file (row_base 0: rows are array indices)
        options.check_arc_length = present.has_s;
        options.check_curvature = present.has_kappa;
        CheckReport report;
        {
          py::gil_scoped_release release;
          report = check_trajectory(t, limits, options);
        }
        return report_dict(report);
      },
      py::arg("trajectory"), py::arg("limits"),
      "Checks a trajectory against hard limits (model/trajectory_check.hpp), as `huygens check` does.\n\n"
      "trajectory: dict of 1-D arrays keyed by column: t, x, y, theta, v, omega, a, alpha required; s, kappa,\n"
      "  phi_left/phi_right optional (s and kappa enable the arc-length and curvature checks).\n"
      "Returns a dict: ok (bool), violations (list of dicts of the violated quantities: name, unit, kind,\n"
      "worst_abs, limit, ratio, time_s, row), violation_count, messages (one line each), worst (every quantity).");

  py::class_<Twist>(m, "Twist", "A body twist command.")
      .def(py::init([](double v, double omega) {
             return Twist{v, omega};
           }),
           py::arg("v"), py::arg("omega"))
      .def_readonly("v_mps", &Twist::v_mps, "linear speed [m/s]")
      .def_readonly("omega_radps", &Twist::omega_radps, "angular velocity [rad/s]")
      .def("__iter__", [](const Twist& t) { return py::iter(py::make_tuple(t.v_mps, t.omega_radps)); })
      .def("__repr__", [](const Twist& t) {
        return "huygens.Twist(v=" + format_csv_number(t.v_mps) + ", omega=" + format_csv_number(t.omega_radps) + ")";
      });

  m.def(
      "controller_names", [] { return controller_names(ControllerLevel::kKinematic); },
      "The kinematic controllers of the registry (tracking/controller_registry.hpp).");

  py::class_<PyController>(m, "Controller",
                           "A kinematic tracking controller of the registry following a planned reference; step() "
                           "is one sample of the closed loop (what `huygens track` calls every sample time).")
      .def(py::init([](const std::string& name, const py::object& reference, const Limits& limits,
                       const std::optional<py::dict>& gains, double dt) {
             std::shared_ptr<const MotionReference> motion = py::isinstance<PyPlan>(reference)
                                                                 ? reference_of(reference.cast<const PyPlan&>())
                                                                 : reference.cast<const PyReference&>().motion;
             return std::make_unique<PyController>(name, std::move(motion), limits, gains, dt);
           }),
           py::arg("name"), py::arg("reference"), py::arg("limits"), py::arg("gains") = py::none(),
           py::arg("dt") = 0.02,
           "name: one of controller_names(); reference: a huygens.Reference or PlanResult; limits: the actuator\n"
           "limits every command respects; gains: dict of the controller's gains, keys as in the scenario's\n"
           "tracking.gains.NAME block (the others keep their defaults); dt: the sample time [s].")
      .def("step", &PyController::step, py::arg("t"), py::arg("x"), py::arg("y"), py::arg("theta"),
           py::arg("previous") = py::none(),
           "The command (a huygens.Twist: v [m/s], omega [rad/s], unpacks as v, omega) for time t [s] and the\n"
           "pose estimate x [m], y [m], theta [rad] (unwrapped). previous: the twist the drives followed over the\n"
           "last sample (default: the last command returned).")
      .def("reset", &PyController::reset, "Forgets the controller's state and the last command.")
      .def_property_readonly("name", &PyController::name)
      .def_property_readonly("gains", &PyController::gains, "the gains used, by name")
      .def_property_readonly("dt_s", &PyController::dt_s, "the sample time [s]");

  py::class_<PyTrack, std::shared_ptr<PyTrack>>(m, "TrackResult", "What track returned.")
      .def_property_readonly(
          "controller", [](const PyTrack& t) { return t.run.controller; }, "the controller that ran")
      .def_property_readonly(
          "status", [](const PyTrack& t) { return std::string(t.run.status_name()); },
          "'ok', 'diverged', or 'violation' (the true motion fails the checker: a bug)")
      .def_property_readonly(
          "message", [](const PyTrack& t) { return t.run.message(); }, "empty when ok; else where and how")
      .def_property_readonly(
          "tracking", [](const PyTrack& t) { return py::dict(t.arrays); },
          "dict of read-only 1-D float64 arrays keyed by the tracking.csv columns (t, x, y, theta, v, omega, a,\n"
          "alpha: the true motion; x_ref ... omega_ref; e_x, e_y, e_theta; x_est ...; v_cmd, omega_cmd; phi_left,\n"
          "phi_right), the values `huygens track` writes; views that keep the run alive, as for plan_trajectory.")
      .def_property_readonly(
          "metrics", [](const PyTrack& t) { return py::dict(t.metrics); },
          "summary.json's rms_lateral_error_m, max_lateral_error_m, max_heading_error_rad, settling_time_s,\n"
          "completion_time_s (NaN: never), final_distance_m, clipped_commands")
      .def_property_readonly(
          "check", [](const PyTrack& t) { return report_dict(t.run.report); },
          "the checker's report of the true motion against the actuator limits (rows are CSV lines)");

  m.def("track", &track, py::arg("scenario"), py::arg("controller") = "", py::arg("sample_time") = py::none(),
        "Simulates the closed loop of a scenario file as `huygens track SCENARIO` does: the reference planned\n"
        "under tracking.reference_limits, the robot from tracking.start_offset, encoders, odometry and the\n"
        "controller (default: tracking.controller; or a name of controller_names() or 'synchronization') at\n"
        "sample_time [s] (default: tracking.sample_time). Returns a huygens.TrackResult; a bad scenario or option\n"
        "raises ScenarioError. A diverged run is returned (status 'diverged'). The GIL is released while it runs.");
}
