#pragma once
// Pieces shared by the figures of `huygens track` (plot_track.cpp) and `huygens compare`
// (plot_compare.cpp): controller colours, sample columns against time, the path panel to scale.
#include <string>
#include <vector>

#include "figures/plot_blocks.hpp"
#include "run/track_run.hpp"

namespace huygens {

inline constexpr double kMm = 1000.0;         // m -> mm on the error axes
inline constexpr double kDeg = 180.0 / M_PI;  // rad -> deg

/// A quantity of a sample (e.g. [](const TrackingSample& s) { return s.errors.e_y_m; }).
using SampleField = double (*)(const TrackingSample&);

/// The colour of a controller's lines in every figure.
plot::Rgb controller_colour(const std::string& controller);

/// `field` times `scale` against time over the samples.
plot::Series time_series(const std::vector<TrackingSample>& samples, SampleField field, double scale,
                         const plot::Rgb& colour, const std::string& label,
                         plot::LineStyle style = plot::LineStyle::kSolid);

/// The positions of a run: the true pose (`estimate` false) or the odometry estimate.
plot::Series run_path_series(const std::vector<TrackingSample>& samples, bool estimate, const plot::Rgb& colour,
                             const std::string& label, plot::LineStyle style = plot::LineStyle::kSolid);

/// Adds the run's path to a path panel: the true path in the controller's colour, a cross where it diverged.
void add_run_path(plot::Panel& panel, const ControllerRun& run);

/// The path panel to scale: the reference path in grey with its start and end poses (legend below).
plot::Panel reference_path_panel(const TrackSetup& setup, const plot::Cell& cell);

/// A zoom to scale on the first metre or so of the reference path, where the start offset is caught up.
plot::Panel start_zoom_panel(const TrackSetup& setup, const plot::Cell& cell);

/// v or omega of the reference against time (a wide grey line under the robots' lines).
plot::Series reference_velocity_series(const std::vector<TrackingSample>& samples, bool angular);

/// The time axis of the figures: the reference's duration plus the settle time [s].
double run_end_time(const TrackSetup& setup);

/// A finite number with `decimals` fixed decimals (format_fixed: never "-0.00"), or "—" (never settled, never
/// completed).
std::string value_text(int decimals, double x);

}  // namespace huygens
