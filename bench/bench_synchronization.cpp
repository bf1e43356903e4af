// Time per control step of the synchronization controller (eqs. (15)-(18)) including both observers (19)-(20);
// target under 1 us. Second case: the step plus the evaluation of the paper's time-law reference and the wheel mapping.
#include <benchmark/benchmark.h>

#include "huygens/planner/planned_motion.hpp"
#include "huygens/tracking/synchronization.hpp"

namespace huygens {
namespace {

void BM_SynchronizationStep(benchmark::State& state) {
  SynchronizationController ctl{SynchronizationOptions{}};
  ctl.reset(0.2, 0.1);
  MotionState m;
  m.kappa_per_m = -0.5;
  m.v_mps = 0.02;
  m.omega_radps = -0.01;
  WheelReference r = wheel_reference(m, DiffDriveGeometry{0.04, 0.29});
  double phi1 = 0.2, phi2 = 0.1;
  for (auto _ : state) {
    const SyncCommand c = ctl.step(r, phi1, phi2);
    phi1 += 1e-9 * c.tau_Nm[0];  // keep the inputs changing
    phi2 += 1e-9 * c.tau_Nm[1];
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_SynchronizationStep);

void BM_SynchronizationStepWithTimeLawReference(benchmark::State& state) {
  const DiffDriveGeometry g{0.04, 0.29};
  PieceDesc arc;
  arc.length_m = 2.0;
  arc.kappa0_per_m = -0.5;
  const TimeLawResult law = make_time_law(CompositePath(Pose2{}, {arc}), {0.0, 0.0, 0.3571 * 0.04, -0.0119 * 0.04});
  SynchronizationController ctl{SynchronizationOptions{}};
  ctl.reset(0.2, 0.1);
  double t = 0.0;
  for (auto _ : state) {
    const WheelReference r = wheel_reference(law.motion->at(t), g);
    benchmark::DoNotOptimize(ctl.step(r, r.phi[0], r.phi[1]));
    t = t > 20.0 ? 0.0 : t + 1e-3;
  }
}
BENCHMARK(BM_SynchronizationStepWithTimeLawReference);

}  // namespace
}  // namespace huygens

BENCHMARK_MAIN();
