#pragma once
// The `wirecal.result/1` JSON document of a calibration result (interchange contract).

#include <string>

#include "calib/Calibration.h"
#include "calib/Problem.h"

namespace wirecal::session {

// Serialises a result. `problem` supplies robot names and sample counts. Indented JSON, C locale,
// numbers with full double precision.
std::string resultToJson(const calib::CalibrationResult& result, const calib::Problem& problem);

}  // namespace wirecal::session
