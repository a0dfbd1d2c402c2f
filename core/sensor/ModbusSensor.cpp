#include <modbus/modbus.h>
#include <sys/socket.h>

#include <mutex>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "sensor/WireSensor.h"

namespace wirecal::sensor {

const char* faultKindName(FaultKind k) {
  switch (k) {
    case FaultKind::None:
      return "none";
    case FaultKind::Timeout:
      return "timeout";
    case FaultKind::Crc:
      return "crc";
    case FaultKind::WrongSlave:
      return "wrong-slave";
    case FaultKind::Exception:
      return "exception";
    case FaultKind::ConnectionRefused:
      return "connection-refused";
    case FaultKind::Disconnected:
      return "disconnected";
    case FaultKind::DeviceMissing:
      return "device-missing";
    case FaultKind::BadData:
      return "bad-data";
    case FaultKind::Implausible:
      return "implausible";
    case FaultKind::Stale:
      return "stale";
    case FaultKind::Config:
      return "config";
  }
  return "?";
}

namespace {

const char* exceptionName(int code) {
  switch (code) {
    case 1:
      return "illegal function (the device does not support this function code: try 3 or 4)";
    case 2:
      return "illegal data address (no such register: check the register address, 40001 = 0)";
    case 3:
      return "illegal data value";
    case 4:
      return "slave device failure";
    case 5:
      return "acknowledge (busy with a long operation)";
    case 6:
      return "slave device busy (increase the poll interval)";
    case 10:
      return "gateway path unavailable";
    case 11:
      return "gateway target failed to respond (check the unit id behind the gateway)";
    default:
      return "exception";
  }
}

int64_t wallMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

class ModbusSensor final : public WireSensor {
 public:
  explicit ModbusSensor(const SensorConfig& c) : config_(c), start_(std::chrono::steady_clock::now()) {}
  ~ModbusSensor() override { close(); }

  bool open(Fault& fault) override {
    close();
    if (const std::string e = config_.validate(); !e.empty()) {
      fault = {FaultKind::Config, "sensor settings: " + e, 0};
      return false;
    }
    if (config_.transport == Transport::Tcp) {
      ctx_ = modbus_new_tcp_pi(config_.host.c_str(), std::to_string(config_.port).c_str());
    } else {
      ctx_ = modbus_new_rtu(config_.device.c_str(), config_.baud, config_.parity, config_.data_bits,
                            config_.stop_bits);
    }
    if (!ctx_) {
      fault = classifyModbusError(errno, config_);
      return false;
    }
    modbus_set_slave(ctx_, config_.unit);
    const auto us = static_cast<uint32_t>(config_.response_timeout_ms) * 1000u;
    modbus_set_response_timeout(ctx_, us / 1000000u, us % 1000000u);
    modbus_set_byte_timeout(ctx_, us / 1000000u, us % 1000000u);
    modbus_set_error_recovery(ctx_, MODBUS_ERROR_RECOVERY_NONE);
    if (modbus_connect(ctx_) == -1) {
      fault = classifyModbusError(errno, config_);
      modbus_free(ctx_);
      ctx_ = nullptr;
      return false;
    }
    if (config_.transport == Transport::Tcp) {
      std::lock_guard lock(fd_mutex_);
      fd_ = modbus_get_socket(ctx_);
    }
    return true;
  }

  void close() override {
    if (!ctx_) return;
    std::lock_guard lock(fd_mutex_);
    fd_ = -1;
    modbus_close(ctx_);
    modbus_free(ctx_);
    ctx_ = nullptr;
  }

  void interrupt() override {
    std::lock_guard lock(fd_mutex_);
    if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
  }

  bool isOpen() const override { return ctx_ != nullptr; }

