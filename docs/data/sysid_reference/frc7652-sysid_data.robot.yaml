# SysId's published feedforward for ../shared/data/real/frc7652-2023-tank/sysid_data.json (as ../shared/data/real/*/README.md reports it;
# the gains only, no data). Used as --reference by scripts/real_logs (docs/real_logs.md). One value for both sides.
robot:
  wheel_radius: 0.0762  # unused: huygens identify takes r from the log's unitsPerRotation
  track_width: 0.60048
  dynamics:
    model: voltage
    kA_left: 0.58646
    kV_left: 2.4467
    kS_left: 0.76856
    kA_right: 0.58646
    kV_right: 2.4467
    kS_right: 0.76856
