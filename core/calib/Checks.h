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

// The same check in three steps, so that its six fits can run side by side: plan (the halves and
// their starts; `out` holds the note when the check cannot be made), the fits, finish.
struct SplitHalfPlan {
  SplitHalf out;
  bool ready = false;              // the halves are set; fit them, then finish
  Message halves;                  // which samples each half holds
  PointData parts[3][2];           // point k + 1, half h
  Vec3 start[3];                   // each point's full fit
  MultilaterationOptions options;  // plain least squares
  PointFitCandidates fits[3][2];   // fitPoint(parts[k][h], options, &start[k])
  void fit(int k, int h) { fits[k][h] = fitPoint(parts[k][h], options, &start[k]); }
};
SplitHalfPlan planSplitHalf(const RobotData& robot, const RobotResult& full,
                            const MultilaterationOptions& options);
SplitHalf finishSplitHalf(const SplitHalfPlan& plan, bool paper_frame);

}  // namespace wirecal::calib