  std::optional<Reading> read(Fault& fault) override {
    if (!ctx_) {
      fault = {FaultKind::Disconnected, "the sensor is not connected (" + config_.endpoint() + ")", 0};
      return std::nullopt;
    }
    const int n = registerCount(config_.type);
    uint16_t regs[2] = {0, 0};
    for (int attempt = 0; attempt <= config_.retries; ++attempt) {
      const int rc = config_.transport == Transport::Tcp ? tcpTransaction(n, regs)
                     : config_.function == 4 ? modbus_read_input_registers(ctx_, config_.address, n, regs)
                                             : modbus_read_registers(ctx_, config_.address, n, regs);
      if (rc == n) {
        Reading r;
        r.t_ms =
            std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start_)
                .count();
        r.wall_ms = wallMs();
        r.raw.assign(regs, regs + n);
        r.raw_value = decodeRegisters(r.raw, config_.type, config_.order);
        r.length_mm = config_.lengthFromRaw(r.raw_value);
        fault = {};
        return r;
      }
      const int err = rc == -1 ? errno : EMBBADDATA;
      fault = classifyModbusError(err, config_);
      // A dropped or refused connection will not come back by retrying on the same socket, and an
      // exception is the device's considered answer.
      if (fault.kind == FaultKind::Disconnected || fault.kind == FaultKind::ConnectionRefused ||
          fault.kind == FaultKind::DeviceMissing || fault.kind == FaultKind::Exception)
        break;
      // Discard the rest of a corrupted or late reply before the next attempt.
      if (fault.kind != FaultKind::Timeout) modbus_flush(ctx_);
    }
    if (fault.kind == FaultKind::Disconnected) close();
    return std::nullopt;
  }

  std::string describe() const override { return config_.endpoint(); }

 private:
  // One Modbus TCP read with every check of the reply made here: libmodbus 3.1.6 does not compare the
  // unit id of a TCP reply with the request's, so a gateway answering for another unit would go
  // unnoticed. libmodbus still frames the reply and applies the timeouts. Returns the register count,
  // or -1 with errno set as libmodbus would.
  int tcpTransaction(int n, uint16_t* regs) {
    const uint16_t tid = ++transaction_id_;
    const uint8_t req[12] = {static_cast<uint8_t>(tid >> 8),
                             static_cast<uint8_t>(tid & 0xFF),
                             0,
                             0,
                             0,
                             6,
                             static_cast<uint8_t>(config_.unit),
                             static_cast<uint8_t>(config_.function),
                             static_cast<uint8_t>(config_.address >> 8),
                             static_cast<uint8_t>(config_.address & 0xFF),
                             0,
                             static_cast<uint8_t>(n)};
    const int fd = modbus_get_socket(ctx_);
    if (::send(fd, req, sizeof req, MSG_NOSIGNAL) != static_cast<ssize_t>(sizeof req)) {
      if (errno == 0) errno = ECONNRESET;
      return -1;
    }
    uint8_t rsp[MODBUS_TCP_MAX_ADU_LENGTH];
    // A late reply to an earlier, timed-out request carries an older transaction id: skip it.
    for (int late = 0; late < 4; ++late) {
      const int len = modbus_receive_confirmation(ctx_, rsp);
      if (len == -1) return -1;
      if (len < 9) break;
      const uint16_t rtid = static_cast<uint16_t>((rsp[0] << 8) | rsp[1]);
      if (rtid != tid) continue;
      if (rsp[2] != 0 || rsp[3] != 0) break;
      if (rsp[6] != config_.unit) {
        errno = EMBBADSLAVE;
        return -1;
      }
      if (rsp[7] == (config_.function | 0x80)) {
        errno = rsp[8] >= 1 && rsp[8] <= 11 ? MODBUS_ENOBASE + rsp[8] : EMBBADEXC;
        return -1;
      }
      if (rsp[7] != config_.function || rsp[8] != 2 * n || len != 9 + 2 * n) break;
      for (int i = 0; i < n; ++i)
        regs[i] = static_cast<uint16_t>((rsp[9 + 2 * i] << 8) | rsp[10 + 2 * i]);
      return n;
    }
    errno = EMBBADDATA;
    return -1;
  }

