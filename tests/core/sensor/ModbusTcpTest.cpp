// The libmodbus reader against the simulator over TCP loopback: register maps, every injected fault
// class, recovery, and the scene registers.

#include <catch2/catch.hpp>

#include <modbus/modbus.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "sensor/DemoCell.h"
#include "sensor/SimServer.h"
#include "sensor/WireSensor.h"

using namespace wirecal::sensor;

namespace {

struct Fixture {
  SimServer sim;
  SensorConfig config;
  explicit Fixture(SimOptions o = {}) : sim(withFreePort(o)) {
    std::string error;
    REQUIRE(sim.start(&error));
    config.host = "127.0.0.1";
    config.port = sim.port();
    config.response_timeout_ms = 200;
    config.retries = 0;
  }
  static SimOptions withFreePort(SimOptions o) {
    o.port = 0;
    return o;
  }
};

std::optional<Reading> readOnce(const SensorConfig& c, Fault& f) {
  auto s = makeModbusSensor(c);
  if (!s->open(f)) return std::nullopt;
  return s->read(f);
}

}  // namespace

TEST_CASE("TCP: the default map serves float32 mm in holding and 0.01 mm counts in input registers",
          "[sensor][tcp]") {
  SimOptions o;
  o.length_mm = 1226.5;
  Fixture fx(o);
  Fault f;
  auto r = readOnce(fx.config, f);
  REQUIRE(r);
  CHECK(r->length_mm == 1226.5);
  CHECK(r->rawHex() == "4499 5000");
  SensorConfig counts = fx.config;
  counts.function = 4;
  counts.type = DataType::U32;
  counts.scale = 0.01;
  r = readOnce(counts, f);
  REQUIRE(r);
  CHECK(r->raw_value == 122650);
  CHECK(r->length_mm == Approx(1226.5).margin(1e-9));
  // The wrong word order gives a different, implausible number: what the operator sees while choosing.
  SensorConfig swapped = fx.config;
  swapped.order = WordOrder::CDAB;
  r = readOnce(swapped, f);
  REQUIRE(r);
  CHECK(std::abs(r->length_mm - 1226.5) > 1000);
}

TEST_CASE("TCP: the value follows the simulator, with its noise", "[sensor][tcp]") {
  SimOptions o;
  o.noise_mm = 0.2;
  Fixture fx(o);
  auto s = makeModbusSensor(fx.config);
  Fault f;
  REQUIRE(s->open(f));
  fx.sim.setLength(2000);
  double sum = 0, sum2 = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    auto r = s->read(f);
    REQUIRE(r);
    sum += r->length_mm - 2000;
    sum2 += (r->length_mm - 2000) * (r->length_mm - 2000);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::abs(mean) < 4 * 0.2 / std::sqrt(n));  // 4 standard errors
  CHECK(sd == Approx(0.2).epsilon(0.2));           // chi distribution with 199 df: within 20 %
}

TEST_CASE("TCP: each injected fault is classified and the next read after it succeeds", "[sensor][tcp]") {
  Fixture fx;
  auto s = makeModbusSensor(fx.config);
  Fault f;
  REQUIRE(s->open(f));
  struct Case {
    SimFaultKind sim;
    FaultKind expected;
  };
  for (const Case c :
       {Case{SimFaultKind::Timeout, FaultKind::Timeout}, Case{SimFaultKind::Exception, FaultKind::Exception},
        Case{SimFaultKind::Crc, FaultKind::BadData}, Case{SimFaultKind::WrongSlave, FaultKind::WrongSlave},
        Case{SimFaultKind::Disconnect, FaultKind::Disconnected}}) {
    INFO("fault " << simFaultName(c.sim));
    fx.sim.setFault(c.sim, true);
    if (c.sim == SimFaultKind::Disconnect) std::this_thread::sleep_for(std::chrono::milliseconds(150));
    auto r = s->read(f);
    CHECK_FALSE(r);
    CHECK(f.kind == c.expected);
    CHECK_FALSE(f.message.empty());
    if (c.sim == SimFaultKind::Exception) CHECK(f.exception_code == 4);
    fx.sim.setFault(c.sim, false);
    // Recover as the poller does: reopen a dropped connection, flush anything late.
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<Reading> ok;
    while (!ok && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2)) {
      if (!s->isOpen() && !s->open(f)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        continue;
      }
      ok = s->read(f);
    }
    CHECK(ok);
  }
}

