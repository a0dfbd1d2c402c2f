#pragma once
// Tool centre point calibration (method.md section 6): the end adapter touches one fixed point from
// n >= 4 clearly different flange orientations. With flange poses (R_j, f_j) the tool offset u (flange
// frame) and the fixed point w (base frame) satisfy R_j u + f_j = w, linear in [u; w]:
//   [R_j  -I] [u; w] = -f_j,   solved by least squares over all poses.

#include <string>
#include <vector>

#include "geometry/Transform.h"

namespace wirecal::calib {

using geometry::Mat3;
using geometry::Vec3;

struct FlangePose {
  int pose = 0;
  Mat3 R = Mat3::Identity();  // flange orientation in the base frame
  Vec3 f_mm = Vec3::Zero();   // flange position in the base frame
};

// Fewer flange poses than this do not determine the tool offset and the fixed point.
inline constexpr size_t kMinTcpPoses = 4;

struct TcpOptions {
  double max_rms_mm = 1.0;         // warn when the poses miss a common point by more than this (RMS)
  double min_spread_deg = 20.0;    // warn when no two orientations differ by more than this
  double max_amplification = 6.0;  // warn when pose noise is amplified more than this into the offset
};

struct TcpResult {
  bool ok = false;
  std::string error;
  Vec3 tool_offset_mm = Vec3::Zero();  // u, in the flange frame
  Vec3 fixed_point_mm = Vec3::Zero();  // w, in the base frame
  double rms_mm = 0;                   // RMS of the per-pose residuals
  std::vector<double> residuals_mm;    // |R_j u + f_j - w| per pose, in input order
  double max_angle_deg = 0;            // largest rotation between any two poses
  double amplification = 0;            // sd of u (mm) per mm of noise on each position coordinate
  std::vector<std::string> warnings;
};

TcpResult calibrateTcp(const std::vector<FlangePose>& poses, const TcpOptions& options = {});

}  // namespace wirecal::calib
