// The sensor programs as users run them, against independent Modbus tools: mbpoll (a real client)
// reads the simulator; wirecal-cli sensor read reads the simulator and a pymodbus server.

#include <catch2/catch.hpp>

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "support/Process.h"
#include "support/TempDir.h"

using wirecal::testing::ChildProcess;
using wirecal::testing::CommandResult;
using wirecal::testing::runCommand;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

const std::string kCli = WIRECAL_CLI_PATH;
const std::string kSim = WIRECAL_SIM_PATH;

// Starts the simulator on a free loopback port; returns the port.
int startSim(ChildProcess& sim, std::vector<std::string> extra) {
  std::vector<std::string> argv = {kSim, "--tcp", "127.0.0.1:0"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  REQUIRE(sim.start(argv));
  const auto line = sim.waitFor("serving Modbus TCP", 5s);
  REQUIRE(line);
  std::smatch m;
  REQUIRE(std::regex_search(*line, m, std::regex(":([0-9]+) ")));
  return std::stoi(m[1]);
}

int freePort() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
  close(s);
  return ntohs(a.sin_port);
}

QJsonObject parseJson(const std::string& out) {
  const auto start = out.find('{');
  REQUIRE(start != std::string::npos);
  const QJsonDocument d = QJsonDocument::fromJson(QByteArray::fromStdString(out.substr(start)));
  REQUIRE(d.isObject());
  return d.object();
}

}  // namespace

TEST_CASE("mbpoll reads the simulator's float32 and u32 registers", "[sensor-tools]") {
  ChildProcess sim;
  const int port = startSim(sim, {"--length", "1226.5"});
  const std::string p = std::to_string(port);
  auto r = runCommand("mbpoll -m tcp -p " + p + " -a 1 -0 -r 0 -c 1 -t 4:float -B -1 127.0.0.1");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("[0]: \t1226.5"));
  r = runCommand("mbpoll -m tcp -p " + p + " -a 1 -0 -r 0 -c 1 -t 3:int -B -1 127.0.0.1");
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("[0]: \t122650"));
}

TEST_CASE("sensor read --json reads the simulator in both register maps", "[sensor-tools]") {
  ChildProcess sim;
  const std::string p = std::to_string(startSim(sim, {"--length", "2500.25"}));
  auto r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --samples 3 --interval-ms 10 --json");
  REQUIRE(r.code == 0);
  QJsonObject o = parseJson(r.out);
  const QJsonArray samples = o[QStringLiteral("samples")].toArray();
  REQUIRE(samples.size() == 3);
  for (const auto& s : samples) {
    CHECK(s.toObject()[QStringLiteral("length_mm")].toDouble() == 2500.25);
    CHECK(s.toObject()[QStringLiteral("raw")].toString() == QStringLiteral("451C 4400"));
    CHECK(s.toObject()[QStringLiteral("t_ms")].isDouble());
  }
  CHECK(o[QStringLiteral("errors")].toArray().isEmpty());
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --function 4 --type u32 --scale 0.01 --json");
  REQUIRE(r.code == 0);
  o = parseJson(r.out);
  CHECK(o[QStringLiteral("samples")].toArray()[0].toObject()[QStringLiteral("length_mm")].toDouble() ==
        Approx(2500.25).margin(1e-9));
}

