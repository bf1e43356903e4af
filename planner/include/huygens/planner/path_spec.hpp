#pragma once
// The requested geometry of a composite path: what a scenario's `path:` list says, before transitions.
// Produced by the scenario parser (cli/) or by library users directly; consumed by build_path().
#include <string>
#include <vector>

#include "huygens/model/pose.hpp"

namespace huygens {

enum class SegmentType { kLine, kArc, kLaneChange, kTurn };

/// Human-readable name of a segment type as written in scenario files ("line", "arc", ...).
const char* segment_type_name(SegmentType type);

/// One requested segment. Only the fields of its type are meaningful.
struct SegmentSpec {
  SegmentType type = SegmentType::kLine;
  double length_m = 0.0;   ///< line: length; lane_change: forward distance along the initial heading
  double radius_m = 0.0;   ///< arc: radius (> 0)
  double angle_rad = 0.0;  ///< arc: heading change (sign = turn direction, CCW positive); turn: in-place rotation
  double offset_m = 0.0;   ///< lane_change: lateral shift, positive to the left
};

/// How curvature jumps (line <-> arc) are handled (docs/design.md "Limits are hard").
enum class TransitionMode {
  kClothoid,  ///< insert clothoid transitions sized from the limits so the robot need not stop (default)
  kStop,      ///< keep the exact requested geometry; the profile stops at each jump
};

struct PathSpec {
  Pose2 start;
  std::vector<SegmentSpec> segments;
  TransitionMode transitions = TransitionMode::kClothoid;
};

}  // namespace huygens
