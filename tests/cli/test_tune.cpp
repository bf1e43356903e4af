// `huygens tune`, `--gains` and `track --paper-figures` end to end, with small budgets (a few seconds):
// tune writes a gains.yaml that track reads back, and a report whose best cost is no worse than the
// start; bad flags and bad gains files exit 2 and write nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "run_huygens.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::RunResult;

constexpr const char* kSmallBudget = " --evaluations 12 --offsets 2 --seed 7";

class TuneTest : public ::testing::Test {
 protected:
  testing::TempDir dir_{"test_tune"};
  RunResult run(const std::string& args) const { return testing::run_huygens(dir_, args); }
  nlohmann::json json(const std::string& path) const { return nlohmann::json::parse(dir_.read(path)); }
};

TEST_F(TuneTest, WritesGainsThatTrackReadsBack) {
  const RunResult tuned =
      run("tune " + example("default.yaml") + " --controller linear" + kSmallBudget + " -o " + dir_.file("tuned"));
  ASSERT_EQ(tuned.exit_code, 0) << tuned.out << tuned.err;
  EXPECT_TRUE(tuned.err.empty()) << tuned.err;  // not a terminal: no progress line
  const nlohmann::json report = json("tuned/tune_report.json");
  EXPECT_EQ(report["status"], "ok");
  EXPECT_EQ(report["controller"], "linear");
  EXPECT_EQ(report["algorithm"], "sbplx");
  EXPECT_LE(report["evaluations"].get<int>(), 12);
  EXPECT_EQ(report["tuning_offsets"]["count"].get<int>(), 3);  // 2 seeded + the scenario's start offset
  EXPECT_LE(report["best_cost"].get<double>(), report["initial_cost"].get<double>());
  for (const char* key : {"k_x", "k_y", "k_phi"}) EXPECT_TRUE(report["best_gains"][key].is_number()) << key;
  EXPECT_TRUE(report["held_out"]["best_gains"]["cost"].is_number());

  // The file holds the linear block only, at full precision: track uses exactly the tuned values.
  const std::string gains = dir_.read("tuned/gains.yaml");
  EXPECT_NE(gains.find("\nlinear:\n"), std::string::npos) << gains;
  EXPECT_EQ(gains.find("bang_bang:"), std::string::npos) << gains;
  const RunResult tracked = run("track " + example("default.yaml") + " --controller linear --no-plot --gains " +
                                dir_.file("tuned/gains.yaml") + " -o " + dir_.file("track"));
  ASSERT_EQ(tracked.exit_code, 0) << tracked.out << tracked.err;
  const nlohmann::json used = json("track/summary.json")["used"]["gains"];
  EXPECT_EQ(used["k_x"].get<double>(), report["best_gains"]["k_x"].get<double>());
  EXPECT_EQ(used["k_y"].get<double>(), report["best_gains"]["k_y"].get<double>());
}

TEST_F(TuneTest, BadFlagsExit2AndWriteNothing) {
  const std::string bad_gains = dir_.write("bad_gains.yaml", "linear: {k_x: 1.5}\nbang_bang: {cx_fractoin: 0.5}\n");
  const struct {
    std::string args, message;
  } cases[] = {
      {"tune " + example("default.yaml") + " --controller linear --evaluations 0", "--evaluations 0 must be >= 1"},
      {"tune " + example("default.yaml") + " --controller foo", "'foo' is not a controller"},
      {"tune " + example("default.yaml") + " --controller linear --time-budget -1", "--time-budget -1 s"},
      {"tune " + example("default.yaml") + " --controller linear --gains " + bad_gains, "bad_gains.yaml:2:"},
      {"track " + example("default.yaml") + " --gains " + bad_gains, "unknown key 'cx_fractoin'"},
      {"compare " + example("default.yaml") + " --gains " + dir_.file("missing.yaml"), "cannot open"},
  };
  for (const auto& c : cases) {
    const RunResult r = run(c.args + " -o " + dir_.file("out"));
    EXPECT_EQ(r.exit_code, 2) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(testing::line_count(r.err), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir_.file("out"))) << c.args;
  }
}

TEST_F(TuneTest, GainsFilesApplyInOrderOverTheScenario) {
  const std::string a = dir_.write("a.yaml", "linear: {k_x: 1.5, k_y: 3}\n");
  const std::string b = dir_.write("b.yaml", "linear: {k_y: 5}\n");
  const RunResult r = run("track " + example("default.yaml") + " --controller linear --no-plot --gains " + a +
                          " --gains " + b + " -o " + dir_.file("track"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json used = json("track/summary.json")["used"]["gains"];
  EXPECT_EQ(used["k_x"].get<double>(), 1.5);
  EXPECT_EQ(used["k_y"].get<double>(), 5.0);
}

TEST_F(TuneTest, TrackWritesThePaperFigures) {
  const RunResult r = run("track " + example("default.yaml") + " --controller bang_bang --no-plot --paper-figures -o " +
                          dir_.file("paper"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(dir_.read("paper/paper_figures.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(dir_.read("paper/paper_figures.svg").rfind("<?xml", 0), 0u);
  EXPECT_FALSE(fs::exists(dir_.file("paper/tracking.png")));
}

}  // namespace
}  // namespace huygens