TEST_CASE("sensor read reads an independent Modbus server (pymodbus) with other word orders",
          "[sensor-tools]") {
  if (!fs::exists("/usr/bin/python3") || runCommand("/usr/bin/python3 -c 'import pymodbus.server'").code != 0)
    FAIL("python3-pymodbus is missing: run packaging/install-deps.sh");
  const std::string p = std::to_string(freePort());
  ChildProcess server;
  REQUIRE(server.start({"/usr/bin/python3", std::string(WIRECAL_TEST_SOURCE_DIR) + "/modbus_server.py", p},
                       true));
  REQUIRE(server.waitFor("ready", 10s));
  CommandResult r;
  // The server binds after printing: retry for a moment.
  for (int i = 0; i < 50; ++i) {
    r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --json");
    if (r.code == 0) break;
    std::this_thread::sleep_for(100ms);
  }
  REQUIRE(r.code == 0);
  CHECK(parseJson(r.out)[QStringLiteral("samples")]
            .toArray()[0]
            .toObject()[QStringLiteral("length_mm")]
            .toDouble() == 2345.25);
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p +
                 " --function 4 --type u32 --word-order CDAB --scale 0.001 --json");
  REQUIRE(r.code == 0);
  CHECK(parseJson(r.out)[QStringLiteral("samples")]
            .toArray()[0]
            .toObject()[QStringLiteral("length_mm")]
            .toDouble() == Approx(987.654).margin(1e-9));
}

TEST_CASE("sensor read: NaN, infinity and lengths outside the plausible range are implausible errors",
          "[sensor-tools]") {
  if (!fs::exists("/usr/bin/python3") || runCommand("/usr/bin/python3 -c 'import pymodbus.server'").code != 0)
    FAIL("python3-pymodbus is missing: run packaging/install-deps.sh");
  // An independent server answering the float32 words of each value, as a sensor read with the wrong
  // data type or word order (or a broken one) does.
  const auto [value, words] = GENERATE(table<std::string, std::string>(
      {{"nan", "7FC0 0000"}, {"inf", "7F80 0000"}, {"-1000", "C47A 0000"}, {"3.4e38", "7F7F C99E"}}));
  INFO("the sensor answers " << value);
  const std::string p = std::to_string(freePort());
  ChildProcess server;
  REQUIRE(server.start(
      {"/usr/bin/python3", std::string(WIRECAL_TEST_SOURCE_DIR) + "/modbus_server.py", p, value}, true));
  REQUIRE(server.waitFor("ready", 10s));
  CommandResult r;
  // The server binds after printing: wait until it accepts a connection.
  for (int i = 0; i < 50; ++i) {
    r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --samples 2 --interval-ms 10 --json");
    if (r.out.find("connection-refused") == std::string::npos) break;
    std::this_thread::sleep_for(100ms);
  }
  CHECK(r.code == 1);
  CHECK(r.out.find("null") == std::string::npos);
  const QJsonObject o = parseJson(r.out);
  CHECK(o[QStringLiteral("samples")].toArray().isEmpty());
  const QJsonArray errors = o[QStringLiteral("errors")].toArray();
  REQUIRE(errors.size() == 2);
  for (const auto& e : errors) {
    CHECK(e.toObject()[QStringLiteral("kind")].toString() == QStringLiteral("implausible"));
    CHECK_THAT(e.toObject()[QStringLiteral("message")].toString().toStdString(),
               Catch::Contains("data type") && Catch::Contains("word order"));
  }
  // Without --json the message reaches stderr, and no line of samples is printed.
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p);
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("wirecal-cli: sensor read: ") && !Catch::Contains(words));
  // A wider range does not make a non-number or -1000 mm plausible.
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --max-mm 1e30 --json");
  CHECK(r.code == 1);
  CHECK(
      parseJson(r.out)[QStringLiteral("errors")].toArray()[0].toObject()[QStringLiteral("kind")].toString() ==
      QStringLiteral("implausible"));
}