TEST_CASE("TCP: nothing listening is a refused connection with the address in the message", "[sensor][tcp]") {
  int port = 0;
  {
    Fixture fx;
    port = fx.sim.port();
  }  // stopped: the port is free again
  SensorConfig c;
  c.port = port;
  Fault f;
  CHECK_FALSE(readOnce(c, f));
  CHECK(f.kind == FaultKind::ConnectionRefused);
  CHECK_THAT(f.message, Catch::Contains("127.0.0.1:" + std::to_string(port)));
}

TEST_CASE("TCP: a wrong unit id gets no reply, and a bad register an exception that says so",
          "[sensor][tcp]") {
  Fixture fx;
  SensorConfig c = fx.config;
  c.unit = 9;
  Fault f;
  CHECK_FALSE(readOnce(c, f));
  CHECK(f.kind == FaultKind::Timeout);
  CHECK_THAT(f.message, Catch::Contains("unit 9"));
  c = fx.config;
  c.address = 40;
  CHECK_FALSE(readOnce(c, f));
  CHECK(f.kind == FaultKind::Exception);
  CHECK(f.exception_code == 2);
  CHECK_THAT(f.message, Catch::Contains("register address"));
}

TEST_CASE("TCP: the stale fault freezes the raw words", "[sensor][tcp]") {
  SimOptions o;
  o.noise_mm = 0.5;
  Fixture fx(o);
  auto s = makeModbusSensor(fx.config);
  Fault f;
  REQUIRE(s->open(f));
  fx.sim.setFault(SimFaultKind::Stale, true);
  auto first = s->read(f);
  REQUIRE(first);
  for (int i = 0; i < 10; ++i) {
    auto r = s->read(f);
    REQUIRE(r);
    CHECK(r->raw == first->raw);
  }
  fx.sim.setFault(SimFaultKind::Stale, false);
  auto r = s->read(f);
  REQUIRE(r);
  CHECK(r->raw != first->raw);
}

