"""examples/python/ run as scripts, headless; their figures exist and are PNG files."""
import os
import subprocess
import sys


def test_plan_and_plot_writes_png(source_dir, default_scenario, tmp_path):
    script = source_dir / "examples" / "python" / "plan_and_plot.py"
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(script), str(default_scenario), str(tmp_path / "out")], env=env,
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    png = tmp_path / "out" / "plan_profiles.png"
    assert png.is_file() and png.stat().st_size > 10_000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_plan_and_plot_bad_scenario_exit_2(source_dir, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("limits: {v_max: 1}\n")
    script = source_dir / "examples" / "python" / "plan_and_plot.py"
    done = subprocess.run([sys.executable, str(script), str(bad), str(tmp_path / "out")], capture_output=True,
                          text=True)
    assert done.returncode == 2 and done.stderr.startswith(str(bad) + ":")
    assert not (tmp_path / "out").exists()
