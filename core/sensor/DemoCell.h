#pragma once
// The demo's simulated cell (the paper's layout): robot 1 (ABB) at the world origin, robot 2 (KUKA)
// about 3.17 m along X and turned about 180 deg about Z, the calibration tool on a table near
// (1595, -125, 100) mm with its Z axis up, cable exits at z = 170 and z = 85 mm on the tool's Z axis
// and x = 190 mm on its X axis. Teach poses lie 300-950 mm from the exit on the robot's side.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sensor/SimServer.h"

namespace wirecal::sensor {

struct DemoCell {
  SimScene scene;  // world = robot 1's base frame
  std::vector<std::string> brands;
  Matrix4 T_world_G{};
  std::array<std::array<double, 3>, 3> nominal_G_mm{};
  // The j-th demo teach pose (0-based) of robot r (0-based) for point p (0-based): the TCP in the
  // robot's base frame. Deterministic for a given cell seed.
  std::array<double, 3> teachPose(int robot, int point, int j) const;
  uint32_t seed = 1;
};

DemoCell makeDemoCell(uint32_t seed = 1);

// A Modbus TCP client's write of the simulator's scene registers (active robot and point, 1-based,
// and the TCP in that robot's frame), as the demo's virtual pendant does. False with error if not.
bool writeSimPose(const std::string& host, int port, int unit, int robot_1based, int point_1based,
                  const std::array<double, 3>& tcp_mm, std::string* error);

}  // namespace wirecal::sensor
