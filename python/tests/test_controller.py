"""Controller.step() driving a kinematic unicycle from Python: it converges to the planned reference, where the
reference's own feed-forward (v, omega) without feedback keeps the start offset."""
import math

import numpy as np
import pytest

import huygens

START_OFFSET = (0.0, 0.05, math.radians(5.0))  # as tracking.start_offset in examples/default.yaml
RMS_LATERAL_BOUND_M = 0.01


def unicycle(pose, v, omega, dt):
    """Exact integration of x' = v cos theta, y' = v sin theta, theta' = omega over dt at constant (v, omega)."""
    x, y, th = pose
    if abs(omega) < 1e-12:
        return x + v * dt * math.cos(th), y + v * dt * math.sin(th), th
    r = v / omega
    th1 = th + omega * dt
    return x + r * (math.sin(th1) - math.sin(th)), y - r * (math.cos(th1) - math.cos(th)), th1


def lateral_error(target, pose):
    """e_y of tracking/reference.hpp: the robot's offset to the left of the target, in the target's frame."""
    dx, dy = pose[0] - target["x"], pose[1] - target["y"]
    return -math.sin(target["theta"]) * dx + math.cos(target["theta"]) * dy


def run_loop(reference, command, dt, settle_s=2.0):
    """The closed loop at sample time dt until settle_s after the reference ends: lateral errors."""
    start = reference.at(0.0)
    c, s = math.cos(start["theta"]), math.sin(start["theta"])
    ox, oy, oth = START_OFFSET
    pose = (start["x"] + c * ox - s * oy, start["y"] + s * ox + c * oy, start["theta"] + oth)
    errors = []
    for k in range(int(round((reference.duration_s + settle_s) / dt)) + 1):
        t = k * dt
        errors.append(lateral_error(reference.at(t), pose))
        v, omega = command(t, pose)
        pose = unicycle(pose, v, omega, dt)
    return np.array(errors)


@pytest.fixture(scope="module")
def setup(default_scenario):
    scenario = huygens.load_scenario(default_scenario)
    plan = huygens.plan_trajectory(scenario, limits=scenario.reference_limits)
    return scenario, plan


@pytest.mark.parametrize("name", huygens.controller_names())
def test_controller_converges_to_reference(setup, name):
    scenario, plan = setup
    dt = scenario.sample_time_s
    controller = huygens.Controller(name, plan, scenario.limits, dt=dt)
    reference = plan.reference()
    errors = run_loop(reference, lambda t, p: controller.step(t, *p), dt)
    rms = float(np.sqrt(np.mean(errors**2)))
    assert rms < RMS_LATERAL_BOUND_M, f"{name}: RMS lateral error {rms} m"
    assert abs(errors[-1]) < 0.002, f"{name}: final lateral error {errors[-1]} m"


def test_feed_forward_alone_misses_the_bound(setup):
    """The bound above discriminates: the reference's (v, omega) without feedback keeps the offset."""
    scenario, plan = setup
    reference = plan.reference()
    errors = run_loop(reference, lambda t, p: (reference.at(t)["v"], reference.at(t)["omega"]), scenario.sample_time_s)
    assert float(np.sqrt(np.mean(errors**2))) > RMS_LATERAL_BOUND_M


def test_gains_and_bad_names(setup):
    scenario, plan = setup
    c = huygens.Controller("linear", plan, scenario.limits, gains={"k_y": 8.0})
    assert c.gains["k_y"] == 8.0 and c.gains["k_x"] == 1.0 and c.name == "linear"
    v, omega = c.step(0.0, 0.0, 0.0, 0.0)
    assert abs(v) <= scenario.limits.v_max_mps and abs(omega) <= scenario.limits.omega_max_radps
    with pytest.raises(huygens.BadInputError, match="no gain 'k_z'"):
        huygens.Controller("linear", plan, scenario.limits, gains={"k_z": 1.0})
    with pytest.raises(huygens.BadInputError, match="not one of"):
        huygens.Controller("synchronization", plan, scenario.limits)
    with pytest.raises(huygens.BadInputError, match="dt"):
        huygens.Controller("linear", plan, scenario.limits, dt=0.0)
