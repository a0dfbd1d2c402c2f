// wirecal-sensor-sim: a Modbus TCP or RTU draw-wire sensor for running WireCal without hardware.

#include <sys/prctl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "sensor/SimServer.h"

using namespace wirecal::sensor;

namespace {

const char* kUsage =
    "usage: wirecal-sensor-sim --tcp HOST:PORT | --rtu DEVICE [--baud N] [--parity N|E|O] [--stop 1|2]\n"
    "                          [--length MM | --scene FILE] [--unit ID] [--noise-mm S] [--seed N]\n"
    "                          [--fault KIND[:rate=P][:at=S][:for=S]] ...\n"
    "\n"
    "Serves a wire length over Modbus: holding registers 0-1 in mm as float32 (ABCD), input registers\n"
    "0-1 as u32 counts of 0.01 mm (ABCD). With --scene, a client writes the active point (holding 10),\n"
    "robot (11) and TCP x, y, z in mm (12-17, float32) and reads the simulated wire length.\n"
    "Faults: timeout crc stale disconnect wrong-slave exception; a bare KIND is on from the start,\n"
    "rate=P hits a fraction P of read requests, at=S[:for=S] switches it on for a time window.\n"
    "PORT 0 picks a free port. Stops on Ctrl+C or SIGTERM; --exit-with-parent also when its parent ends.\n";

int usage(const std::string& message) {
  std::cerr << "wirecal-sensor-sim: " << message << "\n\n" << kUsage;
  return 2;
}

bool parseNumber(const std::string& s, double& out) {
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  SimOptions o;
  bool have_endpoint = false, have_length = false;
  std::string scene_file;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size()) return false;
      out = args[++i];
      return true;
    };
    std::string v;
    double x = 0;
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--version") {
      std::cout << "wirecal-sensor-sim " WIRECAL_VERSION "\n";
      return 0;
    } else if (a == "--tcp") {
      if (!value(v)) return usage("--tcp needs HOST:PORT");
      const auto colon = v.rfind(':');
      if (colon == std::string::npos || !parseNumber(v.substr(colon + 1), x) || x < 0 || x > 65535)
        return usage("--tcp needs HOST:PORT, got '" + v + "'");
      o.transport = Transport::Tcp;
      o.host = v.substr(0, colon);
      o.port = static_cast<int>(x);
      have_endpoint = true;
    } else if (a == "--rtu") {
      if (!value(v)) return usage("--rtu needs a device");
      o.transport = Transport::Rtu;
      o.device = v;
      have_endpoint = true;
    } else if (a == "--baud") {
      if (!value(v) || !parseNumber(v, x) || x <= 0) return usage("--baud needs a positive number");
      o.baud = static_cast<int>(x);
    } else if (a == "--parity") {
      if (!value(v) || (v != "N" && v != "E" && v != "O")) return usage("--parity must be N, E or O");
      o.parity = v[0];
    } else if (a == "--stop") {
      if (!value(v) || (v != "1" && v != "2")) return usage("--stop must be 1 or 2");
      o.stop_bits = v[0] - '0';
    } else if (a == "--length") {
      if (!value(v) || !parseNumber(v, x) || x < 0) return usage("--length needs a length in mm >= 0");
      o.length_mm = x;
      have_length = true;
    } else if (a == "--scene") {
      if (!value(scene_file)) return usage("--scene needs a file");
    } else if (a == "--unit") {
      if (!value(v) || !parseNumber(v, x) || x < 1 || x > 247) return usage("--unit must be 1-247");
      o.unit = static_cast<int>(x);
    } else if (a == "--noise-mm") {
      if (!value(v) || !parseNumber(v, x) || x < 0) return usage("--noise-mm needs a number >= 0");
      o.noise_mm = x;
    } else if (a == "--seed") {
      if (!value(v) || !parseNumber(v, x) || x < 0) return usage("--seed needs a number >= 0");
      o.seed = static_cast<uint32_t>(x);
    } else if (a == "--exit-with-parent") {
      // Started by the wizard: end with it, even when it is killed.
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() == 1) return 0;
    } else if (a == "--fault") {
      if (!value(v)) return usage("--fault needs a kind");
      std::string error;
      const auto f = parseSimFault(v, &error);
      if (!f) return usage(error);
      o.faults.push_back(*f);
    } else {
      return usage("unknown argument '" + a + "'");
    }
  }
  if (!have_endpoint) return usage("give --tcp HOST:PORT or --rtu DEVICE");
  if (have_length && !scene_file.empty()) return usage("give --length or --scene, not both");
  if (!scene_file.empty()) {
    std::ifstream in(scene_file);
    if (!in) return usage("cannot read scene file " + scene_file);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string error;
    o.scene = sceneFromJson(ss.str(), &error);
    if (!o.scene) return usage(scene_file + ": " + error);
  }

  // Signals are taken synchronously by this thread only.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::signal(SIGPIPE, SIG_IGN);

  SimServer server(o);
  std::string error;
  if (!server.start(&error)) {
    std::cerr << "wirecal-sensor-sim: " << error << "\n";
    return 1;
  }
  if (o.transport == Transport::Tcp) {
    std::cout << "wirecal-sensor-sim: serving Modbus TCP on " << o.host << ":" << server.port();
  } else {
    std::cout << "wirecal-sensor-sim: serving Modbus RTU on " << o.device;
  }
  std::cout << " (unit " << o.unit << ", "
            << (o.scene ? "scene with " + std::to_string(o.scene->robots.size()) + " robots"
                        : "length " + std::to_string(o.length_mm) + " mm")
            << ")" << std::endl;
  int sig = 0;
  sigwait(&set, &sig);
  server.stop();
  const SimStats st = server.stats();
  std::cerr << "wirecal-sensor-sim: stopped after " << st.requests << " requests (" << st.faults_injected
            << " faults injected)\n";
  return 0;
}
