#pragma once
// The input of a calibration: raw wire samples per robot and calibration point, in each robot's own
// base frame. Plain data, no Qt. Built by the session layer (CSV import, wizard, store).

#include <optional>
#include <string>
#include <vector>

#include "geometry/Transform.h"

namespace wirecal::calib {

using geometry::Vec3;

// One teach point j of one robot for one calibration point k.
struct Observation {
  int sample = 0;              // sample number j within (robot, point), 1-based, unique
  Vec3 tcp_mm = Vec3::Zero();  // TCP position t_j in the robot's base frame (mm)
  double wire_length_mm = 0;   // sensor reading L_j (mm)
  bool enabled = true;         // false: left out by the operator (never used by the fit)
  bool validation = false;     // true: held out of the fit, used only by the acceptance check
  std::string raw;             // raw register words (hex) when known; empty otherwise
};

struct PointData {
  int point = 0;  // calibration point number k, 1-based (1, 2 on the tool's Z axis, 3 on its X axis)
  std::vector<Observation> samples;  // ordered by capture (sample number)
};

struct RobotData {
  std::string name;
  std::vector<PointData> points;  // ordered by point number

  const PointData* findPoint(int point) const {
    for (const auto& p : points)
      if (p.point == point) return &p;
    return nullptr;
  }
};

struct Problem {
  std::vector<RobotData> robots;
  int reference = 0;  // index into robots of the reference robot (its frame is the result's frame)

  // Optional nominal positions of the calibration points in the tool frame G (mm), by point number;
  // used only as evidence (mirror resolution with a single robot) and for checks.
  std::vector<std::pair<int, Vec3>> nominal_points_G_mm;
};

}  // namespace wirecal::calib
