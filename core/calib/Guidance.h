#pragma once
// Guidance while teaching (the wizard shows it; `wirecal-cli plan` prints it): for every (robot,
// point) how well the teach layout determines the point, how many more samples a target needs, and
// where the next teach pose helps most; for the session, the predicted pose uncertainty at the point
// of use and what a wider spread of the calibration points would bring.
//
// The next pose is A-optimal: among directions from the point into the reachable shell (a cone
// around the direction from the point to the robot base, at a teach distance in [min, max]), the one
// whose sample most reduces the trace of the point's covariance sigma^2 (sum u u^T)^-1.

#include <optional>
#include <string>
#include <vector>

#include "calib/Calibration.h"
#include "calib/Message.h"

namespace wirecal::calib {

struct GuidanceOptions {
  double target_point_sd_mm = 0.3;                // wanted sqrt(trace) of every point's covariance
  double shell_min_mm = 300, shell_max_mm = 950;  // teach distances from the cable exit
  double cone_half_angle_deg = 60;  // reachable directions around the direction to the robot base
  int max_extra_samples = 200;
};

struct PointGuidance {
  std::string robot;
  int point = 0;
  int samples = 0;      // samples the fit uses now (usable ones when it cannot fit yet)
  bool fitted = false;  // false with fewer than 4 usable samples, or when they do not fit
  Vec3 position_mm = Vec3::Zero();
  // Where position_mm comes from: "fit"; for a point not fitted yet, "robot's other points" (the
  // mean of this robot's fitted points: the exits are a tool's size apart) or, with none,
  // "teach points" (their centroid: the next pose is then only a rough direction).
  std::string position_source = "fit";
  std::string fit_error;       // why the samples it has do not fit (empty when fitted or too few to try)
  Message fit_message;         // the same as a message, for the wizard's words
  double thickness_ratio = 0;  // teach-point thickness / extent (0: all in one plane)
  double condition = 0;        // ratio of the largest to the smallest eigenvalue of sum u u^T
  double sigma_mm = 0;         // residual scale used for predictions (not fitted: the robot's fitted points')
  double predicted_sd_mm = 0;  // now, sqrt(trace(cov)); infinity when not fitted
  int more_samples_needed = 0;          // with guided poses, to reach the target
  bool target_reachable = true;         // false: even max_extra_samples guided poses do not reach it
  Vec3 next_direction = Vec3::UnitZ();  // unit vector from the point toward the next teach pose
  Vec3 next_pose_mm = Vec3::Zero();     // suggested TCP position, mid-shell along next_direction
  double sd_after_next_mm = 0;
};

struct WhatIf {
  double spread_factor = 1;
  double sd_mm = 0;  // at the point of use (or the far robot's base)
};

struct RobotGuidance {
  std::string name;
  bool solved = false;
  double sd_tool_mm = 0;
  double sd_target_mm = 0;  // at the point of use, else at this robot's base origin
  std::string target;       // "point of use" or "base origin"
  std::vector<WhatIf> what_if;
};

struct Plan {
  bool ok = false;
  std::string error;
  std::vector<PointGuidance> points;
  std::vector<RobotGuidance> robots;  // non-reference robots, when the session solves already
  std::vector<std::string> advice;
};

// A-optimal next direction for a point with current information sum u u^T (unit vectors), among
// `candidates` unit directions; returns the index.
size_t bestDirection(const Mat3& information, const std::vector<Vec3>& candidates);

// Unit directions of the reachable cone around `axis` (Fibonacci sampling of the sphere, filtered).
std::vector<Vec3> shellDirections(const Vec3& axis, double half_angle_deg, int count = 400);

Plan plan(const Problem& problem, const CalibrationOptions& options, const GuidanceOptions& guidance = {});

}  // namespace wirecal::calib
