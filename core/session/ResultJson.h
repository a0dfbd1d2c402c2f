#pragma once
// The `wirecal.result/1` JSON document of a calibration result (interchange contract).

#include <optional>
#include <string>

#include "calib/Calibration.h"
#include "calib/Guidance.h"
#include "calib/MonteCarlo.h"
#include "calib/Problem.h"
#include "calib/TcpCalibration.h"

namespace wirecal::session {

// Serialises a result. `problem` supplies robot names and sample counts. Indented JSON, C locale,
// numbers with full double precision.
// monte_carlo, when given, adds a "monte_carlo" object beside the linearised figures.
std::string resultToJson(const calib::CalibrationResult& result, const calib::Problem& problem,
                         const calib::MonteCarloResult* monte_carlo = nullptr);

// The `plan --json` document (schema wirecal.plan/1).
std::string planToJson(const calib::Plan& plan, const calib::GuidanceOptions& options);

// The `tcp --json` document: tool_offset_mm, fixed_point_mm, rms_mm, residuals_mm, warnings.
std::string tcpResultToJson(const calib::TcpResult& result, const std::vector<calib::FlangePose>& poses);

// The options that produced a result, as stored beside it (compact JSON, C locale, full precision):
// frame method, offset estimation, split-half, point of use, validation gate, per-point fit settings.
std::string optionsToJson(const calib::CalibrationOptions& options);
// Reads them back; keys that are absent keep their defaults (older records). std::nullopt with
// `error` when the text is not a JSON object or a value has the wrong type.
std::optional<calib::CalibrationOptions> optionsFromJson(const std::string& json, std::string* error);

}  // namespace wirecal::session
