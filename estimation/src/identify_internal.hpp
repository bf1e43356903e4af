#pragma once
// Internals of identify.cpp shared by its translation units (not installed).
#include <vector>

#include "huygens/estimation/identify.hpp"

namespace huygens::detail {

/// Speeds and accelerations of the angles by a centred local cubic fit over +-half samples (zero-phase; at the
/// ends the window is shifted inside the log). Works on non-uniform timestamps.
void differentiate(const std::vector<double>& t, const std::vector<double>& phi, int half, std::vector<double>* speed,
                   std::vector<double>* accel);

/// differentiate() on each recording of `log` (WheelLog::runs) over rows [0, n): no window crosses a run start.
void differentiate_runs(const WheelLog& log, std::size_t n, bool right, int half, std::vector<double>* speed,
                        std::vector<double>* accel);

/// Physical parameters (parameter_names order) -> dynamics, with the geometry of the options.
RobotDynamics to_dynamics(DynamicsModel model, const std::vector<double>& p, const DiffDriveGeometry& g);

/// Equation-error least squares on rows [0, n_fit) of the log; clamped to the bounds. `b1` is held (unicycle).
RobotDynamics equation_error_fit(const WheelLog& log, std::size_t n_fit, const IdentifyOptions& options, double b1);

/// What the output-error fit returns: physical parameters, their covariance, the segment states, the summary.
struct OutputErrorResult {
  std::vector<double> p;
  std::vector<std::vector<double>> covariance;  ///< physical parameters; b1's row/column zero (held)
  /// The white-residual covariance sigma^2 (J^T J)^-1 (what Ceres gives), kept for comparison (docs/identification.md).
  std::vector<std::vector<double>> covariance_white;
  bool covariance_ok = false;
  double residual_variance = 1.0;  ///< of the weighted residuals
  SolverSummary summary;
};

/// Output-error multiple-shooting fit on rows [0, n_fit) from physical parameters p0 (see identify.hpp).
OutputErrorResult output_error_fit(const WheelLog& log, std::size_t n_fit, const IdentifyOptions& options,
                                   const std::vector<double>& p0, double sigma_rad);

}  // namespace huygens::detail
