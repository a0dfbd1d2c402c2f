// Modbus RTU over a socat pseudo-terminal pair: the reader against the simulator, and the reader
// against hand-written wire bytes (the documented request and reply vectors).

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

#include "sensor/Registers.h"
#include "sensor/SimServer.h"
#include "sensor/WireSensor.h"
#include "support/Process.h"

using namespace wirecal::sensor;
namespace fs = std::filesystem;

namespace {

// A virtual serial cable: two linked pseudo-terminals (ends a and b).
struct PtyPair {
  wirecal::testing::PseudoTerminalPair pair;
  std::string a, b;
  PtyPair() : a(pair.a()), b(pair.b()) { REQUIRE(pair.ok()); }
};

SensorConfig rtuConfig(const std::string& device) {
  SensorConfig c;
  c.transport = Transport::Rtu;
  c.device = device;
  c.response_timeout_ms = 300;
  c.retries = 0;
  return c;
}

// Reads what arrives on fd within `ms`.
std::vector<uint8_t> readAll(int fd, int ms) {
  std::vector<uint8_t> out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 20) <= 0) {
      if (out.size() >= 8) break;
      continue;
    }
    uint8_t buf[256];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) out.insert(out.end(), buf, buf + n);
  }
  return out;
}

}  // namespace

TEST_CASE("RTU: the reader reads the simulator through a pseudo-terminal pair", "[sensor][rtu]") {
  PtyPair pty;
  SimOptions o;
  o.transport = Transport::Rtu;
  o.device = pty.a;
  o.length_mm = 1226.5;
  SimServer sim(o);
  std::string error;
  REQUIRE(sim.start(&error));
  auto s = makeModbusSensor(rtuConfig(pty.b));
  Fault f;
  REQUIRE(s->open(f));
  auto r = s->read(f);
  REQUIRE(r);
  CHECK(r->length_mm == 1226.5);
  SensorConfig counts = rtuConfig(pty.b);
  counts.function = 4;
  counts.type = DataType::U32;
  counts.scale = 0.01;
  auto c = makeModbusSensor(counts);
  REQUIRE(c->open(f));
  r = c->read(f);
  REQUIRE(r);
  CHECK(r->raw == std::vector<uint16_t>{0x0001, 0xDF1A});  // 122650 counts
  c->close();

  SECTION("CRC errors, foreign replies, exceptions and silence are classified, and reading resumes") {
    struct Case {
      SimFaultKind sim;
      FaultKind expected;
    };
    for (const Case k :
         {Case{SimFaultKind::Crc, FaultKind::Crc}, Case{SimFaultKind::WrongSlave, FaultKind::WrongSlave},
          Case{SimFaultKind::Exception, FaultKind::Exception},
          Case{SimFaultKind::Timeout, FaultKind::Timeout}}) {
      INFO("fault " << simFaultName(k.sim));
      sim.setFault(k.sim, true);
      CHECK_FALSE(s->read(f));
      CHECK(f.kind == k.expected);
      sim.setFault(k.sim, false);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      std::optional<Reading> ok;
      for (int i = 0; i < 3 && !ok; ++i)
        ok = s->read(f);
      CHECK(ok);
    }
  }
  SECTION("A unit id nobody has gets no reply") {
    SensorConfig other = rtuConfig(pty.b);
    other.unit = 5;
    auto w = makeModbusSensor(other);
    REQUIRE(w->open(f));
    CHECK_FALSE(w->read(f));
    CHECK(f.kind == FaultKind::Timeout);
    CHECK_THAT(f.message, Catch::Contains("baud rate"));
  }
}

TEST_CASE("RTU: the request on the wire and the decoding of documented replies", "[sensor][rtu]") {
  PtyPair pty;
  // The test plays the device on end a with raw bytes.
  const int dev = ::open(pty.a.c_str(), O_RDWR | O_NOCTTY);
  REQUIRE(dev >= 0);
  termios t{};
  tcgetattr(dev, &t);
  cfmakeraw(&t);
  tcsetattr(dev, TCSANOW, &t);

  struct Vector {
    int function;
    DataType type;
    std::vector<uint8_t> request, reply;
    double expected;
  };
  const std::vector<Vector> vectors = {
      {3,
       DataType::U32,
       {0x01, 0x03, 0x00, 0x00, 0x00, 0x02, 0xC4, 0x0B},
       {0x01, 0x03, 0x04, 0x00, 0x01, 0xE2, 0x40, 0xE2, 0xA3},
       123456.0},
      {4,
       DataType::Float32,
       {0x01, 0x04, 0x00, 0x00, 0x00, 0x02, 0x71, 0xCB},
       {0x01, 0x04, 0x04, 0x44, 0x99, 0x50, 0x00, 0x03, 0x5B},
       1226.5},
  };
  for (const auto& v : vectors) {
    SensorConfig c = rtuConfig(pty.b);
    c.function = v.function;
    c.type = v.type;
    c.response_timeout_ms = 1000;
    auto s = makeModbusSensor(c);
    Fault f;
    REQUIRE(s->open(f));
    auto pending = std::async(std::launch::async, [&] { return s->read(f); });
    const auto request = readAll(dev, 800);
    CHECK(request == v.request);
    REQUIRE(::write(dev, v.reply.data(), v.reply.size()) == static_cast<ssize_t>(v.reply.size()));
    const auto r = pending.get();
    REQUIRE(r);
    CHECK(r->raw_value == v.expected);
  }
  ::close(dev);
}

TEST_CASE("RTU: a missing serial device says so", "[sensor][rtu]") {
  auto s = makeModbusSensor(rtuConfig("/dev/ttyWIRECAL-NONE"));
  Fault f;
  CHECK_FALSE(s->open(f));
  CHECK(f.kind == FaultKind::DeviceMissing);
  CHECK_THAT(f.message, Catch::Contains("/dev/ttyWIRECAL-NONE"));
}
