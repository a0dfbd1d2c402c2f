#pragma once
// Synthetic calibration cells with known truth and a fixed seed: robots, a calibration tool with its
// points, teach poses on each robot's side of the tool, wire readings with noise and faults.

#include <random>
#include <string>
#include <vector>

#include "calib/Problem.h"
#include "geometry/Transform.h"

namespace wirecal::testing {

using geometry::Iso3;
using geometry::Vec3;

struct CellSpec {
  unsigned seed = 1;
  std::vector<Iso3> T_ref_robot;    // truth; [0] is the reference (identity). Default: the paper's cell
  Iso3 T_ref_G = Iso3::Identity();  // tool pose in the reference frame (set by default constructor)
  std::vector<Vec3> points_G = {Vec3(0, 0, 170), Vec3(0, 0, 85), Vec3(190, 0, 0)};
  int samples_per_point = 10;
  double wire_noise_mm = 0.2;    // 1 sigma
  double robot_noise_mm = 0.05;  // 1 sigma per axis of the reported TCP
  double wire_offset_mm = 0;     // true c: the sensor reads ||t - p|| - c
  double teach_min_mm = 300, teach_max_mm = 950;
  double cone_half_angle_deg = 55;  // teach directions around the direction to the robot base
  // Faults, by (robot, point index, sample index 0-based).
  struct Fault {
    int robot, point, sample;
  };
  std::vector<Fault> outliers;  // wire reading off by outlier_mm
  double outlier_mm = 25;
  std::vector<Fault> stale;                   // reading repeats the previous sample's (bit-identical)
  std::vector<std::pair<int, int>> coplanar;  // (robot, point index): teach points in one plane
  std::vector<std::string> names;             // robot names; default R1, R2, ...

  CellSpec();  // the paper-like two-robot cell
  static CellSpec threeRobots();
};

struct Cell {
  calib::Problem problem;
  std::vector<Iso3> T_ref_robot;  // truth
  std::vector<Vec3> points_ref;   // truth, reference frame
  Iso3 T_ref_G;
  double wire_offset_mm = 0;
  // Truth of a point in robot r's own frame.
  Vec3 pointInRobot(int robot, int point_index) const;
};

Cell makeCell(const CellSpec& spec);

// The problem as a measurement CSV (interchange contract), for command-line tests.
std::string toCsv(const calib::Problem& problem);

// Translation error (mm) and rotation error (deg) between two transforms.
double translationError(const Iso3& a, const Iso3& b);
double rotationErrorDeg(const Iso3& a, const Iso3& b);

}  // namespace wirecal::testing
