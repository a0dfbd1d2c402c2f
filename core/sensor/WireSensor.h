#pragma once
// A source of wire-length readings: the interface the poller drives, and the Modbus implementation.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sensor/SensorConfig.h"

namespace wirecal::sensor {

// Why a reading failed, in classes an operator can act on.
enum class FaultKind {
  None,
  Timeout,            // no reply: wrong unit id, baud rate, wiring, or the device is off
  Crc,                // corrupted reply: noise on the line, missing termination, baud mismatch
  WrongSlave,         // a reply from another unit: two devices share the id
  Exception,          // the device refused the request (bad register address, device failure)
  ConnectionRefused,  // nothing listens at the address/port
  Disconnected,       // the connection dropped
  DeviceMissing,      // the serial device does not exist or cannot be opened
  BadData,            // a malformed reply
  Implausible,        // a value outside the plausible range, or a jump no wire can make
  Stale,              // the raw value has not changed while it should
  Config,             // the settings are invalid
};
const char* faultKindName(FaultKind k);  // "timeout", "crc", ... (JSON and logs)

struct Fault {
  FaultKind kind = FaultKind::None;
  std::string message;  // what happened and what to check, for the operator
  int exception_code = 0;
  explicit operator bool() const { return kind != FaultKind::None; }
};

struct Reading {
  int64_t t_ms = 0;      // milliseconds since the poller (or reader) started
  int64_t wall_ms = 0;   // Unix time in milliseconds
  double raw_value = 0;  // decoded register value before scaling
  double length_mm = 0;
  std::vector<uint16_t> raw;  // the register words as read
  std::string rawHex() const { return registersHex(raw); }
};

class WireSensor {
 public:
  virtual ~WireSensor() = default;
  // Opens the connection; false with `fault` set when it fails. Never throws.
  virtual bool open(Fault& fault) = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  // One transaction (with the configured retries). Sets `fault` when it fails; no plausibility checks.
  virtual std::optional<Reading> read(Fault& fault) = 0;
  virtual std::string describe() const = 0;
  // Thread-safe: aborts an in-flight transaction where the transport allows it (TCP); the read then
  // fails with Disconnected. Used to stop promptly.
  virtual void interrupt() {}
};

// libmodbus RTU or TCP. One context per object; use an object from one thread at a time.
std::unique_ptr<WireSensor> makeModbusSensor(const SensorConfig& config);

// Classifies an errno value from libmodbus into a fault with an operator message.
Fault classifyModbusError(int err, const SensorConfig& config);

// The range rule of a wire length, the one every reader applies (the poller, `sensor read`, a
// capture's median): NaN, an infinity or a length outside [config.min_mm, config.max_mm] is an
// Implausible fault whose message names the value and the allowed range; kind None otherwise. A wrong
// data type, word order or scale shows up here first. (The jump rule needs the previous reading and
// lives in the poller.)
Fault plausibilityFault(double length_mm, const SensorConfig& config);

}  // namespace wirecal::sensor
