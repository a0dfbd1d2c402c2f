#pragma once
// The human-readable report of `wirecal-cli solve`.

#include <string>

#include "calib/Calibration.h"
#include "calib/Problem.h"

namespace wirecal::cli {

std::string solveReport(const calib::CalibrationResult& result, const calib::Problem& problem,
                        const std::string& source);

}  // namespace wirecal::cli