TEST_CASE("sensor read: the plausible range is set with --min-mm and --max-mm", "[sensor-tools]") {
  ChildProcess sim;
  const std::string p = std::to_string(startSim(sim, {"--length", "12000"}));
  // 12 m is beyond the default range of 0-10 m ...
  auto r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --json");
  CHECK(r.code == 1);
  QJsonObject o = parseJson(r.out);
  CHECK(o[QStringLiteral("samples")].toArray().isEmpty());
  REQUIRE(o[QStringLiteral("errors")].toArray().size() == 1);
  const QJsonObject e = o[QStringLiteral("errors")].toArray()[0].toObject();
  CHECK(e[QStringLiteral("kind")].toString() == QStringLiteral("implausible"));
  CHECK_THAT(e[QStringLiteral("message")].toString().toStdString(),
             Catch::Contains("12000.00 mm") && Catch::Contains("0 to 10000 mm"));
  // ... and read once the range is the sensor's measuring range.
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --max-mm 15000 --json");
  CHECK(r.code == 0);
  o = parseJson(r.out);
  REQUIRE(o[QStringLiteral("samples")].toArray().size() == 1);
  CHECK(o[QStringLiteral("samples")].toArray()[0].toObject()[QStringLiteral("length_mm")].toDouble() ==
        12000);
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --min-mm 12500 --max-mm 15000 --json");
  CHECK(r.code == 1);
  // A range the settings refuse is bad usage.
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --min-mm 500 --max-mm 100");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("min < max"));
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --max-mm many");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("--max-mm"));
}

TEST_CASE("A dead sensor address fails within 3 s with a clear message and exit code 1", "[sensor-tools]") {
  SECTION("a device that accepts the connection and never answers") {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
    REQUIRE(listen(s, 4) == 0);
    socklen_t len = sizeof a;
    getsockname(s, reinterpret_cast<sockaddr*>(&a), &len);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + std::to_string(ntohs(a.sin_port)));
    const auto took = std::chrono::steady_clock::now() - t0;
    close(s);
    CHECK(r.code == 1);
    CHECK_THAT(r.out, Catch::Contains("no reply from tcp 127.0.0.1"));
    CHECK(took < 3s);
  }
  SECTION("nothing listening") {
    const auto t0 = std::chrono::steady_clock::now();
    const auto r =
        runCommand(kCli + " sensor read --tcp 127.0.0.1:" + std::to_string(freePort()) + " --json");
    CHECK(std::chrono::steady_clock::now() - t0 < 3s);
    CHECK(r.code == 1);
    const QJsonObject o = parseJson(r.out);
    CHECK(o[QStringLiteral("samples")].toArray().isEmpty());
    REQUIRE(o[QStringLiteral("errors")].toArray().size() == 1);
    CHECK(o[QStringLiteral("errors")].toArray()[0].toObject()[QStringLiteral("kind")].toString() ==
          QStringLiteral("connection-refused"));
  }
  SECTION("a serial device that does not exist") {
    const auto r =
        runCommand(kCli + " sensor read --rtu /dev/ttyWIRECAL-NONE --baud 9600 --parity N --stop 1");
    CHECK(r.code == 1);
    CHECK_THAT(r.out, Catch::Contains("/dev/ttyWIRECAL-NONE not found"));
  }
}

TEST_CASE("sensor read: bad usage exits 2 and names the argument", "[sensor-tools]") {
  auto r = runCommand(kCli + " sensor read --tcp 127.0.0.1");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("HOST:PORT"));
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:502 --type double");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("--type"));
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:502 --word-order ABDC");
  CHECK(r.code == 2);
  r = runCommand(kCli + " sensor read --rtu /dev/ttyUSB0");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("--baud"));
  r = runCommand(kCli + " sensor list");
  CHECK(r.code == 2);
}

TEST_CASE("The simulator's fault flags reach the reader as classified errors", "[sensor-tools]") {
  ChildProcess sim;
  const std::string p = std::to_string(startSim(sim, {"--fault", "exception"}));
  auto r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --json");
  CHECK(r.code == 1);
  const QJsonObject o = parseJson(r.out);
  REQUIRE(o[QStringLiteral("errors")].toArray().size() == 1);
  CHECK(o[QStringLiteral("errors")].toArray()[0].toObject()[QStringLiteral("kind")].toString() ==
        QStringLiteral("exception"));
  ChildProcess sim2;
  const std::string p2 = std::to_string(startSim(sim2, {"--fault", "timeout:at=0:for=1", "--length", "700"}));
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p2 + " --timeout-ms 200 --retries 0 --samples 8 " +
                 "--interval-ms 150 --json");
  // The first second times out, the rest reads.
  const QJsonObject o2 = parseJson(r.out);
  CHECK(o2[QStringLiteral("errors")].toArray().size() >= 2);
  CHECK(o2[QStringLiteral("samples")].toArray().size() >= 2);
  CHECK(o2[QStringLiteral("samples")].toArray().last().toObject()[QStringLiteral("length_mm")].toDouble() ==
        700);
  CHECK(sim2.stop(SIGTERM) == 0);
}