 public:
 private:
  SensorConfig config_;
  modbus_t* ctx_ = nullptr;
  std::mutex fd_mutex_;  // the socket may be shut down from another thread (interrupt)
  int fd_ = -1;
  uint16_t transaction_id_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

Fault classifyModbusError(int err, const SensorConfig& c) {
  const std::string where = c.endpoint();
  Fault f;
  if (err > MODBUS_ENOBASE && err <= EMBXGTAR) {
    const int code = err - MODBUS_ENOBASE;
    f.kind = FaultKind::Exception;
    f.exception_code = code;
    f.message = "the sensor at " + where + " answered with Modbus exception " + std::to_string(code) + ": " +
                exceptionName(code);
    return f;
  }
  switch (err) {
    case ETIMEDOUT:
      f.kind = FaultKind::Timeout;
      f.message =
          "no reply from " + where + " within " + std::to_string(c.response_timeout_ms) + " ms" +
          (c.transport == Transport::Rtu
               ? ": check the unit id, baud rate, parity, the A/B wiring and that the sensor has power"
               : ": check the unit id and that the sensor is on");
      break;
    case EMBBADCRC:
      f.kind = FaultKind::Crc;
      f.message = "corrupted reply (CRC error) from " + where +
                  ": check the baud rate and parity, the cable shield and the bus termination";
      break;
    case EMBBADSLAVE:
      f.kind = FaultKind::WrongSlave;
      f.message = "a reply from another unit than " + std::to_string(c.unit) + " on " + where +
                  ": two devices may share an id, or the unit id is wrong";
      break;
    case ECONNREFUSED:
      f.kind = FaultKind::ConnectionRefused;
      f.message = "connection refused by " + c.host + ":" + std::to_string(c.port) +
                  ": nothing listens there; check the address, the port and that the sensor is on";
      break;
    case ECONNRESET:
    case EPIPE:
    case ENOTCONN:
    case EBADF:
    case ECONNABORTED:
      f.kind = FaultKind::Disconnected;
      f.message = "the connection to " + where + " dropped: the sensor or the network went away";
      break;
    case EHOSTUNREACH:
    case ENETUNREACH:
    case EINPROGRESS:
      f.kind = FaultKind::Timeout;
      f.message = "cannot reach " + c.host + ":" + std::to_string(c.port) +
                  ": check the network cable, the address and the PC's network settings";
      break;
    case ENOENT:
    case ENODEV:
    case ENXIO:
      f.kind = FaultKind::DeviceMissing;
      f.message =
          "serial device " + c.device + " not found: plug in the USB/RS-485 adapter or pick another port";
      break;
    case EACCES:
    case EPERM:
      f.kind = FaultKind::DeviceMissing;
      f.message =
          "no permission to open " + c.device + ": add the user to the 'dialout' group and log in again";
      break;
    case EMBBADDATA:
    case EMBMDATA:
    case EMBBADEXC:
    case EMBUNKEXC:
      f.kind = FaultKind::BadData;
      f.message = "a malformed reply from " + where + ": check the function code and the register map";
      break;
    case EINVAL:
      f.kind = FaultKind::Config;
      f.message = "the sensor settings are not accepted for " + where;
      break;
    default:
      f.kind = FaultKind::Disconnected;
      f.message = "communication with " + where + " failed: " + modbus_strerror(err);
  }
  return f;
}

Fault plausibilityFault(double length_mm, const SensorConfig& c) {
  char buf[240];
  if (std::isnan(length_mm) || std::isinf(length_mm)) {
    std::snprintf(buf, sizeof buf,
                  "the sensor answered %s instead of a length: check the data type and the word order",
                  std::isnan(length_mm) ? "NaN (not a number)"
                  : length_mm > 0       ? "+infinity"
                                        : "-infinity");
    return {FaultKind::Implausible, buf, 0};
  }
  if (length_mm >= c.min_mm && length_mm <= c.max_mm) return {};
  // %g keeps a value such as 3.4e38 (a float32 word read in the wrong order) to one line.
  std::snprintf(buf, sizeof buf,
                std::abs(length_mm) < 1e9
                    ? "implausible reading %.2f mm (allowed %.0f to %.0f mm): check the data type, word "
                      "order, scale and offset, or the plausible range"
                    : "implausible reading %.4g mm (allowed %.0f to %.0f mm): check the data type, word "
                      "order, scale and offset, or the plausible range",
                length_mm, c.min_mm, c.max_mm);
  return {FaultKind::Implausible, buf, 0};
}

std::unique_ptr<WireSensor> makeModbusSensor(const SensorConfig& config) {
  return std::make_unique<ModbusSensor>(config);
}

}  // namespace wirecal::sensor
