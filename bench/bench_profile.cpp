// Google Benchmark: the exact time-optimal speed profile (issue 3, "Benchmarks"). Figures and the command
// that produced them: docs/performance.md, section "Speed profile".
//  * BM_Profile/{0 reference stop, 1 reference clothoid, -100 random 100 segments without turns, the
//    textbook grid's random case}: compute_speed_profile alone, the path built once outside the loop;
//    counter exact_s (and, in stop mode, err_vs_closed_form against (10 + pi/2)/0.2 + 3 = 60.853981634 s).
//  * BM_ReferenceBuildAndProfile/{0,1}: build_path + compute_speed_profile together.
//  * BM_ProfileWorkspace/{0,1,-100}, BM_ReferenceBuildAndProfileWorkspace/{0,1}: the same with the workspace
//    overload (ProfileWorkspace and ProfileResult reused, no allocation in the profile once grown).
//  * BM_RandomProfile/N: random composite paths of N = 10, 100, 1,000 segments; Complexity(oN) fits the
//    cost against N, and counter s_per_segment is the time per segment. The shorter paths are prefixes of
//    the longer ones, so their mix of segment types differs (and cost depends on it: a lane change is four
//    clothoids). BM_RandomProfileSplit/N profiles the same 1,000 segments cut into paths of N segments.
//  * BM_ReferenceSample/{0,1}: sample_trajectory at dt = 0.01 s of the reference case.
//  * BM_LaneChangeBuild/P: build_path of one lane change of offset P % of its 2 m length (85: next to the
//    feasibility edge, 0.854 x length); BM_RandomBuildAndProfile/10: build_path + compute_speed_profile of
//    the 10-segment random path (issue 24's targets: <= 10 us and <= 50 us).
//  * `bench_profile --calls N OPERATION ARG`: N calls of one operation and nothing else, for instruction
//    counts under valgrind --tool=callgrind (docs/performance.md): lane P (as BM_LaneChangeBuild), or
//    build, profile, profile_ws, build_profile, build_profile_ws of profile_case(ARG).
//  * BM_PlanTrajectory/{0,1}: plan_trajectory of the reference case, the whole pipeline as `huygens plan` runs it:
//    build_path, the profile, the rows at dt = 0.01 s and the checker over them.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "huygens/planner/plan_trajectory.hpp"
#include "huygens/planner/trajectory_sampler.hpp"
#include "profile_cases.hpp"

