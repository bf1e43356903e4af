// SysId's drivetrain pipeline (estimation/sysid_pipeline.hpp, issue 10): it gives back the gains the teams published
// from SysId on the real 2022 logs (skipped when ../shared/data/real is absent) and shows there that later step
// samples want a larger kA; on synthetic TalonFX-like logs (tests/support/sysid_cases.hpp) its bias on a first-order
// plant is small and explained, and on a two-part plant its kA falls far below ours (docs/real_logs.md item 6).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "huygens/estimation/sysid_fit.hpp"
#include "huygens/estimation/sysid_pipeline.hpp"
#include "support/sysid_cases.hpp"

namespace huygens {
namespace {

using testing::synthetic_talonfx_log;
using testing::TwoPartPlant;

std::string real(const std::string& file) { return std::string(HUYGENS_SOURCE_DIR) + "/../shared/data/real/" + file; }

#define REAL_LOG_OR_SKIP(path)        \
  if (!std::filesystem::exists(path)) \
  GTEST_SKIP() << "real SysId logs not found at " << (path) << " (../shared/data/real is not in this checkout)"

struct Published {
  const char* file;
  double kS, kV, kA;  // SysId's GUI, as the teams published them (READMEs of ../shared/data/real)
};

TEST(SysIdPipelineReal, GivesBackTheGainsSysIdPublishedOnThe2022Logs) {
  const Published files[] = {{"frc5409-2022-tank/sysid_data20220224-162846.json", 0.61192, 5.041, 0.31042},
                             {"frc7028-2022-tank/sysid_data20220317-195249.json", 0.70888, 2.4834, 0.29679},
                             {"frc7028-2022-tank/sysid_data20220309-213510.json", 0.70098, 2.8143, 0.37041}};
  for (const Published& f : files) {
    const std::string path = real(f.file);
    REAL_LOG_OR_SKIP(path);
    SysIdLog log;
    ASSERT_TRUE(read_sysid_log(path, &log).ok()) << path;
    const SysIdPipelineResult r = sysid_pipeline(log);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    // Measured: kS within 0.15 %, kV 0.07 %, kA 0.1 % (4 digits); the rest is untraced.
    EXPECT_NEAR(r.kS_V, f.kS, 0.002 * f.kS) << f.file;
    EXPECT_NEAR(r.kV_Vspm, f.kV, 0.001 * f.kV) << f.file;
    EXPECT_NEAR(r.kA_Vs2pm, f.kA, 0.0015 * f.kA) << f.file;
    ASSERT_EQ(r.steps.size(), 4u);
    for (const SysIdPipelineStep& s : r.steps) {  // SysId's cut: 90-160 ms after the 2022 steps
      EXPECT_GE(s.start_after_step_s, 0.085) << f.file << " " << s.test;
      EXPECT_LE(s.start_after_step_s, 0.165) << f.file << " " << s.test;
    }
  }
}

TEST(SysIdPipelineReal, LaterStepSamplesWantALargerKaOn5409) {
  // The mechanism of docs/real_logs.md item 6: the samples right after SysId's cut carry its kA; those 0.25-0.5 s
  // after the step, or a window started 50 ms later, say a kA several times larger.
  const std::string path = real("frc5409-2022-tank/sysid_data20220224-162846.json");
  REAL_LOG_OR_SKIP(path);
  SysIdLog log;
  ASSERT_TRUE(read_sysid_log(path, &log).ok());
  SysIdPipelineOptions early, late, delayed;
  early.window_s = {0.0, 0.25}, late.window_s = {0.25, 0.5}, delayed.delay_s = 0.05;
  const double base = sysid_pipeline(log).kA_Vs2pm;
  const SysIdPipelineResult e = sysid_pipeline(log, early), l = sysid_pipeline(log, late),
                            d = sysid_pipeline(log, delayed);
  ASSERT_TRUE(e.status.ok() && l.status.ok() && d.status.ok());
  EXPECT_NEAR(e.kA_Vs2pm, 0.262, 0.002);  // docs/real_logs.md's table
  EXPECT_NEAR(l.kA_Vs2pm, 1.85, 0.01);
  EXPECT_NEAR(d.kA_Vs2pm, 1.22, 0.01);
  EXPECT_LT(e.kA_Vs2pm, base);
  EXPECT_GT(l.kA_Vs2pm, 4 * base);
  EXPECT_LT(e.dynamic_samples, sysid_pipeline(log).dynamic_samples);
  for (double duration : {1.0, 1.44, 1.66, 2.5}) {  // SysId's step-duration setting barely moves kA: 0.3103-0.3108
    SysIdPipelineOptions o;
    o.step_duration_s = duration;
    EXPECT_NEAR(sysid_pipeline(log, o).kA_Vs2pm, base, 0.0006) << duration;
  }
}

TEST(SysIdPipeline, FirstOrderTalonFxLikePlantBiasIsTheCutSample) {
  // kA 0.30 (tau 0.12 s at kV 2.5). SysId's window starts at the largest central-difference |a| of the held,
  // 100 ms-window speed: a 20 ms update's jump, whose acceleration is not the plant's, with the most leverage of the
  // window. It pulls kA 8 % low (measured 0.276); starting the window one sample (5 ms) later gives 0.298. kS and kV
  // come from the ramps mostly and stay within 3 %.
  TwoPartPlant first;
  const SysIdLog log = synthetic_talonfx_log(first);
  const SysIdPipelineResult r = sysid_pipeline(log);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_NEAR(r.kA_Vs2pm, 0.30 * 0.92, 0.01);  // 0.266-0.286: low by 5-11 %
  EXPECT_NEAR(r.kV_Vspm, 2.5, 0.01 * 2.5);
  EXPECT_NEAR(r.kS_V, 0.70, 0.03 * 0.70);
  SysIdPipelineOptions o;
  o.delay_s = 0.005;
  EXPECT_NEAR(sysid_pipeline(log, o).kA_Vs2pm, 0.30, 0.015 * 0.30);
}

TEST(SysIdPipeline, TwoPartPlantPutsSysIdsKaFarBelowOurs) {
  // 80 % of the final speed with 0.05 s, 20 % with 0.4 s; the same TalonFX-like logging. Measured: SysId's kA 0.204,
  // ours 0.530, against 0.276 and 0.302 on the first-order plant, where both are near the truth 0.30.
  TwoPartPlant two;
  two.tau_fast_s = 0.05, two.tau_slow_s = 0.4, two.fast_share = 0.8;
  SysIdFitOptions o;
  o.cross_validate = false;
  const SysIdLog first_log = synthetic_talonfx_log(TwoPartPlant{}), two_log = synthetic_talonfx_log(two);
  const SysIdFitReport ours_first = identify_sysid(first_log, o), ours_two = identify_sysid(two_log, o);
  ASSERT_TRUE(ours_first.status.ok()) << ours_first.status.message;
  ASSERT_TRUE(ours_two.status.ok()) << ours_two.status.message;
  const SysIdPipelineResult sysid_two = sysid_pipeline(two_log);
  ASSERT_TRUE(sysid_two.status.ok());
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(ours_first.fit.parameters[3 * side].value, 0.30, 0.03 * 0.30);  // our fit is not biased here
    EXPECT_LT(sysid_two.kA_Vs2pm, 0.5 * ours_two.fit.parameters[3 * side].value);
  }
  EXPECT_LT(sysid_two.kA_Vs2pm, 0.75 * 0.30);  // below the first order's too: it sees the fast part only
}

TEST(SysIdPipeline, RejectsBadOptionsAndLogsInOneLine) {
  const SysIdLog log = synthetic_talonfx_log(TwoPartPlant{});
  auto message = [&](const SysIdLog& l, const SysIdPipelineOptions& o) {
    const SysIdPipelineResult r = sysid_pipeline(l, o);
    EXPECT_EQ(r.status.code, StatusCode::kBadInput);
    EXPECT_EQ(r.status.message.find('\n'), std::string::npos);
    return r.status.message;
  };
  SysIdPipelineOptions o;
  o.delay_s = -0.01;
  EXPECT_NE(message(log, o).find("delay -0.01 s must be >= 0"), std::string::npos);
  o = {}, o.window_s = {0.5, 0.25};
  EXPECT_NE(message(log, o).find("window 0.5:0.25 s must have 0 <= start < end"), std::string::npos);
  o = {}, o.step_duration_s = 0.0;
  EXPECT_NE(message(log, o).find("step duration 0 s must be positive"), std::string::npos);
  o = {}, o.window_s = {5.0, 6.0};  // after every step test's end
  EXPECT_NE(message(log, o).find("no step sample in the window"), std::string::npos);
  o = {}, o.delay_s = 5.0;
  EXPECT_NE(message(log, o).find("test 'fast-forward' left: the test ends within the delay"), std::string::npos);
  SysIdLog flat = log;
  std::fill(flat.tests[3].volts_right_V.begin(), flat.tests[3].volts_right_V.end(), 0.0);
  EXPECT_NE(message(flat, {}).find("test 'fast-backward' right: no step"), std::string::npos);
  SysIdLog spin = log;
  spin.angular = true;
  EXPECT_NE(message(spin, {}).find("angular"), std::string::npos);
  SysIdLog still = log;
  std::fill(still.tests[0].speed_left_mps.begin(), still.tests[0].speed_left_mps.end(), 0.0);
  std::fill(still.tests[0].speed_left_mps.begin(), still.tests[0].speed_left_mps.begin() + 2, 1.0);
  EXPECT_NE(message(still, {}).find("test 'slow-forward' left: fewer than 3 samples"), std::string::npos);
}

}  // namespace
}  // namespace huygens
