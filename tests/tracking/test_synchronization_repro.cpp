// Reproduction of the synchronization paper's Fig. 3 and the comparisons of docs/synchronization.md. Prints the
// figures; with HUYGENS_REPRO_DIR set it also writes the CSVs there (docs/data/synchronization_*.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sync_cases.hpp"

namespace huygens {
namespace {

// Rows: every sample of the first 50 ms, then every `every`-th, up to t_max.
void write_csv(const std::string& name, const WheelSimResult& r, int every, double t_max) {
  const char* dir = std::getenv("HUYGENS_REPRO_DIR");
  if (!dir) return;
  FILE* f = std::fopen((std::string(dir) + "/" + name).c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fprintf(f,
               "t,e_left,e_right,epsilon,tau_left,tau_right,omega_err_left,omega_err_right,x,y,theta,x_ref,y_ref,"
               "theta_ref,cross_track,heading_err\n");
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const WheelSimSample& s = r.samples[k];
    if (s.t_s > t_max) break;
    if (k % every != 0 && !(s.t_s < 0.05)) continue;
    std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                 s.t_s, s.e_rad[0], s.e_rad[1], s.eps_rad, s.tau_Nm[0], s.tau_Nm[1],
                 s.omega_hat_radps[0] - s.omega_true_radps[0], s.omega_hat_radps[1] - s.omega_true_radps[1], s.pose.x_m,
                 s.pose.y_m, s.pose.theta_rad, s.ref_pose.x_m, s.ref_pose.y_m, s.ref_pose.theta_rad, s.errors.e_y_m,
                 s.errors.e_theta_rad);
  }
  std::fclose(f);
}

void print(const char* label, const WheelSimResult& r) {
  const WheelSimMetrics& m = r.metrics;
  std::printf(
      "%-34s %s eps0 %.5f peak_tau %.1f e_settle %.3f eps_settle %.3f max|e|>2s %.2e max|eps| %.3e "
      "max|eps|>1s %.2e dw %.2e dw>1s %.2e ct_max %.2e ct_rms %.2e head_max %.2e final(ex %.2e ey %.2e eth %.2e)\n",
      label, r.status.ok() ? "ok" : r.status.message.c_str(), m.eps0_rad, m.peak_torque_Nm, m.e_settle_s,
      m.eps_settle_s, m.max_abs_e_after_2s_rad, m.max_abs_eps_rad, m.max_abs_eps_after_1s_rad,
      m.max_velocity_error_radps, m.max_velocity_error_after_1s_radps, m.max_cross_track_m, m.rms_cross_track_m,
      m.max_heading_rad, m.final_errors.e_x_m, m.final_errors.e_y_m, m.final_errors.e_theta_rad);
}

// Remark 3: c_i are computed from the desired curvature kappa_d(t); the robot's actual curvature is
// kappa_a = (w_2 - w_1) / (R (w_1 + w_2)) from the true wheel speeds. Over t >= t0 and v >= v_min: max |kappa_a -
// kappa_d|, max |c_i(kappa_a) - c_i(kappa_d)| and max |eps_a - eps_d| with eps_a = c(kappa_a) . e.
void print_remark3(const char* label, const WheelSimResult& r, double R, double rw, double t0) {
  double dk = 0.0, dc = 0.0, deps = 0.0, eps = 0.0;
  for (const WheelSimSample& s : r.samples) {
    const double w1 = s.omega_true_radps[0], w2 = s.omega_true_radps[1];
    if (s.t_s < t0 || 0.5 * rw * (w1 + w2) < 0.05) continue;
    const double ka = (w2 - w1) / (R * (w1 + w2)), kd = s.kappa_ref_per_m;
    const double ca[2] = {1.0 / (1.0 - ka * R), -1.0 / (1.0 + ka * R)},
                 cd[2] = {1.0 / (1.0 - kd * R), -1.0 / (1.0 + kd * R)};
    dk = std::fmax(dk, std::abs(ka - kd));
    dc = std::fmax(dc, std::fmax(std::abs(ca[0] - cd[0]), std::abs(ca[1] - cd[1])));
    const double ea = ca[0] * s.e_rad[0] + ca[1] * s.e_rad[1];
    deps = std::fmax(deps, std::abs(ea - s.eps_rad));
    eps = std::fmax(eps, std::abs(s.eps_rad));
  }
  std::printf("remark 3 %-26s max|ka-kd| %.3e 1/m  max|dc| %.3e  max|eps_a-eps_d| %.3e rad (max|eps_d| %.3e)\n", label,
              dk, dc, deps, eps);
}

TEST(SynchronizationRepro, Figure3AndComparisons) {
  const DiffDriveGeometry robot = testing::paper_robot();
  const auto cw = testing::paper_circle(-1.0), ccw = testing::paper_circle(1.0), line = testing::paper_circle(0.0);
  const auto composite = testing::composite_motion();
  const WheelSimOptions sim = testing::paper_sim();

  SynchronizationOptions printed = testing::paper_gains();  // the paper's law (17): the reproduction of Fig. 3
  printed.beta_form = BetaForm::kExtraction;
  const WheelSimResult paper = simulate_synchronization(*cw, robot, printed, sim);
  ASSERT_TRUE(paper.status.ok()) << paper.status.message;
  print("Fig. 3, printed law (17)", paper);
  write_csv("synchronization_fig3.csv", paper, 10, 5.0);
  double e_peak[2] = {0.0, 0.0}, t_peak[2] = {0.0, 0.0};
  for (const WheelSimSample& q : paper.samples)
    for (int i = 0; i < 2; ++i)
      if (std::abs(q.e_rad[i]) > std::abs(e_peak[i])) {
        e_peak[i] = q.e_rad[i];
        t_peak[i] = q.t_s;
      }
  std::printf("printed law: peak e1 %.4f rad at %.4f s, peak e2 %.4f rad at %.4f s\n", e_peak[0], t_peak[0], e_peak[1],
              t_peak[1]);
  for (double t : {0.0, 0.005, 0.01, 0.05, 0.1, 0.3, 1.0, 5.0})
    for (const WheelSimSample& q : paper.samples)
      if (std::abs(q.t_s - t) < 1e-9) {
        std::printf("printed law t %.3f e1 %.4g e2 %.4g eps %.4g tau1 %.4g tau2 %.4g dw %.3g\n", t, q.e_rad[0],
                    q.e_rad[1], q.eps_rad, q.tau_Nm[0], q.tau_Nm[1],
                    std::max(std::abs(q.omega_hat_radps[0] - q.omega_true_radps[0]),
                             std::abs(q.omega_hat_radps[1] - q.omega_true_radps[1])));
      }
  const WheelSimResult fig3 = simulate_synchronization(*cw, robot, testing::paper_gains(), sim);
  ASSERT_TRUE(fig3.status.ok()) << fig3.status.message;
  print("circle cw, beta 500", fig3);
  write_csv("synchronization_fig3_coupling_weighted.csv", fig3, 10, 5.0);
  const WheelSimResult nosync = simulate_synchronization(*cw, robot, testing::paper_gains(0.0), sim);
  print("circle cw, beta 0", nosync);
  write_csv("synchronization_fig3_beta0.csv", nosync, 10, 5.0);

  SynchronizationOptions extraction = testing::paper_gains();
  extraction.beta_form = BetaForm::kExtraction;
  for (const auto* m : {cw.get(), ccw.get(), line.get()}) {
    const char* name = m == cw.get() ? "cw" : m == ccw.get() ? "ccw" : "straight";
    print((std::string("coupling-weighted ") + name).c_str(),
          simulate_synchronization(*m, robot, testing::paper_gains(), sim));
    print((std::string("extraction ") + name).c_str(), simulate_synchronization(*m, robot, extraction, sim));
  }

  WheelSimOptions csim = testing::paper_sim();
  const WheelSimResult comp = simulate_synchronization(*composite, robot, testing::paper_gains(), csim);
  print("composite, beta 500", comp);
  print("composite, beta 0", simulate_synchronization(*composite, robot, testing::paper_gains(0.0), csim));

  // Pose errors that the controller itself causes: no initial wheel error, unmodelled friction (asymmetric).
  WheelSimOptions fr0 = testing::paper_sim(0.0, 0.0);
  fr0.plant = synchronization_wheels();
  for (double beta : {500.0, 0.0}) {
    const std::string b = beta > 0 ? " beta 500" : " beta 0";
    print(("circle, e0=0, friction," + b).c_str(),
          simulate_synchronization(*cw, robot, testing::paper_gains(beta), fr0));
    const WheelSimResult c = simulate_synchronization(*composite, robot, testing::paper_gains(beta), fr0);
    print(("composite, e0=0, friction," + b).c_str(), c);
    print_remark3(("composite friction" + b).c_str(), c, 0.145, 0.04, 0.5);
    write_csv(beta > 0 ? "synchronization_composite_friction.csv" : "synchronization_composite_friction_beta0.csv", c,
              100, 1e9);
  }
  print_remark3("composite e0=(0.2,0.1)", comp, 0.145, 0.04, 0.5);
  print_remark3("circle e0=(0.2,0.1)", fig3, 0.145, 0.04, 0.5);

  // Robustness on the paper's circle.
  for (double scale : {0.9, 1.1})
    print(scale < 1 ? "H model -10%" : "H model +10%",
          simulate_synchronization(*cw, robot, testing::paper_gains(500, scale), sim));
  WheelSimOptions friction = sim;
  friction.plant = synchronization_wheels();
  print("plant friction (unmodelled)", simulate_synchronization(*cw, robot, testing::paper_gains(), friction));
  print("plant friction, beta 0", simulate_synchronization(*cw, robot, testing::paper_gains(0.0), friction));
  for (int counts : {4096, 1024}) {
    WheelSimOptions enc = sim;
    enc.encoder.counts_per_rev = counts;
    print(counts == 4096 ? "encoder 4096" : "encoder 1024",
          simulate_synchronization(*cw, robot, testing::paper_gains(), enc));
  }
}

}  // namespace
}  // namespace huygens