TEST_CASE("RTU through socat: the simulator answers mbpoll and wirecal-cli", "[sensor-tools]") {
  wirecal::testing::PseudoTerminalPair pty;
  REQUIRE(pty.ok());
  const std::string a = pty.a(), b = pty.b();
  ChildProcess sim;
  REQUIRE(sim.start({kSim, "--rtu", a, "--length", "1500.5", "--unit", "3"}));
  REQUIRE(sim.waitFor("serving Modbus RTU", 5s));
  auto r = runCommand("mbpoll -m rtu -b 9600 -P none -a 3 -0 -r 0 -c 1 -t 4:float -B -1 -o 1 " + b);
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("[0]: \t1500.5"));
  r = runCommand(kCli + " sensor read --rtu " + b + " --baud 9600 --parity N --stop 1 --unit 3 --json");
  REQUIRE(r.code == 0);
  CHECK(parseJson(r.out)[QStringLiteral("samples")]
            .toArray()[0]
            .toObject()[QStringLiteral("length_mm")]
            .toDouble() == 1500.5);
}

TEST_CASE("The simulator's scene mode: mbpoll sets robot, point and TCP, the reader gets the wire length",
          "[sensor-tools]") {
  const fs::path dir = wirecal::testing::freshTempDir("wirecal-scene-test");
  const std::string scene = (dir / "scene.json").string();
  {
    std::ofstream out(scene);
    out << R"({"schema": "wirecal.scene/1",
      "robots": [{"name": "ABB", "T_world_robot": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]},
                 {"name": "KUKA", "T_world_robot": [[-1,0,0,3170],[0,-1,0,0],[0,0,1,0],[0,0,0,1]]}],
      "points_world_mm": [[1595, -125, 270], [1595, -125, 185], [1785, -125, 100]],
      "wire_offset_mm": 0, "noise_mm": 0})";
  }
  ChildProcess sim;
  const std::string p = std::to_string(startSim(sim, {"--scene", scene}));
  // KUKA (robot 2) at TCP (1000, 200, 700) in its frame = (2170, -200, 700) in the world; point 3.
  auto r = runCommand("mbpoll -m tcp -p " + p + " -a 1 -0 -r 10 -t 4 -1 127.0.0.1 3 2");
  REQUIRE(r.code == 0);
  r = runCommand("mbpoll -m tcp -p " + p + " -a 1 -0 -r 12 -t 4:float -B -1 127.0.0.1 1000 200 700");
  REQUIRE(r.code == 0);
  r = runCommand(kCli + " sensor read --tcp 127.0.0.1:" + p + " --json");
  REQUIRE(r.code == 0);
  const double expected = std::sqrt(385.0 * 385 + 75.0 * 75 + 600.0 * 600);
  CHECK(parseJson(r.out)[QStringLiteral("samples")]
            .toArray()[0]
            .toObject()[QStringLiteral("length_mm")]
            .toDouble() == Approx(expected).margin(1e-3));
}

TEST_CASE("The simulator rejects bad arguments with exit code 2", "[sensor-tools]") {
  auto r = runCommand(kSim + " --length 5");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("--tcp"));
  r = runCommand(kSim + " --tcp 127.0.0.1:0 --fault smoke");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("unknown fault"));
  r = runCommand(kSim + " --tcp 127.0.0.1:0 --scene /nonexistent.json");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("/nonexistent.json"));
}
