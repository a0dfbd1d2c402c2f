#pragma once
#include <string>
#include <vector>

namespace wirecal::cli {
// `wirecal-cli sensor read ...` (interchange contract); argv starts after "read".
int sensorRead(const std::vector<std::string>& argv);
extern const char* kSensorUsage;
}  // namespace wirecal::cli
