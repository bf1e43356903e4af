"""track(): `huygens track`'s closed loop from Python, equal to the CLI's tracking.csv and summary.json."""
import json
import subprocess

import numpy as np
import pytest

import huygens


@pytest.mark.parametrize("controller", ["linear", "pure_pursuit"])
def test_track_equals_cli_files(default_scenario, huygens_exe, read_csv, tmp_path, controller):
    subprocess.run([str(huygens_exe), "track", str(default_scenario), "-o", str(tmp_path), "--no-plot",
                    "--controller", controller], check=True, capture_output=True)
    header, cli = read_csv(tmp_path / "tracking.csv")
    summary = json.loads((tmp_path / "summary.json").read_text())
    result = huygens.track(default_scenario, controller=controller)
    assert result.status == "ok" and result.controller == controller and result.check["ok"]
    assert list(result.tracking.keys()) == header
    for name in header:
        np.testing.assert_array_equal(result.tracking[name], cli[name], err_msg=name)
    for key in ["rms_lateral_error_m", "max_lateral_error_m", "final_distance_m", "clipped_commands"]:
        assert result.metrics[key] == summary[key], key


def test_track_bad_inputs(default_scenario, tmp_path):
    with pytest.raises(huygens.ScenarioError, match="controller"):
        huygens.track(default_scenario, controller="no_such")
    with pytest.raises(huygens.ScenarioError, match="sample-time"):
        huygens.track(default_scenario, sample_time=-1.0)
