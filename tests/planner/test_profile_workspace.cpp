// compute_speed_profile with a reused ProfileWorkspace and ProfileResult: the same profile as the one-shot
// call, and no heap allocation once both have grown. Allocations are counted by replacing the global
// operator new of this test binary (test_planner) with one that forwards to malloc and counts while a
// CountAllocations object is alive.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <utility>
#include <vector>

#include "huygens/planner/path_builder.hpp"
#include "huygens/planner/speed_profile.hpp"
#include "support/random_paths.hpp"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_alloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t n) { return counted_alloc(n); }
void* operator new[](std::size_t n) { return counted_alloc(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace huygens {
namespace {

/// Counts the allocations made while it is alive.
class CountAllocations {
 public:
  CountAllocations() {
    g_allocations = 0;
    g_counting = true;
  }
  ~CountAllocations() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

struct Case {
  CompositePath path;
  Limits limits;
  ProfileOptions options;
};

Case built(const PathSpec& spec, const Limits& limits, ProfileOptions options = {}) {
  const BuildPathResult b = build_path(spec, limits);
  EXPECT_TRUE(b.status.ok()) << b.status.message;
  return {b.path, limits, options};
}

std::vector<Case> cases() {
  const Limits paper{0.2, 0.2, M_PI / 4, M_PI / 4};
  PathSpec reference;
  reference.segments = {{SegmentType::kLine, 5.0}, {SegmentType::kArc, 0.0, 1.0, M_PI / 2}, {SegmentType::kLine, 5.0}};
  std::vector<Case> out{built(reference, paper)};
  reference.transitions = TransitionMode::kStop;
  out.push_back(built(reference, paper));
  ProfileOptions moving;
  moving.v_start_mps = 0.1;
  moving.v_end_mps = 0.05;
  out.push_back(built(reference, paper, moving));
  std::mt19937_64 rng(24);
  for (int segments : {10, 100}) {  // all four segment types, turns in place included
    PathSpec spec = testing::random_path_spec_of_size(rng, segments);
    spec.transitions = TransitionMode::kClothoid;
    out.push_back(built(spec, {1.0, 1.0, 1.5, 2.0}));
  }
  return out;
}

void expect_same_profile(const ProfileResult& a, const ProfileResult& b) {
  ASSERT_EQ(a.status.code, b.status.code);
  ASSERT_EQ(a.arcs.size(), b.arcs.size());
  EXPECT_EQ(a.duration_s, b.duration_s);
  for (std::size_t i = 0; i < a.arcs.size(); ++i) {
    EXPECT_EQ(a.arcs[i].constraint, b.arcs[i].constraint) << "arc " << i;
    EXPECT_EQ(a.arcs[i].s0_m, b.arcs[i].s0_m) << "arc " << i;
    EXPECT_EQ(a.arcs[i].t1_s, b.arcs[i].t1_s) << "arc " << i;
    EXPECT_EQ(a.arcs[i].v1_mps, b.arcs[i].v1_mps) << "arc " << i;
  }
}

TEST(ProfileWorkspace, ReusedStorageGivesTheSameProfileWithoutAllocating) {
  for (const Case& c : cases()) {
    const ProfileResult once = compute_speed_profile(c.path, c.limits, c.options);
    ASSERT_TRUE(once.status.ok()) << once.status.message;
    ProfileWorkspace workspace;
    ProfileResult result;
    ASSERT_TRUE(compute_speed_profile(c.path, c.limits, c.options, &workspace, &result).ok());  // grows
    CountAllocations counter;
    for (int call = 0; call < 3; ++call) {
      const Status s = compute_speed_profile(c.path, c.limits, c.options, &workspace, &result);
      ASSERT_TRUE(s.ok()) << s.message;
    }
    EXPECT_EQ(counter.count(), 0) << c.path.pieces().size() << " pieces";
    expect_same_profile(result, once);
  }
}

TEST(ProfileWorkspace, OneWorkspaceServesPathsUpToTheLargestWithoutAllocating) {
  const std::vector<Case> all = cases();
  ProfileWorkspace workspace;
  ProfileResult result;
  for (const Case& c : all) compute_speed_profile(c.path, c.limits, c.options, &workspace, &result);
  CountAllocations counter;
  for (const Case& c : all) {
    ASSERT_TRUE(compute_speed_profile(c.path, c.limits, c.options, &workspace, &result).ok());
  }
  EXPECT_EQ(counter.count(), 0);
}

/// The reference case's profile computed once into a workspace and a result.
class WarmWorkspace : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(run(&workspace).ok()); }
  Status run(ProfileWorkspace* w, const ProfileOptions& options) {
    return compute_speed_profile(c.path, c.limits, options, w, &result);
  }
  Status run(ProfileWorkspace* w) { return run(w, c.options); }

  const Case c = cases().front();
  ProfileWorkspace workspace;
  ProfileResult result;
};

TEST_F(WarmWorkspace, AMovedFromWorkspaceStillWorks) {
  ProfileWorkspace taken = std::move(workspace);
  ASSERT_TRUE(run(&taken).ok());
  ASSERT_TRUE(run(&workspace).ok());
  expect_same_profile(result, compute_speed_profile(c.path, c.limits, c.options));
}

TEST_F(WarmWorkspace, TheCounterCountsTheOneShotCall) {
  // The one-shot call builds a workspace and a result: the counter must see that, or the tests above prove
  // nothing.
  CountAllocations counter;
  const ProfileResult once = compute_speed_profile(c.path, c.limits, c.options);
  EXPECT_TRUE(once.status.ok());
  EXPECT_GT(counter.count(), 0);
}

TEST_F(WarmWorkspace, ErrorsAreReportedAndTheResultIsReset) {
  ProfileOptions bad;
  bad.v_start_mps = -1.0;
  const Status s = run(&workspace, bad);
  EXPECT_EQ(s.code, StatusCode::kBadInput);
  EXPECT_EQ(result.status.message, s.message);
  EXPECT_TRUE(result.arcs.empty());
  EXPECT_EQ(result.duration_s, 0.0);
  // And the next good call succeeds with the same storage.
  ASSERT_TRUE(run(&workspace).ok());
  EXPECT_FALSE(result.arcs.empty());
}

}  // namespace
}  // namespace huygens
