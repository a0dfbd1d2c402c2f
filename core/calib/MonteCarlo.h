#pragma once
// Parametric bootstrap of a calibration: N copies of the measured data, each with the wire lengths
// replaced by the fitted model's prediction plus Gaussian noise of that point's residual scale, are
// solved again; the spread of the re-solved poses is reported beside the linearised figures.

#include <functional>
#include <string>
#include <vector>

#include "calib/Calibration.h"

namespace wirecal::calib {

struct MonteCarloRobot {
  std::string name;
  Vec3 sd_translation_mm = Vec3::Zero();
  Vec3 sd_rotation_deg = Vec3::Zero();
  double sd_tool_mm = 0, r95_tool_mm = 0;      // RMS and 95 % quantile of the error at the tool
  double sd_origin_mm = 0, r95_origin_mm = 0;  // ... at the robot's base origin
};

struct MonteCarloResult {
  bool ok = false;
  bool cancelled = false;
  std::string error;
  int runs = 0;                         // copies solved successfully
  int failures = 0;                     // copies whose solve failed
  std::vector<MonteCarloRobot> robots;  // non-reference robots with a pose
};

// progress(done, total) is called after every copy; returning false cancels (the result then holds
// what was solved so far, cancelled = true). `base` must be a successful result of the same problem.
MonteCarloResult monteCarlo(const Problem& problem, const CalibrationOptions& options,
                            const CalibrationResult& base, int runs, unsigned seed,
                            const std::function<bool(int, int)>& progress = {});

}  // namespace wirecal::calib
