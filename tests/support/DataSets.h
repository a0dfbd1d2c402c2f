#pragma once
// The real data sets the tests read, kept in the project's own tree with their provenance notes:
// the paper's measurements (resources/data/mao2023, installed with WireCal as sample data) and the
// RobotCali samples (tests/data/robotcali, a test fixture only). tests/CMakeLists.txt passes the
// two folders to every test executable.

#include <string>

namespace wirecal::testing {

inline std::string paperData(const std::string& file) {
  return std::string(WIRECAL_PAPER_DATA_DIR) + "/" + file;
}

inline std::string robotCaliData(const std::string& file) {
  return std::string(WIRECAL_ROBOTCALI_DATA_DIR) + "/" + file;
}

}  // namespace wirecal::testing
