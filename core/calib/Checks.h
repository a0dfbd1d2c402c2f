#pragma once
// Checks that need no ground truth (method.md section 5).

#include <vector>

#include "calib/Calibration.h"

namespace wirecal::calib {

// |p_k - p_l| in every robot's own frame, for every pair of points measured by more than one robot
// (or by the single robot).
std::vector<InterPointDistance> interPointDistances(const std::vector<RobotResult>& robots);

// T_ref_robot * p_k(robot) - p_k(ref) for every non-reference robot with a pose.
std::vector<MappedResidual> mappedResiduals(const std::vector<RobotResult>& robots, int reference);

// Split-half repeatability of one robot's tool frame: each point's usable samples are split in
// capture order into a first and a second half, each half fitted alone (mirror candidates resolved
// by the full-data position), and the two tool frames compared.
SplitHalf splitHalf(const RobotData& robot, const RobotResult& full, const MultilaterationOptions& options,
                    bool paper_frame);

}  // namespace wirecal::calib