namespace huygens::bench {
namespace {

// The stop-mode profile must reproduce the closed form to this relative error, or the figures are void.
constexpr double kClosedFormRel = 1e-9;

void set_profile_counters(benchmark::State& state, const ProfileCase& c, const ProfileResult& p) {
  state.counters["exact_s"] = p.duration_s;
  state.counters["arcs"] = static_cast<double>(p.arcs.size());
  state.counters["pieces"] = static_cast<double>(c.path.pieces().size());
  state.SetLabel(c.name);
}

bool profile_ok(benchmark::State& state, const ProfileCase& c, const ProfileResult& p) {
  if (!p.status.ok()) {
    state.SkipWithError(p.status.message.c_str());
    return false;
  }
  if (c.name != "ref_stop") return true;
  const double err = (p.duration_s - kReferenceStopExact_s) / kReferenceStopExact_s;
  state.counters["err_vs_closed_form"] = err;
  if (std::abs(err) > kClosedFormRel) {
    state.SkipWithError("stop-mode reference duration differs from the closed form");
    return false;
  }
  return true;
}

// One profile per iteration of profile_case(state.range(0)): of the path built once (or built in the loop
// too, `build`), by the one-shot call (or into a reused workspace and result, `workspace`).
void profile_loop(benchmark::State& state, bool build, bool workspace) {
  const ProfileCase& c = profile_case(static_cast<int>(state.range(0)));
  ProfileWorkspace storage;
  ProfileResult p;
  for (auto _ : state) {
    const BuildPathResult b = build ? build_path(c.spec, c.limits) : BuildPathResult{};
    const CompositePath& path = build ? b.path : c.path;
    if (workspace) {
      compute_speed_profile(path, c.limits, {}, &storage, &p);
    } else {
      p = compute_speed_profile(path, c.limits);
    }
    keep(p.duration_s);
  }
  if (profile_ok(state, c, p)) set_profile_counters(state, c, p);
}

void BM_Profile(benchmark::State& state) { profile_loop(state, false, false); }
BENCHMARK(BM_Profile)->Arg(0)->Arg(1)->Arg(-100)->Unit(benchmark::kMicrosecond);

void BM_ReferenceBuildAndProfile(benchmark::State& state) { profile_loop(state, true, false); }
BENCHMARK(BM_ReferenceBuildAndProfile)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_ProfileWorkspace(benchmark::State& state) { profile_loop(state, false, true); }
BENCHMARK(BM_ProfileWorkspace)->Arg(0)->Arg(1)->Arg(-100)->Unit(benchmark::kMicrosecond);

void BM_ReferenceBuildAndProfileWorkspace(benchmark::State& state) { profile_loop(state, true, true); }
BENCHMARK(BM_ReferenceBuildAndProfileWorkspace)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_RandomProfile(benchmark::State& state) {
  const int segments = static_cast<int>(state.range(0));
  const ProfileCase& c = profile_case(segments);
  ProfileResult p;
  for (auto _ : state) {
    p = compute_speed_profile(c.path, c.limits);
    keep(p.duration_s);
  }
  if (!profile_ok(state, c, p)) return;
  set_profile_counters(state, c, p);
  state.SetComplexityN(segments);
  state.counters["s_per_segment"] =
      benchmark::Counter(segments, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_RandomProfile)->Arg(10)->Arg(100)->Arg(1000)->Complexity(benchmark::oN)->Unit(benchmark::kMicrosecond);

// The 1,000 segments of the largest random case cut into consecutive paths of N segments, all profiled in
// one iteration: the same content at every N, so s_per_segment isolates the effect of path length.
void BM_RandomProfileSplit(benchmark::State& state) {
  const int segments = static_cast<int>(state.range(0)), total = 1000;
  const ProfileCase& whole = profile_case(total);
  std::vector<ProfileCase> chunks;
  for (int first = 0; first < total; first += segments) {
    PathSpec spec = whole.spec;
    spec.segments.assign(whole.spec.segments.begin() + first, whole.spec.segments.begin() + first + segments);
    chunks.push_back(make_case(whole.name + "_split", std::move(spec), whole.limits));
  }
  // Results are kept alive across iterations, as in BM_RandomProfile: a result freed before the next call
  // lets glibc trim the heap, and the next call then pays ~200 page faults (docs/performance.md).
  std::vector<ProfileResult> results(chunks.size());
  for (auto _ : state)
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      results[i] = compute_speed_profile(chunks[i].path, chunks[i].limits);
      keep(results[i].duration_s);
    }
  state.counters["paths"] = static_cast<double>(chunks.size());
  state.counters["s_per_segment"] =
      benchmark::Counter(total, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(chunks.front().name);
}
BENCHMARK(BM_RandomProfileSplit)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

/// One lane change of offset `percent` % of its 2 m length.
PathSpec lane_change_spec(int percent) {
  PathSpec spec;
  const double length_m = 2.0;
  spec.segments = {{SegmentType::kLaneChange, length_m, 0.0, 0.0, 0.01 * percent * length_m}};
  return spec;
}

void BM_LaneChangeBuild(benchmark::State& state) {
  const PathSpec spec = lane_change_spec(static_cast<int>(state.range(0)));
  const Limits limits = reference_limits();
  double end_y = 0.0;
  for (auto _ : state) {
    const BuildPathResult b = build_path(spec, limits);
    end_y = b.path.end_pose().y_m;
    keep(end_y);
  }
  state.counters["end_y_m"] = end_y;
}
BENCHMARK(BM_LaneChangeBuild)->Arg(25)->Arg(85)->Unit(benchmark::kMicrosecond);

void BM_RandomBuildAndProfile(benchmark::State& state) { profile_loop(state, true, false); }
BENCHMARK(BM_RandomBuildAndProfile)->Arg(10)->Unit(benchmark::kMicrosecond);

void BM_ReferenceSample(benchmark::State& state) {
  const ProfileCase& c = profile_case(static_cast<int>(state.range(0)));
  const ProfileResult p = compute_speed_profile(c.path, c.limits);
  const SampleOptions options{0.01};
  Trajectory t;
  for (auto _ : state) {
    t = sample_trajectory(c.path, p, options);
    benchmark::DoNotOptimize(t.samples.data());
  }
  state.counters["rows"] = static_cast<double>(t.samples.size());
  state.SetLabel(c.name);
}
BENCHMARK(BM_ReferenceSample)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The --calls mode (header); returns the process status.
int calls(long n, const char* operation, int arg) {
  const std::string op = operation;
  const bool lane = op == "lane";
  const ProfileCase& c = profile_case(lane ? 1 : arg);
  const PathSpec spec = lane ? lane_change_spec(arg) : c.spec;
  ProfileWorkspace workspace;
  ProfileResult p;
  double sum = 0.0;
  for (long i = 0; i < n; ++i) {
    if (lane || op == "build") {
      sum += build_path(spec, c.limits).path.length();
    } else if (op == "profile" || op == "profile_ws") {
      if (op == "profile") p = compute_speed_profile(c.path, c.limits);
      if (op == "profile_ws") compute_speed_profile(c.path, c.limits, {}, &workspace, &p);
      sum += p.duration_s;
    } else if (op == "build_profile" || op == "build_profile_ws") {
      const BuildPathResult b = build_path(spec, c.limits);
      if (op == "build_profile") p = compute_speed_profile(b.path, c.limits);
      if (op == "build_profile_ws") compute_speed_profile(b.path, c.limits, {}, &workspace, &p);
      sum += p.duration_s;
    } else {
      std::fprintf(stderr, "bench_profile --calls: unknown operation %s\n", operation);
      return 2;
    }
  }
  std::printf("%ld calls of %s %d: sum %.17g\n", n, operation, arg, sum);
  return 0;
}
void BM_PlanTrajectory(benchmark::State& state) {
  const ProfileCase& c = profile_case(static_cast<int>(state.range(0)));
  const PlanRequest request{c.spec, c.limits};
  PlanResult r;
  for (auto _ : state) {
    r = plan_trajectory(request);
    benchmark::DoNotOptimize(r.trajectory.samples.data());
  }
  if (r.outcome != PlanOutcome::kPlanned) {
    state.SkipWithError(r.status.message.c_str());
    return;
  }
  state.counters["rows"] = static_cast<double>(r.trajectory.samples.size());
  if (profile_ok(state, c, r.profile)) set_profile_counters(state, c, r.profile);
}
BENCHMARK(BM_PlanTrajectory)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace huygens::bench

int main(int argc, char** argv) {
  if (argc == 5 && std::strcmp(argv[1], "--calls") == 0) {
    return huygens::bench::calls(std::atol(argv[2]), argv[3], std::atoi(argv[4]));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
