// fleet.png / .svg of `huygens fleet`: on the left the paths with the robots drawn to scale (footprint 2b x 2b) at
// a few instants joined by the formation's outline; on the right, against time, the coordination errors
// s_i - s_j with their desired d_i - d_j, the distance of each robot to its target, the speeds v_i and the
// estimates theta^_i of the leader's theta.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "figures/plot_blocks.hpp"
#include "huygens/model/format_number.hpp"
#include "run/fleet_run.hpp"

namespace huygens {
namespace {

constexpr int kSnapshots = 6;             // instants at which the robots are drawn
constexpr std::size_t kMaxPoints = 2000;  // per series, after thinning
constexpr int kMaxLegendRobots = 8;       // robots / edges named in a legend

const plot::Rgb kColours[] = {plot::colour::kBlue,   plot::colour::kVermillion, plot::colour::kGreen,
                              plot::colour::kOrange, plot::colour::kPurple,     plot::colour::kSky};

plot::Rgb colour_of(std::size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; }

std::size_t stride(std::size_t n) { return std::max<std::size_t>(1, n / kMaxPoints); }

using Field = double (*)(const FleetSample&);

plot::Series robot_series(const std::vector<FleetSample>& samples, Field fx, Field fy, const plot::Rgb& c,
                          const std::string& label, plot::LineStyle style = plot::LineStyle::kSolid) {
  plot::Series s;
  s.colour = c;
  s.label = label;
  s.style = style;
  const std::size_t k = stride(samples.size());
  for (std::size_t q = 0; q < samples.size(); q += k) {
    s.x.push_back(fx(samples[q]));
    s.y.push_back(fy(samples[q]));
  }
  return s;
}

/// The robot's footprint to scale: a square 2b wide centred on the axle, with a nose.
plot::Series footprint(const Pose2& p, double half_track_m, const plot::Rgb& c) {
  const double h = half_track_m, cs = std::cos(p.theta_rad), sn = std::sin(p.theta_rad);
  const double local[][2] = {{-h, -h}, {h, -h}, {1.5 * h, 0.0}, {h, h}, {-h, h}, {-h, -h}};
  plot::Series s;
  s.colour = c;
  s.width = 1.5;
  for (const auto& q : local) {
    s.x.push_back(p.x_m + cs * q[0] - sn * q[1]);
    s.y.push_back(p.y_m + sn * q[0] + cs * q[1]);
  }
  return s;
}

plot::Panel paths_panel(const FleetOptions& o, const FleetResult& r) {
  plot::Panel p = plot::path_panel({0, 0, 4, 1});
  p.title = "paths (dashed), robots (to scale) and formation";
  const std::size_t n = r.samples.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::string label = i < kMaxLegendRobots ? "robot " + std::to_string(i + 1) : "";
    p.series.push_back(robot_series(
        r.samples[i], [](const FleetSample& s) { return s.x_d_m; }, [](const FleetSample& s) { return s.y_d_m; },
        plot::colour::kGrey, "", plot::LineStyle::kDashed));
    p.series.back().width = 1.0;
    p.series.push_back(robot_series(
        r.samples[i], [](const FleetSample& s) { return s.truth.x_m; },
        [](const FleetSample& s) { return s.truth.y_m; }, colour_of(i), label));
  }
  const std::size_t rows = r.samples.empty() ? 0 : r.samples[0].size();
  for (int k = 0; k < kSnapshots && rows > 0; ++k) {
    const std::size_t q = (rows - 1) * static_cast<std::size_t>(k) / (kSnapshots - 1);
    plot::Series outline;
    outline.colour = plot::colour::kBlack;
    outline.style = plot::LineStyle::kDotted;
    outline.width = 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      p.series.push_back(footprint(r.samples[i][q].truth, o.plant.half_track_m, colour_of(i)));
      outline.x.push_back(r.samples[i][q].truth.x_m);
      outline.y.push_back(r.samples[i][q].truth.y_m);
    }
    if (n > 1) p.series.push_back(outline);
    p.labels.push_back({r.samples[0][q].truth.x_m, r.samples[0][q].truth.y_m,
                        format_fixed(r.samples[0][q].t_s, 0) + " s", plot::colour::kGrey, 6.0, M_PI / 2});
  }
  return p;
}

plot::Panel coordination_panel(const FleetOptions& o, const FleetResult& r, double t_end) {
  plot::Panel p =
      plot::time_panel({0, 1, 1, 1}, "coordination s#di#u − s#dj#u (solid), desired d#di#u − d#dj#u (dashed)",
                       "[units of s]", t_end, false);
  const std::size_t rows = r.edge_s_diff.size(), k = stride(rows);
  for (std::size_t e = 0; e < o.edges.size(); ++e) {
    plot::Series s, d;
    s.colour = d.colour = colour_of(e);
    s.label = e < kMaxLegendRobots ? "s#d" + std::to_string(o.edges[e].first + 1) + "#u − s#d" +
                                         std::to_string(o.edges[e].second + 1) + "#u"
                                   : "";
    d.style = plot::LineStyle::kDashed;
    d.width = 1.0;
    for (std::size_t q = 0; q < rows; q += k) {
      s.x.push_back(r.samples[0][q].t_s);
      s.y.push_back(r.edge_s_diff[q][e]);
      d.x.push_back(r.samples[0][q].t_s);
      d.y.push_back(r.edge_d_diff[q][e]);
    }
    p.series.push_back(s);
    p.series.push_back(d);
  }
  p.legend = plot::LegendPlace::kTopRight;
  return p;
}

plot::Panel robots_panel(const FleetResult& r, int row, const std::string& title, const std::string& y_label, Field f,
                         double t_end, bool bottom) {
  plot::Panel p = plot::time_panel({row, 1, 1, 1}, title, y_label, t_end, bottom);
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    p.series.push_back(robot_series(
        r.samples[i], [](const FleetSample& s) { return s.t_s; }, f, colour_of(i),
        i < kMaxLegendRobots ? "robot " + std::to_string(i + 1) : ""));
  }
  p.legend = plot::LegendPlace::kTopRight;
  return p;
}

}  // namespace

plot::Figure fleet_figure(const std::string& scenario_file, const FleetOptions& o, const FleetResult& r) {
  plot::Figure f;
  f.rows = 4;
  f.cols = 2;
  f.width_px = 1280;  // keeps the PNG near 100 kB
  f.height_px = 800;
  f.title = "huygens fleet: " + plot::literal(std::filesystem::path(scenario_file).filename().string()) + " — " +
            (r.diverged ? "diverged" : "ok") + ", τ = " + format_number(o.channel.delay_s, 6) + " s";
  const double t_end = r.end_time_s > 0.0 ? r.end_time_s : o.duration_s;
  f.panels.push_back(paths_panel(o, r));
  f.panels.push_back(coordination_panel(o, r, t_end));
  f.panels.push_back(robots_panel(
      r, 1, "path-following error |η − η#dd#u(s)|", "[m]",
      [](const FleetSample& s) { return std::hypot(s.e_x_m, s.e_y_m); }, t_end, false));
  f.panels.push_back(robots_panel(
      r, 2, "speed v (solid)", "v [m/s]", [](const FleetSample& s) { return s.v_mps; }, t_end, false));
  f.panels.push_back(robots_panel(
      r, 3, "estimate θ̂ of the leader's θ", "θ̂", [](const FleetSample& s) { return s.theta_hat; }, t_end, true));
  return f;
}

}  // namespace huygens
