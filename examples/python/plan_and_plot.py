#!/usr/bin/env python3
"""Plans a scenario with huygens and plots v, omega, a, alpha against time with their limits (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plan_and_plot.py examples/default.yaml OUTDIR

writes OUTDIR/plan_profiles.png (matplotlib's headless Agg backend: no display needed).
"""
import argparse
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import huygens  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", help="scenario YAML (docs/scenario.md)")
    parser.add_argument("out_dir", help="folder for plan_profiles.png (created)")
    parser.add_argument("--dt", type=float, default=0.01, help="row spacing [s]")
    args = parser.parse_args(argv)
    try:
        result = huygens.plan_trajectory(args.scenario, dt=args.dt)
    except huygens.Error as e:
        print(e, file=sys.stderr)
        return 2 if isinstance(e, huygens.BadInputError) else 3
    traj, limits = result.trajectory, result.limits
    panels = [("v", "v [m/s]", limits.v_max_mps), ("omega", "omega [rad/s]", limits.omega_max_radps),
              ("a", "a [m/s^2]", limits.a_max_mps2), ("alpha", "alpha [rad/s^2]", limits.alpha_max_radps2)]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(8, 9))
    for ax, (column, label, limit) in zip(axes, panels):
        ax.plot(traj["t"], traj[column], lw=1.2)
        for bound in (-limit, limit):
            ax.axhline(bound, color="0.5", ls="--", lw=0.8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title(f"{args.scenario}: {result.length_m:.3f} m in {result.duration_s:.3f} s ({result.outcome})")
    out = pathlib.Path(args.out_dir)
    out.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(out / "plan_profiles.png", dpi=100)
    print(f"plan_and_plot: wrote {out / 'plan_profiles.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
