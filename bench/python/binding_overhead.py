#!/usr/bin/env python3
"""Time per call of the Python bindings, to set beside the C++ figures of the same work (docs/python.md):

    PYTHONPATH=build/python /usr/bin/python3 bench/python/binding_overhead.py
    build/bench/bench_tracking --benchmark_filter='BM_ControllerStep|BM_ReferenceAt'

The reference is bench_tracking's (2.5 m line, quarter arc r = 0.5 m, 2.5 m line under half the paper's limits),
the estimate 1 cm off the target as there. Prints the best of 5 repeats, in microseconds per call; the empty loop
is the Python loop's own cost. A figure, not a test: nothing here asserts a time.
"""
import math
import timeit

import huygens

LIMITS = huygens.Limits(v_max=0.2, a_max=0.2, omega_max=math.pi / 4, alpha_max=math.pi / 4)
PATH = huygens.Path([huygens.line(2.5), huygens.arc(0.5, math.pi / 2), huygens.line(2.5)])


def best_us(stmt, number, setup_globals):
    return min(timeit.repeat(stmt, number=number, repeat=5, globals=setup_globals)) / number * 1e6


def main():
    plan = huygens.plan_trajectory(PATH, LIMITS.scaled(0.5), dt=0.02)
    reference = plan.reference()
    duration = reference.duration_s
    targets = [reference.at(k * 0.02) for k in range(int(duration / 0.02))]
    estimates = [(s["x"] + 0.01, s["y"] - 0.01, s["theta"]) for s in targets]
    n = len(estimates)
    g = dict(globals(), reference=reference, estimates=estimates, n=n, plan=plan)
    print(f"{'call':44s} {'us/call':>9s}")
    print(f"{'empty loop (for + index)':44s} {best_us('for k in range(n): estimates[k]', 20, g) / n:9.3f}")
    print(f"{'Reference.at(t)':44s} {best_us('for k in range(n): reference.at(k * 0.02)', 20, g) / n:9.3f}")
    for name in huygens.controller_names():
        g["c"] = huygens.Controller(name, plan, LIMITS, dt=0.02)
        stmt = "c.reset()\nfor k in range(n): c.step(k * 0.02, *estimates[k])"
        print(f"{'Controller(' + name + ').step()':44s} {best_us(stmt, 20, g) / n:9.3f}")
    print(f"{'plan_trajectory(Path, dt=0.02) (' + str(len(plan.trajectory['t'])) + ' rows)':44s} "
          f"{best_us('huygens.plan_trajectory(PATH, LIMITS.scaled(0.5), dt=0.02)', 20, g):9.1f}")
    print(f"{'PlanResult.trajectory (10 array views)':44s} {best_us('plan.trajectory', 2000, g):9.3f}")


if __name__ == "__main__":
    main()
