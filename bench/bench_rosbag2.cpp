// rosbag2 (docs/rosbag2.md, "Performance"): on a 1-minute 100 Hz JointState log (simulate_log, 6001 messages of
// 116 bytes), raw read throughput of sqlite3 and mcap ("", zstd and lz4 chunks of 1000 messages), write
// throughput, the time to read the log as a WheelLog from a bag vs from the same CSV, and identification per
// minute of log with the reading included (CSV vs bag).
//   build/bench/bench_rosbag2 --benchmark_min_time=1
// Counters: rows/s (messages per second) and bytes_per_second (payload bytes per second).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "huygens/estimation/identify.hpp"
#include "huygens/estimation/synthetic_log.hpp"
#include "huygens/rosbag2/joint_state_log.hpp"
#include "rosbag2/rosbag2_testing.hpp"
#include "support/identify_cases.hpp"
#include "support/temp_dir.hpp"

namespace huygens {
namespace {

using rosbag2::msg::JointState;
using testing::McapBuilder;

/// The files every benchmark reads, made once.
struct Files {
  testing::TempDir tmp{"bench_rosbag2"};
  WheelLog log;
  std::string csv, sqlite, mcap_none, mcap_zstd, mcap_lz4;
  std::size_t payload_bytes = 0;

  Files() {
    simulate_log(testing::wheel_robot(), testing::log_options(1), &log);  // 60 s at 100 Hz: 6001 rows
    for (double& t : log.t_s) t = std::round(t * 1e9) / 1e9;
    csv = tmp.write("log.csv", write_csv_string(wheel_log_to_csv(log)));
    sqlite = tmp.file("sqlite");
    rosbag2::write_joint_state_bag(sqlite, log, {});
    testing::McapTopic topic{"/joint_states", JointState::kTypeName, {}};
    JointState js;
    for (std::size_t k = 0; k < log.size(); ++k) {
      rosbag2::joint_state_at(log, k, {}, &js);
      topic.messages.push_back({rosbag2::msg::to_nanoseconds(js.header.stamp), rosbag2::encode_cdr(js)});
      payload_bytes += topic.messages.back().second.size();
    }
    mcap_none = tmp.file("mcap_none"), mcap_zstd = tmp.file("mcap_zstd"), mcap_lz4 = tmp.file("mcap_lz4");
    testing::write_mcap_bag(mcap_none, {topic}, McapBuilder::Compression::kNone, 1000);
    testing::write_mcap_bag(mcap_zstd, {topic}, McapBuilder::Compression::kZstd, 1000);
    testing::write_mcap_bag(mcap_lz4, {topic}, McapBuilder::Compression::kLz4, 1000);
  }
};

const Files& files() {
  static const auto f = std::make_unique<Files>();
  return *f;
}

void count(benchmark::State& state, std::size_t rows, std::size_t bytes) {
  state.counters["rows/s"] =
      benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsIterationInvariantRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
}

void BM_ReadRaw(benchmark::State& state, const std::string Files::*bag) {
  const Files& f = files();
  std::size_t rows = 0;
  for (auto _ : state) {
    rosbag2::BagReader reader;
    reader.open(f.*bag);
    rosbag2::BagMessage m;
    bool has = true;
    rows = 0;
    while (reader.next(&m, &has).ok() && has) ++rows;
    benchmark::DoNotOptimize(m.data.data());
  }
  if (rows != f.log.size()) state.SkipWithError("wrong number of messages");
  count(state, rows, f.payload_bytes);
  double file_bytes = 0;  // the storage file (metadata.yaml aside)
  for (const auto& e : std::filesystem::directory_iterator(f.*bag))
    if (e.path().filename() != "metadata.yaml") file_bytes += static_cast<double>(e.file_size());
  state.counters["file_kB"] = file_bytes / 1000.0;
  state.counters["payload_kB"] = static_cast<double>(f.payload_bytes) / 1000.0;
}
BENCHMARK_CAPTURE(BM_ReadRaw, sqlite3, &Files::sqlite)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRaw, mcap_uncompressed, &Files::mcap_none)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRaw, mcap_zstd, &Files::mcap_zstd)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadRaw, mcap_lz4, &Files::mcap_lz4)->Unit(benchmark::kMillisecond);

void BM_WriteJointStateBag(benchmark::State& state) {
  const Files& f = files();
  const std::string dir = f.tmp.file("written");
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    state.ResumeTiming();
    if (!rosbag2::write_joint_state_bag(dir, f.log, {}).ok()) state.SkipWithError("write failed");
  }
  count(state, f.log.size(), f.payload_bytes);
}
BENCHMARK(BM_WriteJointStateBag)->Unit(benchmark::kMillisecond);

/// The CSV reader's options of these benchmarks: 4096 counts per revolution, no motor constant, at least 2 rows.
WheelLogReadOptions csv_options() {
  WheelLogReadOptions o;
  o.counts_per_rev = 4096.0;
  o.min_rows = 2;
  return o;
}

void BM_ReadWheelLog(benchmark::State& state, const std::string Files::*source) {
  const Files& f = files();
  const bool csv = source == &Files::csv;
  for (auto _ : state) {
    WheelLog log;
    const Status s =
        csv ? read_wheel_log(f.*source, csv_options(), &log) : rosbag2::read_joint_state_log(f.*source, {}, &log);
    if (!s.ok() || log.size() != f.log.size()) state.SkipWithError("read failed");
  }
  count(state, f.log.size(), f.payload_bytes);
}
BENCHMARK_CAPTURE(BM_ReadWheelLog, csv, &Files::csv)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadWheelLog, sqlite3, &Files::sqlite)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReadWheelLog, mcap_zstd, &Files::mcap_zstd)->Unit(benchmark::kMillisecond);

/// Identification of the wheels model per minute of log, reading included.
void BM_IdentifyFrom(benchmark::State& state, const std::string Files::*source) {
  const Files& f = files();
  const IdentifyOptions o = testing::identify_options(testing::wheel_robot());
  for (auto _ : state) {
    WheelLog log;
    if (source == &Files::csv) {
      read_wheel_log(f.*source, csv_options(), &log);
    } else {
      rosbag2::JointStateReadOptions r;
      r.counts_per_rev = 4096.0;
      rosbag2::read_joint_state_log(f.*source, r, &log);
    }
    benchmark::DoNotOptimize(identify(log, o).solver.iterations);
  }
  state.counters["log_min"] = f.log.t_s.back() / 60.0;
}
BENCHMARK_CAPTURE(BM_IdentifyFrom, csv, &Files::csv)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_IdentifyFrom, sqlite3, &Files::sqlite)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace huygens

BENCHMARK_MAIN();
