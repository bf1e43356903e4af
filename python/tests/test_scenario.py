"""load_scenario: files and dicts, and the toolkit's FILE:LINE:COL errors as huygens.ScenarioError."""
import re
import subprocess

import pytest

import huygens


def test_bad_scenario_raises_with_file_line_col(tmp_path, huygens_exe):
    bad = tmp_path / "bad.yaml"
    bad.write_text("limits:\n  v_max: 0.2\n  a_max: -1\n  omega_max: 1\n  alpha_max: 1\npath:\n  - line: {length: 1}\n")
    with pytest.raises(huygens.ScenarioError) as e:
        huygens.load_scenario(bad)
    assert isinstance(e.value, huygens.BadInputError) and isinstance(e.value, ValueError)
    assert e.value.kind == "BadInput"
    assert re.match(re.escape(str(bad)) + r":3:\d+: .*a_max", str(e.value)), str(e.value)
    cli = subprocess.run([str(huygens_exe), "plan", str(bad), "-o", str(tmp_path / "out")], capture_output=True,
                         text=True)
    assert cli.returncode == 2 and cli.stderr.strip() == str(e.value)  # the CLI's one line, word for word
    with pytest.raises(huygens.ScenarioError):  # plan_trajectory of a file goes through the same parser
        huygens.plan_trajectory(str(bad))


def test_missing_file_raises():
    with pytest.raises(huygens.ScenarioError, match="no_such.yaml"):
        huygens.load_scenario("no_such.yaml")


def test_scenario_from_dict_plans_like_the_file():
    spec = {"limits": {"v_max": 0.5, "a_max": 0.5, "omega_max": 1.0, "alpha_max": 1.0},
            "path": [{"line": {"length": 1.0}}, {"arc": {"radius": 1.0, "angle_deg": 90}}]}
    scenario = huygens.load_scenario(spec)
    assert scenario.source == "<dict>" and len(scenario.path.segments) == 2
    result = huygens.plan_trajectory(scenario)
    assert result.outcome == "planned" and result.length_m > 1.0 + 1.5  # the arc is pi/2 m, with transitions
    spec["limits"]["a_max"] = "fast"
    with pytest.raises(huygens.ScenarioError, match="<dict>:"):
        huygens.load_scenario(spec)
