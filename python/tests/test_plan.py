"""plan_trajectory from Python against `huygens plan` on the same scenario, paths built from segments, and the
ownership of the trajectory arrays."""
import gc
import math
import subprocess

import numpy as np
import pytest

import huygens

COLUMNS = ["t", "s", "x", "y", "theta", "kappa", "v", "a", "omega", "alpha"]


def test_default_scenario_equals_cli_files(default_scenario, huygens_exe, read_csv, tmp_path):
    subprocess.run([str(huygens_exe), "plan", str(default_scenario), "-o", str(tmp_path), "--no-plot"], check=True,
                   capture_output=True)
    header, cli = read_csv(tmp_path / "trajectory.csv")
    result = huygens.plan_trajectory(str(default_scenario))
    assert result.outcome == "planned"
    assert list(result.trajectory.keys()) == header == COLUMNS
    for name in header:
        # The CLI writes the shortest decimal that reads back bit for bit (model/csv.hpp): equal to the last digit.
        np.testing.assert_array_equal(result.trajectory[name], cli[name], err_msg=name)
    assert result.duration_s == cli["t"][-1]
    assert result.check["ok"] and not result.check["violations"]


def test_scenario_object_and_overrides(default_scenario):
    scenario = huygens.load_scenario(default_scenario)
    assert scenario.limits.v_max_mps == 0.2 and scenario.limits.omega_max_radps == pytest.approx(math.pi / 4)
    assert [s.type for s in scenario.path.segments][:3] == ["line", "arc", "lane_change"]
    assert scenario.path.segments[1].angle_rad == pytest.approx(math.pi / 2)
    fast = huygens.plan_trajectory(scenario, limits=scenario.limits.scaled(2.0), dt=0.05)
    slow = huygens.plan_trajectory(scenario, dt=0.05)
    assert fast.duration_s < slow.duration_s
    assert np.max(np.abs(fast.trajectory["v"])) > 0.2  # the overriding limits were used, and respected
    assert fast.check["ok"]


def test_path_from_segments_within_limits():
    limits = huygens.Limits(v_max=1.0, a_max=0.5, omega_max=1.0, alpha_max=2.0)
    path = huygens.Path([huygens.line(3.0), huygens.arc(1.0, math.pi / 2), huygens.lane_change(2.0, 0.4),
                         huygens.turn(-math.pi / 2), huygens.line(1.0)], start=(1.0, 2.0, 0.0))
    result = huygens.plan_trajectory(path, limits, dt=0.02)
    traj = result.trajectory
    assert result.outcome == "planned"
    assert (traj["x"][0], traj["y"][0]) == (1.0, 2.0)
    assert traj["v"][0] == 0.0 and traj["v"][-1] == 0.0
    assert np.all(np.diff(traj["t"]) > 0)
    assert np.max(np.abs(traj["v"])) <= 1.0 * (1 + 1e-9)
    assert np.max(np.abs(traj["omega"])) <= 1.0 * (1 + 1e-9)
    assert traj["s"][-1] == pytest.approx(result.length_m, rel=1e-12)
    stop = huygens.plan_trajectory(path, limits, dt=0.02, transitions="stop")
    assert stop.duration_s > result.duration_s  # stopping at every curvature jump takes longer


def test_bad_inputs_raise_documented_errors():
    limits = huygens.Limits(v_max=1.0, a_max=1.0, omega_max=1.0, alpha_max=1.0)
    with pytest.raises(huygens.BadInputError) as e:
        huygens.Limits(v_max=-1.0, a_max=1.0, omega_max=1.0, alpha_max=1.0)
    assert e.value.kind == "BadInput" and "v_max" in str(e.value)
    with pytest.raises(huygens.BadInputError, match="segment"):
        huygens.plan_trajectory(huygens.Path([huygens.line(-1.0)]), limits)
    with pytest.raises(huygens.BadInputError, match="dt"):
        huygens.plan_trajectory(huygens.Path([huygens.line(1.0)]), limits, dt=0.0)
    with pytest.raises(huygens.BadInputError, match="transitions"):
        huygens.plan_trajectory(huygens.Path([huygens.line(1.0)]), limits, transitions="smooth")
    assert issubclass(huygens.Error, ValueError) and issubclass(huygens.NoSolutionError, huygens.Error)


def test_arrays_outlive_the_result(default_scenario):
    result = huygens.plan_trajectory(str(default_scenario), dt=0.05)
    x = result.trajectory["x"]
    expected = np.array(x, copy=True)
    assert not x.flags.owndata and not x.flags.writeable  # a view of the result's rows, no copy
    del result
    gc.collect()
    junk = [np.full(len(expected), 7.0) for _ in range(50)]  # reuse freed memory, if the view were dangling
    np.testing.assert_array_equal(x, expected)
    assert len(junk) == 50
