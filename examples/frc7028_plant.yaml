# The worked example of issue 18 (docs/tracking.md, "Which controller for which robot"): FRC 7028's identified
# voltage model (frc7028_robot.yaml: the team's published SysId kS/kV/kA, see there) as the plant of the closed loop,
# with a wheel-radius calibration error, a track-width error and a command latency. Keys: docs/scenario.md.
#   huygens compare examples/frc7028_plant.yaml -o out/frc7028
#   huygens tune examples/frc7028_plant.yaml --controller linear -o out/frc7028_linear
robot:
  wheel_radius: 0.0788    # nominal: what odometry and the controllers use
  track_width: 0.6608
  encoder: {counts_per_rev: 23040}   # 2048 counts per motor turn through the 11.25:1 gearbox
limits:
  v_max: 2.0
  a_max: 2.0
  omega_max: 3.0
  alpha_max: 6.0
start: {x: 0, y: 0, theta: 0}
transitions: clothoid
path:
  - line: {length: 4}
  - arc: {radius: 1.5, angle_deg: 90}
  - lane_change: {offset: 1.0, length: 3}
  - line: {length: 2}
tracking:
  controller: linear
  start_offset: {x: 0, y: 0.05, theta_deg: 5}
  settle_time: 3
  estimator: odometry
  plant:
    model: dynamics
    robot_file: frc7028_robot.yaml       # the robot.yaml that `huygens identify` writes
    servo: {rate: 1000}                  # kp, ki derived from the model (docs/tracking.md)
    radius_error: {left: 0.005, right: 0.005}  # true radius = nominal (1 + error): 0.5 % larger wheels
    track_width_error: 0.01              # true track width = nominal (1 + 0.01): the contacts scrub outward
    latency: 0.04                        # 40 ms from command to drive [s]
