"""check(): the planned trajectory passes, one perturbed beyond a limit is flagged at the row perturbed."""
import numpy as np
import pytest

import huygens


@pytest.fixture(scope="module")
def planned(default_scenario):
    return huygens.plan_trajectory(str(default_scenario), dt=0.02)


def test_planned_trajectory_passes(planned):
    report = huygens.check(planned.trajectory, planned.limits)
    assert report["ok"] and report["violations"] == [] and report["violation_count"] == 0
    names = [w["name"] for w in report["worst"]]
    assert {"v", "a", "omega", "alpha", "x consistency", "kappa consistency"} <= set(names)
    assert report == planned.check


def test_speed_beyond_limit_is_flagged(planned):
    traj = {k: v.copy() for k, v in planned.trajectory.items()}
    row = int(np.argmax(traj["v"]))
    traj["v"][row] = planned.limits.v_max_mps * 1.01
    report = huygens.check(traj, planned.limits)
    assert not report["ok"]
    v = next(w for w in report["violations"] if w["name"] == "v")
    assert v["row"] == row and v["worst_abs"] == traj["v"][row] and v["ratio"] > 1.0
    assert any(line for line in report["messages"])


def test_omega_jump_is_flagged_without_kappa_column(planned):
    traj = {k: v.copy() for k, v in planned.trajectory.items() if k != "kappa"}
    row = len(traj["t"]) // 2
    traj["omega"][row] += 0.5 * planned.limits.alpha_max_radps2 * (traj["t"][row + 1] - traj["t"][row]) * 10
    report = huygens.check(traj, planned.limits)
    assert not report["ok"]
    assert "kappa consistency" not in [w["name"] for w in report["worst"]]  # no kappa column: not checked
    assert "domega/dt" in [w["name"] for w in report["violations"]]


def test_bad_trajectory_input():
    limits = huygens.Limits(v_max=1.0, a_max=1.0, omega_max=1.0, alpha_max=1.0)
    with pytest.raises(huygens.BadInputError, match="theta"):
        huygens.check({c: np.zeros(3) for c in ["t", "x", "y", "v", "omega", "a", "alpha"]}, limits)
    with pytest.raises(huygens.BadInputError, match="rows"):
        huygens.check({"t": np.zeros(3), "x": np.zeros(4)}, limits)
