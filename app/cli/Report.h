#pragma once
// The human-readable report of `wirecal-cli solve`.

#include <string>

#include "calib/Calibration.h"
#include "calib/Guidance.h"
#include "calib/MonteCarlo.h"
#include "calib/Problem.h"
#include "calib/TcpCalibration.h"

namespace wirecal::cli {

std::string solveReport(const calib::CalibrationResult& result, const calib::Problem& problem,
                        const std::string& source, const calib::MonteCarloResult* monte_carlo = nullptr);

std::string planReport(const calib::Plan& plan, const calib::GuidanceOptions& options);

std::string tcpReport(const calib::TcpResult& result, const std::vector<calib::FlangePose>& poses);

}  // namespace wirecal::cli
