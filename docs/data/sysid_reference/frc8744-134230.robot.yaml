# SysId's published feedforward for ../shared/data/real/frc8744-2023-tank/sysid_data20231029-134230.json (as ../shared/data/real/*/README.md reports it;
# the gains only, no data). Used as --reference by scripts/real_logs (docs/real_logs.md). One value for both sides.
robot:
  wheel_radius: 0.0762  # unused: huygens identify takes r from the log's unitsPerRotation
  track_width: 0.4699
  dynamics:
    model: voltage
    kA_left: 0.346
    kV_left: 2.2496
    kS_left: 0.11161
    kA_right: 0.346
    kV_right: 2.2496
    kS_right: 0.11161