TEST_CASE("TCP: scene registers written by a client select the true wire length", "[sensor][tcp]") {
  SimScene scene;
  SimRobot a{"A", {}}, b{"B", {}};
  for (int i = 0; i < 4; ++i)
    a.T_world_robot[static_cast<size_t>(i)][static_cast<size_t>(i)] = 1;
  // B: turned 180 deg about Z, 3000 mm along X.
  b.T_world_robot = {{{-1, 0, 0, 3000}, {0, -1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
  scene.robots = {a, b};
  scene.points_world_mm = {{{1500, 0, 100}}, {{1500, 0, 200}}};
  scene.wire_offset_mm = 5;
  SimOptions o;
  o.scene = scene;
  Fixture fx(o);
  // A plain libmodbus client writes point 2, robot 2 and a TCP (x, y, z float32 ABCD) in one request.
  modbus_t* client = modbus_new_tcp("127.0.0.1", fx.sim.port());
  REQUIRE(client);
  REQUIRE(modbus_connect(client) == 0);
  std::vector<uint16_t> regs = {2, 2};
  for (double v : {1000.0, 300.0, 600.0})
    for (uint16_t w : encodeRegisters(v, DataType::Float32, WordOrder::ABCD))
      regs.push_back(w);
  REQUIRE(modbus_write_registers(client, 10, static_cast<int>(regs.size()), regs.data()) ==
          static_cast<int>(regs.size()));
  modbus_close(client);
  modbus_free(client);
  // Robot B's TCP (1000, 300, 600) is (2000, -300, 600) in the world; to point 2 (1500, 0, 200):
  const double expected = std::sqrt(500.0 * 500 + 300.0 * 300 + 400.0 * 400) - 5;
  CHECK(fx.sim.trueLength() == Approx(expected).margin(1e-3));
  Fault f;
  auto r = readOnce(fx.config, f);
  REQUIRE(r);
  CHECK(r->length_mm == Approx(expected).margin(1e-3));  // float32 resolution at ~700 mm: 6e-5 mm
  // The API does the same for in-process clients (the demo).
  fx.sim.setPose(1, 1, {{1500, 0, 1100}});
  r = readOnce(fx.config, f);
  REQUIRE(r);
  CHECK(r->length_mm == Approx(995).margin(1e-3));
}

TEST_CASE("Scenes and fault specifications parse, and say what is wrong when they do not", "[sensor]") {
  SimScene s;
  s.robots = {SimRobot{"R1", {{{1, 0, 0, 10}, {0, 1, 0, 20}, {0, 0, 1, 30}, {0, 0, 0, 1}}}}};
  s.points_world_mm = {{{1, 2, 3}}};
  s.wire_offset_mm = 1.5;
  s.noise_mm = 0.2;
  std::string error;
  const auto back = sceneFromJson(sceneToJson(s), &error);
  REQUIRE(back);
  CHECK(back->robots[0].name == "R1");
  CHECK(back->robots[0].T_world_robot[1][3] == 20);
  CHECK(back->points_world_mm[0][2] == 3);
  CHECK(back->wire_offset_mm == 1.5);
  CHECK(back->noise_mm == 0.2);
  CHECK_FALSE(
      sceneFromJson(R"({"schema":"wirecal.scene/1","robots":[{"name":"x","T_world_robot":[[1]]}]})", &error));
  CHECK_THAT(error, Catch::Contains("4x4"));

  auto f = parseSimFault("disconnect:at=2:for=3", &error);
  REQUIRE(f);
  CHECK(f->kind == SimFaultKind::Disconnect);
  CHECK(f->at_s == 2);
  CHECK(f->for_s == 3);
  f = parseSimFault("crc:rate=0.25", &error);
  REQUIRE(f);
  CHECK(f->rate == 0.25);
  CHECK(f->at_s < 0);
  f = parseSimFault("stale", &error);
  REQUIRE(f);
  CHECK(f->at_s == 0);
  CHECK_FALSE(parseSimFault("smoke", &error));
  CHECK_THAT(error, Catch::Contains("unknown fault"));
  CHECK_FALSE(parseSimFault("timeout:rate=2", &error));
  CHECK_THAT(error, Catch::Contains("0-1"));
  CHECK_FALSE(parseSimFault("timeout:every=2", &error));
}

TEST_CASE("TCP: a fault rate hits about that fraction of requests", "[sensor][tcp]") {
  SimOptions o;
  o.faults = {SimFault{SimFaultKind::Exception, 0.3, -1, 0}};
  o.seed = 3;
  Fixture fx(o);
  auto s = makeModbusSensor(fx.config);
  Fault f;
  REQUIRE(s->open(f));
  int failed = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    if (!s->read(f)) {
      ++failed;
      CHECK(f.kind == FaultKind::Exception);
    }
  // Binomial(400, 0.3): sd 9.2; 4 sd either side.
  CHECK(failed > 120 - 37);
  CHECK(failed < 120 + 37);
}

TEST_CASE("The demo cell's teach poses lie 300-950 mm from the exit on the robot's side", "[sensor]") {
  const DemoCell c = makeDemoCell(1);
  REQUIRE(c.scene.robots.size() == 2);
  REQUIRE(c.scene.points_world_mm.size() == 3);
  for (int r = 0; r < 2; ++r) {
    const auto& T = c.scene.robots[static_cast<size_t>(r)].T_world_robot;
    for (int p = 0; p < 3; ++p) {
      const auto& P = c.scene.points_world_mm[static_cast<size_t>(p)];
      for (int j = 0; j < 20; ++j) {
        const auto t = c.teachPose(r, p, j);
        // The wire length the simulator serves is the distance from the TCP (in the world) to the exit.
        const double l = c.scene.length(r, p, t);
        CHECK(l >= 300 - 1e-9);
        CHECK(l <= 950 + 1e-9);
        // On the robot's side: closer to its base than the exit is.
        std::array<double, 3> w{};
        for (int i = 0; i < 3; ++i)
          w[static_cast<size_t>(i)] = T[static_cast<size_t>(i)][0] * t[0] +
                                      T[static_cast<size_t>(i)][1] * t[1] +
                                      T[static_cast<size_t>(i)][2] * t[2] + T[static_cast<size_t>(i)][3];
        const double dw = std::hypot(w[0] - T[0][3], w[1] - T[1][3]);
        const double dp = std::hypot(P[0] - T[0][3], P[1] - T[1][3]);
        CHECK(dw < dp);
        CHECK(w[2] > P[2]);  // above the exit: never through the table
      }
    }
  }
  CHECK(c.teachPose(1, 2, 3) == makeDemoCell(1).teachPose(1, 2, 3));  // deterministic
}
