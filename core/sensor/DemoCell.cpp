#include "sensor/DemoCell.h"

#include <modbus/modbus.h>

#include <cerrno>
#include <cmath>
#include <random>

namespace wirecal::sensor {

namespace {

constexpr double kPi = 3.14159265358979323846;

Matrix4 pose(double x, double y, double z, double yaw_deg, double pitch_deg = 0, double roll_deg = 0) {
  const double a = yaw_deg * kPi / 180, b = pitch_deg * kPi / 180, c = roll_deg * kPi / 180;
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
               sc = std::sin(c);
  // R = Rz(a) Ry(b) Rx(c)
  return {{{ca * cb, ca * sb * sc - sa * cc, ca * sb * cc + sa * sc, x},
           {sa * cb, sa * sb * sc + ca * cc, sa * sb * cc - ca * sc, y},
           {-sb, cb * sc, cb * cc, z},
           {0, 0, 0, 1}}};
}

std::array<double, 3> transformPoint(const Matrix4& T, const std::array<double, 3>& p) {
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i)
    out[static_cast<size_t>(i)] = T[static_cast<size_t>(i)][0] * p[0] + T[static_cast<size_t>(i)][1] * p[1] +
                                  T[static_cast<size_t>(i)][2] * p[2] + T[static_cast<size_t>(i)][3];
  return out;
}

// Inverse of a rigid transform applied to a point: R^T (p - t).
std::array<double, 3> applyInverse(const Matrix4& T, const std::array<double, 3>& p) {
  std::array<double, 3> d{p[0] - T[0][3], p[1] - T[1][3], p[2] - T[2][3]};
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i)
    out[static_cast<size_t>(i)] = T[0][static_cast<size_t>(i)] * d[0] + T[1][static_cast<size_t>(i)] * d[1] +
                                  T[2][static_cast<size_t>(i)] * d[2];
  return out;
}

}  // namespace

DemoCell makeDemoCell(uint32_t seed) {
  DemoCell c;
  c.seed = seed;
  c.scene.robots = {SimRobot{"ABB", pose(0, 0, 0, 0)},
                    SimRobot{"KUKA", pose(3166.4, 49.3, -36.6, -176.45, 2.65, 1.1)}};
  c.brands = {"abb", "kuka"};
  c.T_world_G = pose(1595, -125, 100, 8.0);
  c.nominal_G_mm = {{{0, 0, 170}, {0, 0, 85}, {190, 0, 0}}};
  for (const auto& n : c.nominal_G_mm)
    c.scene.points_world_mm.push_back(transformPoint(c.T_world_G, n));
  c.scene.wire_offset_mm = 0;
  c.scene.noise_mm = 0.2;
  return c;
}

std::array<double, 3> DemoCell::teachPose(int robot, int point, int j) const {
  const auto& P = scene.points_world_mm[static_cast<size_t>(point)];
  const Matrix4& T = scene.robots[static_cast<size_t>(robot)].T_world_robot;
  // Toward the robot's base, spread over a cone and a range of distances; always above the table.
  const double bx = T[0][3] - P[0], by = T[1][3] - P[1];
  const double base_yaw = std::atan2(by, bx);
  std::mt19937 rng(seed * 7919u + static_cast<uint32_t>(robot * 1000 + point * 100 + j));
  std::uniform_real_distribution<double> u(0, 1);
  const double yaw = base_yaw + (u(rng) - 0.5) * 1.6;  // +-46 deg
  const double elev = (15 + 60 * u(rng)) * kPi / 180;  // 15-75 deg above the horizontal
  const double dist = 300 + 650 * u(rng);
  const std::array<double, 3> w{P[0] + dist * std::cos(elev) * std::cos(yaw),
                                P[1] + dist * std::cos(elev) * std::sin(yaw), P[2] + dist * std::sin(elev)};
  return applyInverse(T, w);
}

bool writeSimPose(const std::string& host, int port, int unit, int robot, int point,
                  const std::array<double, 3>& tcp, std::string* error) {
  modbus_t* ctx = modbus_new_tcp_pi(host.c_str(), std::to_string(port).c_str());
  if (!ctx) {
    if (error) *error = "cannot create a Modbus client";
    return false;
  }
  modbus_set_slave(ctx, unit);
  modbus_set_response_timeout(ctx, 0, 500000);
  bool ok = false;
  if (modbus_connect(ctx) == 0) {
    std::vector<uint16_t> regs = {static_cast<uint16_t>(point), static_cast<uint16_t>(robot)};
    for (double v : tcp)
      for (uint16_t w : encodeRegisters(v, DataType::Float32, WordOrder::ABCD))
        regs.push_back(w);
    ok = modbus_write_registers(ctx, 10, static_cast<int>(regs.size()), regs.data()) ==
         static_cast<int>(regs.size());
    if (!ok && error) *error = std::string("the simulator refused the pose: ") + modbus_strerror(errno);
    modbus_close(ctx);
  } else if (error) {
    *error =
        "cannot reach the simulator at " + host + ":" + std::to_string(port) + ": " + modbus_strerror(errno);
  }
  modbus_free(ctx);
  return ok;
}

}  // namespace wirecal::sensor
