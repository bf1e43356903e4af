"""plan_trajectory and check release the GIL (docs/python.md, Threads): concurrent calls from Python threads give
the same results as the same calls made one after the other."""
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import huygens


def test_concurrent_plans_equal_serial_ones(default_scenario):
    scenario = huygens.load_scenario(default_scenario)
    dts = [0.01, 0.02, 0.03, 0.05, 0.07, 0.11, 0.013, 0.017]

    def run(dt):
        result = huygens.plan_trajectory(scenario, dt=dt)
        return result.trajectory, huygens.check(result.trajectory, result.limits)

    serial = [run(dt) for dt in dts]
    with ThreadPoolExecutor(max_workers=4) as pool:
        concurrent = list(pool.map(run, dts * 2))
    for k, (trajectory, report) in enumerate(concurrent):
        expected_trajectory, expected_report = serial[k % len(dts)]
        assert report["ok"] and report == expected_report
        for name, column in expected_trajectory.items():
            np.testing.assert_array_equal(trajectory[name], column)
