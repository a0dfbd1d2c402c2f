#pragma once
// The sensor simulator: a Modbus TCP or RTU server (libmodbus) serving a wire length, fixed or from a
// simulated cell, with fault injection. Used by wirecal-sensor-sim, the demo, tests and the benchmark.
//
// Register map (defaults of interchange.md):
//   holding 0-1   length in mm, float32 ABCD            input 0-1   length as u32 counts of 0.01 mm, ABCD
// Scene registers (holding, writable by a client such as the demo's virtual pendant):
//   holding 10    active calibration point, 1-based (0 = none)
//   holding 11    active robot, 1-based
//   holding 12-17 TCP x, y, z in mm in that robot's base frame, float32 ABCD each
// The served length is |T_world_robot * tcp - point_world| - wire_offset + noise, recomputed at every read.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "sensor/SensorConfig.h"
#include "sensor/WireSensor.h"

namespace wirecal::sensor {

using Matrix4 = std::array<std::array<double, 4>, 4>;

struct SimRobot {
  std::string name;
  Matrix4 T_world_robot{};  // row-major, mm
};

// A simulated cell: robots and calibration points (cable exits) in one world frame.
struct SimScene {
  std::vector<SimRobot> robots;
  std::vector<std::array<double, 3>> points_world_mm;
  double wire_offset_mm = 0;  // length = distance - offset (the method's constant c)
  double noise_mm = -1;       // when >= 0, overrides the server's noise
  // Wire length for robot r (0-based) at tcp (robot frame) to point p (0-based); NaN if out of range.
  double length(int robot, int point, const std::array<double, 3>& tcp_mm) const;
};

// JSON (schema wirecal.scene/1): {"schema", "robots": [{"name", "T_world_robot": 4x4}],
// "points_world_mm": [[x,y,z], ...], "wire_offset_mm", "noise_mm"}.
std::optional<SimScene> sceneFromJson(const std::string& json, std::string* error);
std::string sceneToJson(const SimScene& scene);

// Faults the simulator injects. Each has a rate (probability per request) and/or a time window.
enum class SimFaultKind { Timeout, Crc, Stale, Disconnect, WrongSlave, Exception };
std::optional<SimFaultKind> simFaultFromString(const std::string& s);
const char* simFaultName(SimFaultKind k);

struct SimFault {
  SimFaultKind kind = SimFaultKind::Timeout;
  double rate = 0;   // probability per read request (0-1)
  double at_s = -1;  // start of a window, seconds after the server started (-1: no window)
  double for_s = 0;  // window length in seconds (0 with at_s >= 0: until the end)
};
// "timeout", "timeout:rate=0.2", "disconnect:at=2:for=3", "stale:at=1". nullopt with error if bad.
std::optional<SimFault> parseSimFault(const std::string& spec, std::string* error);

struct SimOptions {
  Transport transport = Transport::Tcp;
  std::string host = "127.0.0.1";
  int port = 1502;     // 0: any free port (see SimServer::port())
  std::string device;  // RTU: serial or pseudo-terminal device
  int baud = 9600;
  char parity = 'N';
  int data_bits = 8;
  int stop_bits = 1;
  int unit = 1;
  double length_mm = 1000;
  double noise_mm = 0;
  uint32_t seed = 1;
  std::optional<SimScene> scene;
  std::vector<SimFault> faults;
};

struct SimStats {
  int64_t requests = 0, reads = 0, writes = 0;
  int64_t faults_injected = 0;
  int clients = 0;
};

class SimServer {
 public:
  explicit SimServer(SimOptions options);
  ~SimServer();
  SimServer(const SimServer&) = delete;
  SimServer& operator=(const SimServer&) = delete;

  // Binds (TCP) or opens the device (RTU) and starts serving on a thread. False with error if not.
  bool start(std::string* error);
  void stop();
  int port() const;  // the bound TCP port

  // Fixed-length mode: the length the server serves from now on (plus noise).
  void setLength(double mm);
  // Switches a fault on or off at run time (in addition to the configured schedule).
  void setFault(SimFaultKind kind, bool on);
  // Scene mode, as a client would through the scene registers.
  void setPose(int robot_1based, int point_1based, const std::array<double, 3>& tcp_mm);
  // The true (noise-free) length currently served.
  double trueLength() const;
  SimStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wirecal::sensor
