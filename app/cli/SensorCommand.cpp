#include "SensorCommand.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "Args.h"
#include "sensor/WireSensor.h"

namespace wirecal::cli {

const char* kSensorUsage =
    "  wirecal-cli sensor read (--tcp HOST:PORT | --rtu DEVICE --baud N --parity N|E|O --stop 1|2)\n"
    "                    [--unit ID] [--function 3|4] [--register ADDR] [--type u16|s16|u32|s32|float32]\n"
    "                    [--word-order ABCD|CDAB|BADC|DCBA] [--scale S] [--offset MM] [--samples N]\n"
    "                    [--interval-ms MS] [--timeout-ms MS] [--retries N] [--min-mm MM] [--max-mm MM]\n"
    "                    [--preset NAME] [--json]\n"
    "  A reading that is NaN, infinite or outside the plausible range (--min-mm .. --max-mm, default\n"
    "  0 .. 10000 mm) is an error of kind \"implausible\", not a sample.\n";

namespace {

using sensor::SensorConfig;

int bad(const std::string& m) {
  std::cerr << "wirecal-cli: sensor read: " << m << "\nusage:\n" << kSensorUsage;
  return kBadInput;
}

bool number(const std::string& s, double& out) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

bool integer(const std::string& s, int& out, int lo, int hi) {
  double d = 0;
  if (!number(s, d) || d != std::floor(d) || d < lo || d > hi) return false;
  out = static_cast<int>(d);
  return true;
}

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace

int sensorRead(const std::vector<std::string>& argv) {
  std::string error;
  auto args = parse(argv, {"--tcp",        "--rtu",     "--baud",     "--parity",   "--stop",
                           "--data-bits",  "--unit",    "--function", "--register", "--type",
                           "--word-order", "--scale",   "--offset",   "--samples",  "--interval-ms",
                           "--timeout-ms", "--retries", "--min-mm",   "--max-mm",   "--preset"},
                    {"--json"}, error);
  if (!args) return bad(error);
  auto& v = args->values;
  SensorConfig c;
  if (v.count("--preset")) {
    const auto p = sensor::builtInPreset(v["--preset"]);
    if (!p) {
      std::string names;
      for (const auto& b : sensor::builtInPresets())
        names += (names.empty() ? "" : ", ") + b.name;
      return bad("unknown --preset '" + v["--preset"] + "' (built in: " + names + ")");
    }
    c = *p;
  }
  if (v.count("--tcp") && v.count("--rtu")) return bad("give --tcp or --rtu, not both");
  if (v.count("--tcp")) {
    const std::string& t = v["--tcp"];
    const auto colon = t.rfind(':');
    int port = 0;
    if (colon == std::string::npos || colon == 0 || !integer(t.substr(colon + 1), port, 1, 65535))
      return bad("--tcp needs HOST:PORT, got '" + t + "'");
    c.transport = sensor::Transport::Tcp;
    c.host = t.substr(0, colon);
    c.port = port;
  } else if (v.count("--rtu")) {
    c.transport = sensor::Transport::Rtu;
    c.device = v["--rtu"];
    if (!v.count("--baud") || !v.count("--parity") || !v.count("--stop"))
      return bad("--rtu needs --baud N --parity N|E|O --stop 1|2");
  } else if (!v.count("--preset")) {
    return bad("give --tcp HOST:PORT or --rtu DEVICE");
  }
  if (v.count("--baud") && !integer(v["--baud"], c.baud, 1, 4000000))
    return bad("--baud must be a positive number");
  if (v.count("--parity")) {
    const std::string& p = v["--parity"];
    if (p != "N" && p != "E" && p != "O") return bad("--parity must be N, E or O");
    c.parity = p[0];
  }
  if (v.count("--stop") && !integer(v["--stop"], c.stop_bits, 1, 2)) return bad("--stop must be 1 or 2");
  if (v.count("--data-bits") && !integer(v["--data-bits"], c.data_bits, 5, 8))
    return bad("--data-bits must be 5-8");
  if (v.count("--unit") && !integer(v["--unit"], c.unit, 0, 255)) return bad("--unit must be 0-255");
  if (v.count("--function") && !integer(v["--function"], c.function, 3, 4))
    return bad("--function must be 3 or 4");
  if (v.count("--register")) {
    int r = 0;
    if (!integer(v["--register"], r, 0, 65535))
      return bad("--register must be a 0-based address 0-65535 (Modicon 40001 = 0)");
    c.address = r;
  }
  if (v.count("--type")) {
    const auto t = sensor::dataTypeFromString(v["--type"]);
    if (!t) return bad("--type must be one of u16 s16 u32 s32 float32");
    c.type = *t;
  }
  if (v.count("--word-order")) {
    const auto o = sensor::wordOrderFromString(v["--word-order"]);
    if (!o) return bad("--word-order must be one of ABCD CDAB BADC DCBA");
    c.order = *o;
  }
  if (v.count("--scale") && (!number(v["--scale"], c.scale) || c.scale == 0))
    return bad("--scale must be a non-zero number (mm per count)");
  if (v.count("--offset") && !number(v["--offset"], c.offset_mm))
    return bad("--offset must be a number (mm)");
  int samples = 1, interval = 100;
  if (v.count("--samples") && !integer(v["--samples"], samples, 1, 1000000))
    return bad("--samples must be >= 1");
  if (v.count("--interval-ms") && !integer(v["--interval-ms"], interval, 0, 3600000))
    return bad("--interval-ms must be >= 0");
  if (v.count("--timeout-ms") && !integer(v["--timeout-ms"], c.response_timeout_ms, 10, 60000))
    return bad("--timeout-ms must be 10-60000");
  if (v.count("--retries") && !integer(v["--retries"], c.retries, 0, 10))
    return bad("--retries must be 0-10");
  if (v.count("--min-mm") && !number(v["--min-mm"], c.min_mm)) return bad("--min-mm must be a number (mm)");
  if (v.count("--max-mm") && !number(v["--max-mm"], c.max_mm)) return bad("--max-mm must be a number (mm)");
  if (const std::string e = c.validate(); !e.empty()) return bad(e);
  const bool json = args->has("--json");

  auto sensor = sensor::makeModbusSensor(c);
  QJsonArray out_samples, out_errors;
  const auto t0 = std::chrono::steady_clock::now();
  auto ms = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0)
        .count();
  };
  auto addError = [&](const sensor::Fault& f) {
    out_errors.append(
        QJsonObject{{QStringLiteral("t_ms"), static_cast<double>(ms())},
                    {QStringLiteral("kind"), QString::fromLatin1(sensor::faultKindName(f.kind))},
                    {QStringLiteral("message"), q(f.message)}});
    if (!json) std::cerr << "wirecal-cli: sensor read: " << f.message << "\n";
  };
  sensor::Fault f;
  if (!json)
    std::cout << "# " << c.endpoint() << ", function " << c.function << ", register " << c.address << ", "
              << sensor::dataTypeName(c.type) << " " << sensor::wordOrderName(c.order)
              << "\n# t_ms  length_mm  raw\n";
  int read = 0;
  bool fatal = false;
  for (int i = 0; i < samples && !fatal; ++i) {
    if (i > 0 && interval > 0) std::this_thread::sleep_for(std::chrono::milliseconds(interval));
    if (!sensor->isOpen() && !sensor->open(f)) {
      addError(f);
      // Nothing to read from: a missing device or refused connection will not answer the next sample.
      fatal = true;
      break;
    }
    const auto r = sensor->read(f);
    if (!r) {
      addError(f);
      continue;
    }
    // A NaN would be printed as null, and a length no wire can have is not a sample either.
    if (const sensor::Fault implausible = sensor::plausibilityFault(r->length_mm, c)) {
      addError(implausible);
      continue;
    }
    ++read;
    const double t = static_cast<double>(ms());
    out_samples.append(QJsonObject{{QStringLiteral("t_ms"), t},
                                   {QStringLiteral("length_mm"), r->length_mm},
                                   {QStringLiteral("raw"), q(r->rawHex())}});
    if (!json) {
      char line[128];
      std::snprintf(line, sizeof line, "%6.0f  %.3f  %s\n", t, r->length_mm, r->rawHex().c_str());
      std::cout << line << std::flush;
    }
  }
  if (json) {
    const QJsonObject root{{QStringLiteral("samples"), out_samples}, {QStringLiteral("errors"), out_errors}};
    std::cout << QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
  }
  return read == samples ? kOk : kFailed;
}

}  // namespace wirecal::cli
