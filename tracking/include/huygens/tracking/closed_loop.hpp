#pragma once
// The one closed-loop skeleton that the simulators instantiate (the kinematic loop, simulator.hpp; the
// synchronization controller's wheel loop, wheel_simulator.hpp; the fleet, fleet.hpp). At every sample t_k = k T,
// k = 0..steps (steps = sample_count(duration, T), model/sampling.hpp), in this order:
//   sense(k, t)     what the controllers may know at t_k: encoder readings and odometry, the reference, messages;
//   control(t)      each controller's command from what it sensed;
//   actuate()       the command as the actuators apply it (their limits; clipping is counted);
//   record(k, t)    the sample of t_k;
//   diverged(k, t)  the divergence check: true ends the run after this sample (the loop keeps why);
//   integrate(T)    the plant over [t_k, t_k + T] with the applied command held (not after the last sample).
// The plant is the seam: integrate() is the only place the true state moves, so a realistic plant (wheel servo,
// latency, slip, calibration errors) replaces what a loop does there without touching its controllers, its sensing
// or its records.
namespace huygens {

enum class LoopEnd {
  kCompleted,  ///< every sample ran
  kDiverged,   ///< diverged() stopped the run
};

template <typename Loop>
LoopEnd run_closed_loop(Loop& loop, long long steps, double sample_time_s) {
  for (long long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * sample_time_s;
    loop.sense(k, t);
    loop.control(t);
    loop.actuate();
    loop.record(k, t);
    if (loop.diverged(k, t)) return LoopEnd::kDiverged;
    if (k < steps) loop.integrate(sample_time_s);
  }
  return LoopEnd::kCompleted;
}

/// A Loop made of six callables (for a loop whose state is the locals of one function, as the fleet's).
template <typename Sense, typename Control, typename Actuate, typename Record, typename Diverged, typename Integrate>
struct PhaseLoop {
  Sense sense_phase;
  Control control_phase;
  Actuate actuate_phase;
  Record record_phase;
  Diverged diverged_phase;
  Integrate integrate_phase;

  void sense(long long k, double t) { sense_phase(k, t); }
  void control(double t) { control_phase(t); }
  void actuate() { actuate_phase(); }
  void record(long long k, double t) { record_phase(k, t); }
  bool diverged(long long k, double t) { return diverged_phase(k, t); }
  void integrate(double T) { integrate_phase(T); }
};
template <typename... Phases>
PhaseLoop<Phases...> phase_loop(Phases... phases) {
  return {phases...};
}

}  // namespace huygens
