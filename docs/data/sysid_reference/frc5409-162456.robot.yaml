# SysId's published feedforward for ../shared/data/real/frc5409-2022-tank/sysid_data20220224-162456.json (as ../shared/data/real/*/README.md reports it;
# the gains only, no data). Used as --reference by scripts/real_logs (docs/real_logs.md). One value for both sides.
robot:
  wheel_radius: 0.0762  # unused: huygens identify takes r from the log's unitsPerRotation
  track_width: 0.78089
  dynamics:
    model: voltage
    kA_left: 0.11118
    kV_left: 5.4268
    kS_left: 0.67602
    kA_right: 0.11118
    kV_right: 5.4268
    kS_right: 0.67602
