#pragma once
// Measurement CSV import (interchange contract). All or nothing: on any error no Session is returned.

#include <istream>
#include <string>
#include <variant>

#include "session/Session.h"

namespace wirecal::session {

struct ImportError {
  std::string source;   // file name or "<input>"
  int line = 0;         // 1-based physical line; 0 when the error is about the whole file
  std::string column;   // column name, empty when not about one column
  std::string message;  // what is wrong and what to do

  // "FILE:LINE: column 'x_mm': message" (parts omitted when unknown).
  std::string toString() const;
};

using ImportResult = std::variant<Session, ImportError>;

// Parses a measurement CSV. Checks: required columns present, numbers finite, sample numbers positive
// integers, no duplicate (robot, point, sample), enabled/validation 0 or 1, at least one sample.
ImportResult importMeasurementCsv(std::istream& in, const std::string& source_name);
ImportResult importMeasurementCsvFile(const std::string& path);

}  // namespace wirecal::session
