#include "sensor/SimServer.h"

#include <arpa/inet.h>
#include <modbus/modbus.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>

namespace wirecal::sensor {

// ---- scene ----------------------------------------------------------------------------------------

double SimScene::length(int robot, int point, const std::array<double, 3>& tcp) const {
  if (robot < 0 || robot >= static_cast<int>(robots.size()) || point < 0 ||
      point >= static_cast<int>(points_world_mm.size()))
    return std::numeric_limits<double>::quiet_NaN();
  const Matrix4& T = robots[static_cast<size_t>(robot)].T_world_robot;
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double w = T[i][0] * tcp[0] + T[i][1] * tcp[1] + T[i][2] * tcp[2] + T[i][3];
    const double diff = w - points_world_mm[static_cast<size_t>(point)][static_cast<size_t>(i)];
    d2 += diff * diff;
  }
  return std::sqrt(d2) - wire_offset_mm;
}

namespace {
constexpr const char* kSceneSchema = "wirecal.scene/1";

bool readVector(const QJsonValue& v, size_t n, double* out) {
  if (!v.isArray() || static_cast<size_t>(v.toArray().size()) != n) return false;
  const QJsonArray a = v.toArray();
  for (size_t i = 0; i < n; ++i) {
    if (!a[static_cast<qsizetype>(i)].isDouble()) return false;
    out[i] = a[static_cast<qsizetype>(i)].toDouble();
  }
  return true;
}
}  // namespace

std::optional<SimScene> sceneFromJson(const std::string& json, std::string* error) {
  auto fail = [error](const std::string& m) -> std::optional<SimScene> {
    if (error) *error = "scene: " + m;
    return std::nullopt;
  };
  QJsonParseError pe;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(json), &pe);
  if (doc.isNull()) return fail("not JSON (" + pe.errorString().toStdString() + ")");
  const QJsonObject root = doc.object();
  if (root[QLatin1String("schema")].toString() != QLatin1String(kSceneSchema))
    return fail(std::string("schema is not ") + kSceneSchema);
  SimScene s;
  const QJsonArray robots = root[QLatin1String("robots")].toArray();
  if (robots.isEmpty()) return fail("no robots");
  for (qsizetype r = 0; r < robots.size(); ++r) {
    const QJsonObject o = robots[r].toObject();
    SimRobot robot;
    robot.name = o[QLatin1String("name")].toString().toStdString();
    const QJsonArray rows = o[QLatin1String("T_world_robot")].toArray();
    if (rows.size() != 4) return fail("robot " + std::to_string(r + 1) + ": T_world_robot must be 4x4");
    for (int i = 0; i < 4; ++i)
      if (!readVector(rows[i], 4, robot.T_world_robot[static_cast<size_t>(i)].data()))
        return fail("robot " + std::to_string(r + 1) + ": T_world_robot row " + std::to_string(i + 1) +
                    " must be 4 numbers");
    s.robots.push_back(robot);
  }
  const QJsonArray pts = root[QLatin1String("points_world_mm")].toArray();
  if (pts.isEmpty()) return fail("no points_world_mm");
  for (qsizetype p = 0; p < pts.size(); ++p) {
    std::array<double, 3> q{};
    if (!readVector(pts[p], 3, q.data()))
      return fail("point " + std::to_string(p + 1) + " must be [x, y, z]");
    s.points_world_mm.push_back(q);
  }
  if (root.contains(QLatin1String("wire_offset_mm")))
    s.wire_offset_mm = root[QLatin1String("wire_offset_mm")].toDouble();
  if (root.contains(QLatin1String("noise_mm"))) s.noise_mm = root[QLatin1String("noise_mm")].toDouble();
  return s;
}

std::string sceneToJson(const SimScene& s) {
  QJsonObject root;
  root[QLatin1String("schema")] = QString::fromLatin1(kSceneSchema);
  QJsonArray robots;
  for (const auto& r : s.robots) {
    QJsonArray rows;
    for (const auto& row : r.T_world_robot)
      rows.append(QJsonArray{row[0], row[1], row[2], row[3]});
    robots.append(QJsonObject{{QStringLiteral("name"), QString::fromStdString(r.name)},
                              {QStringLiteral("T_world_robot"), rows}});
  }
  root[QLatin1String("robots")] = robots;
  QJsonArray pts;
  for (const auto& p : s.points_world_mm)
    pts.append(QJsonArray{p[0], p[1], p[2]});
  root[QLatin1String("points_world_mm")] = pts;
  root[QLatin1String("wire_offset_mm")] = s.wire_offset_mm;
  if (s.noise_mm >= 0) root[QLatin1String("noise_mm")] = s.noise_mm;
  return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

// ---- faults ---------------------------------------------------------------------------------------

const char* simFaultName(SimFaultKind k) {
  switch (k) {
    case SimFaultKind::Timeout:
      return "timeout";
    case SimFaultKind::Crc:
      return "crc";
    case SimFaultKind::Stale:
      return "stale";
    case SimFaultKind::Disconnect:
      return "disconnect";
    case SimFaultKind::WrongSlave:
      return "wrong-slave";
    case SimFaultKind::Exception:
      return "exception";
  }
  return "?";
}

std::optional<SimFaultKind> simFaultFromString(const std::string& s) {
  for (auto k : {SimFaultKind::Timeout, SimFaultKind::Crc, SimFaultKind::Stale, SimFaultKind::Disconnect,
                 SimFaultKind::WrongSlave, SimFaultKind::Exception})
    if (s == simFaultName(k)) return k;
  return std::nullopt;
}

std::optional<SimFault> parseSimFault(const std::string& spec, std::string* error) {
  auto fail = [&](const std::string& m) -> std::optional<SimFault> {
    if (error) *error = "--fault " + spec + ": " + m;
    return std::nullopt;
  };
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t colon = spec.find(':', start);
    parts.push_back(spec.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  const auto kind = simFaultFromString(parts[0]);
  if (!kind) return fail("unknown fault (use timeout, crc, stale, disconnect, wrong-slave or exception)");
  SimFault f;
  f.kind = *kind;
  for (size_t i = 1; i < parts.size(); ++i) {
    const size_t eq = parts[i].find('=');
    if (eq == std::string::npos) return fail("expected key=value, got '" + parts[i] + "'");
    const std::string key = parts[i].substr(0, eq), value = parts[i].substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0' || !std::isfinite(v)) return fail("'" + value + "' is not a number");
    if (key == "rate") {
      if (v < 0 || v > 1) return fail("rate must be in 0-1");
      f.rate = v;
    } else if (key == "at") {
      if (v < 0) return fail("at must be >= 0 s");
      f.at_s = v;
    } else if (key == "for") {
      if (v <= 0) return fail("for must be > 0 s");
      f.for_s = v;
    } else {
      return fail("unknown key '" + key + "' (use rate, at, for)");
    }
  }
  if (f.rate == 0 && f.at_s < 0) f.at_s = 0;  // a bare fault is on from the start
  return f;
}

// ---- server ---------------------------------------------------------------------------------------

namespace {
constexpr int kHoldingCount = 32;
constexpr int kInputCount = 2;
constexpr int kRegPoint = 10, kRegRobot = 11, kRegTcp = 12;
}  // namespace

struct SimServer::Impl {
  SimOptions o;
  mutable std::mutex m;
  std::atomic<bool> stopping{false};
  std::thread thread;
  modbus_t* ctx = nullptr;
  modbus_mapping_t* map = nullptr;
  int listen_fd = -1;
  int bound_port = 0;
  std::vector<int> clients;
  std::mt19937 rng;
  std::chrono::steady_clock::time_point t0;
  // State shared with the API (under m).
  double length = 0;
  bool runtime_fault[6] = {};
  int robot = 0, point = 0;  // 1-based, 0 = none
  std::array<double, 3> tcp{};
  SimStats stats;

  explicit Impl(SimOptions opt) : o(std::move(opt)), rng(o.seed), length(o.length_mm) {}

  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  bool windowActive(SimFaultKind k) const {
    const double t = seconds();
    for (const auto& f : o.faults)
      if (f.kind == k && f.at_s >= 0 && t >= f.at_s && (f.for_s <= 0 || t < f.at_s + f.for_s)) return true;
    return runtime_fault[static_cast<int>(k)];
  }

  bool active(SimFaultKind k) {
    if (windowActive(k)) return true;
    for (const auto& f : o.faults)
      if (f.kind == k && f.rate > 0 && std::uniform_real_distribution<double>(0, 1)(rng) < f.rate)
        return true;
    return false;
  }

  double trueLengthLocked() const {
    if (o.scene && robot > 0 && point > 0) {
      const double l = o.scene->length(robot - 1, point - 1, tcp);
      if (std::isfinite(l)) return l;
    }
    return length;
  }

  double noise() const { return o.scene && o.scene->noise_mm >= 0 ? o.scene->noise_mm : o.noise_mm; }

  void refreshValueRegisters() {
    double l = trueLengthLocked();
    if (noise() > 0) l += std::normal_distribution<double>(0, noise())(rng);
    const auto f = encodeRegisters(l, DataType::Float32, WordOrder::ABCD);
    map->tab_registers[0] = f[0];
    map->tab_registers[1] = f[1];
    const auto c = encodeRegisters(std::max(0.0, l / 0.01), DataType::U32, WordOrder::ABCD);
    map->tab_input_registers[0] = c[0];
    map->tab_input_registers[1] = c[1];
  }

  void readSceneRegisters() {
    point = map->tab_registers[kRegPoint];
    robot = map->tab_registers[kRegRobot];
    for (int i = 0; i < 3; ++i)
      tcp[static_cast<size_t>(i)] =
          decodeRegisters(std::span<const uint16_t>(map->tab_registers + kRegTcp + 2 * i, 2),
                          DataType::Float32, WordOrder::ABCD);
  }

  void writeSceneRegisters() {
    map->tab_registers[kRegPoint] = static_cast<uint16_t>(point);
    map->tab_registers[kRegRobot] = static_cast<uint16_t>(robot);
    for (int i = 0; i < 3; ++i) {
      const auto w = encodeRegisters(tcp[static_cast<size_t>(i)], DataType::Float32, WordOrder::ABCD);
      map->tab_registers[kRegTcp + 2 * i] = w[0];
      map->tab_registers[kRegTcp + 2 * i + 1] = w[1];
    }
  }

  // A hand-made reply to a read request: wrong unit id, corrupted CRC (RTU) or malformed (TCP).
  void sendCrafted(const uint8_t* q, int header, bool wrong_slave, bool corrupt) {
    const int fc = q[header];
    const int addr = (q[header + 1] << 8) | q[header + 2];
    int count = (q[header + 3] << 8) | q[header + 4];
    const int nb = fc == 4 ? kInputCount : kHoldingCount;
    if (addr + count > nb || count < 1) return;
    const uint16_t* tab = fc == 4 ? map->tab_input_registers : map->tab_registers;
    const bool tcp_mode = o.transport == Transport::Tcp;
    if (corrupt && tcp_mode) count -= 1;  // a reply one register short: malformed
    std::vector<uint8_t> pdu = {static_cast<uint8_t>(fc), static_cast<uint8_t>(2 * count)};
    for (int i = 0; i < count; ++i) {
      pdu.push_back(static_cast<uint8_t>(tab[addr + i] >> 8));
      pdu.push_back(static_cast<uint8_t>(tab[addr + i] & 0xFF));
    }
    const uint8_t unit = static_cast<uint8_t>(q[header - 1] + (wrong_slave ? 1 : 0));
    std::vector<uint8_t> adu;
    if (tcp_mode) {
      const size_t len = pdu.size() + 1;
      adu = {q[0], q[1], 0, 0, static_cast<uint8_t>(len >> 8), static_cast<uint8_t>(len & 0xFF), unit};
      adu.insert(adu.end(), pdu.begin(), pdu.end());
    } else {
      adu.push_back(unit);
      adu.insert(adu.end(), pdu.begin(), pdu.end());
      uint16_t crc = crc16(adu);
      if (corrupt) crc ^= 0x5A5A;
      adu.push_back(static_cast<uint8_t>(crc & 0xFF));
      adu.push_back(static_cast<uint8_t>(crc >> 8));
    }
    const int fd = modbus_get_socket(ctx);
    if (tcp_mode) {
      (void)!::send(fd, adu.data(), adu.size(), MSG_NOSIGNAL);
    } else {
      (void)!::write(fd, adu.data(), adu.size());
    }
  }

  // Returns false when the client connection should be closed.
  bool handle(uint8_t* q, int len) {
    std::lock_guard lock(m);
    const int header = modbus_get_header_length(ctx);
    const int unit = q[header - 1];
    const int fc = q[header];
    ++stats.requests;
    const bool tcp_mode = o.transport == Transport::Tcp;
    if (unit != o.unit && !(tcp_mode && (unit == 0 || unit == 255))) return true;  // not addressed to us
    const bool is_read = fc == 3 || fc == 4;
    if (is_read) {
      ++stats.reads;
      if (!active(SimFaultKind::Stale)) refreshValueRegisters();
      if (active(SimFaultKind::Timeout) || windowActive(SimFaultKind::Disconnect)) {
        ++stats.faults_injected;
        return true;
      }
      if (active(SimFaultKind::Disconnect)) {
        ++stats.faults_injected;
        return !tcp_mode;  // TCP: drop this connection; RTU: silence
      }
      if (active(SimFaultKind::Exception)) {
        ++stats.faults_injected;
        modbus_reply_exception(ctx, q, MODBUS_EXCEPTION_SLAVE_OR_SERVER_FAILURE);
        return true;
      }
      const bool wrong = active(SimFaultKind::WrongSlave);
      const bool crc = active(SimFaultKind::Crc);
      if (wrong || crc) {
        ++stats.faults_injected;
        sendCrafted(q, header, wrong, crc);
        return true;
      }
    }
    if (modbus_reply(ctx, q, len, map) == -1) return tcp_mode ? errno != ECONNRESET && errno != EPIPE : true;
    if (fc == 6 || fc == 16) {
      ++stats.writes;
      readSceneRegisters();
    }
    return true;
  }

  bool listenTcp(std::string* error) {
    addrinfo hints{}, *res = nullptr;
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_STREAM;
    hints.ai_flags = AI_PASSIVE;
    const std::string port = std::to_string(bound_port ? bound_port : o.port);
    if (getaddrinfo(o.host.c_str(), port.c_str(), &hints, &res) != 0 || !res) {
      if (error) *error = "cannot resolve " + o.host;
      return false;
    }
    listen_fd = ::socket(res->ai_family, res->ai_socktype | SOCK_CLOEXEC, 0);
    const int yes = 1;
    setsockopt(listen_fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (listen_fd < 0 || ::bind(listen_fd, res->ai_addr, res->ai_addrlen) != 0 ||
        ::listen(listen_fd, 8) != 0) {
      if (error) *error = "cannot listen on " + o.host + ":" + port + ": " + std::strerror(errno);
      if (listen_fd >= 0) ::close(listen_fd);
      listen_fd = -1;
      freeaddrinfo(res);
      return false;
    }
    freeaddrinfo(res);
    sockaddr_in a{};
    socklen_t alen = sizeof a;
    getsockname(listen_fd, reinterpret_cast<sockaddr*>(&a), &alen);
    bound_port = ntohs(a.sin_port);
    return true;
  }

  void closeClients() {
    for (int c : clients)
      ::close(c);
    clients.clear();
    std::lock_guard lock(m);
    stats.clients = 0;
  }

  void runTcp() {
    uint8_t q[MODBUS_TCP_MAX_ADU_LENGTH];
    while (!stopping) {
      bool down;
      {
        std::lock_guard lock(m);
        down = windowActive(SimFaultKind::Disconnect);
      }
      if (down && listen_fd >= 0) {
        closeClients();
        ::close(listen_fd);
        listen_fd = -1;
      } else if (!down && listen_fd < 0) {
        listenTcp(nullptr);
      }
      fd_set rd;
      FD_ZERO(&rd);
      int maxfd = -1;
      if (listen_fd >= 0) {
        FD_SET(listen_fd, &rd);
        maxfd = listen_fd;
      }
      for (int c : clients) {
        FD_SET(c, &rd);
        maxfd = std::max(maxfd, c);
      }
      timeval tv{0, 50000};
      const int rc = ::select(maxfd + 1, &rd, nullptr, nullptr, &tv);
      if (rc <= 0) continue;
      if (listen_fd >= 0 && FD_ISSET(listen_fd, &rd)) {
        const int c = ::accept4(listen_fd, nullptr, nullptr, SOCK_CLOEXEC);
        if (c >= 0) {
          clients.push_back(c);
          std::lock_guard lock(m);
          stats.clients = static_cast<int>(clients.size());
        }
      }
      for (size_t i = 0; i < clients.size();) {
        const int c = clients[i];
        bool keep = true;
        if (FD_ISSET(c, &rd)) {
          modbus_set_socket(ctx, c);
          const int n = modbus_receive(ctx, q);
          if (n == -1) {
            keep = false;
          } else if (n > 0) {
            keep = handle(q, n);
          }
        }
        if (keep) {
          ++i;
        } else {
          ::close(c);
          clients.erase(clients.begin() + static_cast<std::ptrdiff_t>(i));
          std::lock_guard lock(m);
          stats.clients = static_cast<int>(clients.size());
        }
      }
    }
    closeClients();
  }

  void runRtu() {
    uint8_t q[MODBUS_RTU_MAX_ADU_LENGTH];
    const int fd = modbus_get_socket(ctx);
    while (!stopping) {
      fd_set rd;
      FD_ZERO(&rd);
      FD_SET(fd, &rd);
      timeval tv{0, 50000};
      if (::select(fd + 1, &rd, nullptr, nullptr, &tv) <= 0) continue;
      const int n = modbus_receive(ctx, q);
      if (n > 0) {
        handle(q, n);
      } else if (n == -1) {
        modbus_flush(ctx);  // a garbled request: discard and listen again
      }
    }
  }
};

SimServer::SimServer(SimOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

SimServer::~SimServer() {
  stop();
}

bool SimServer::start(std::string* error) {
  Impl& s = *impl_;
  if (s.thread.joinable()) return true;
  s.map = modbus_mapping_new(0, 0, kHoldingCount, kInputCount);
  if (!s.map) {
    if (error) *error = "out of memory";
    return false;
  }
  if (s.o.transport == Transport::Tcp) {
    if (!s.listenTcp(error)) return false;
    s.ctx = modbus_new_tcp("127.0.0.1", s.bound_port);
  } else {
    s.ctx = modbus_new_rtu(s.o.device.c_str(), s.o.baud, s.o.parity, s.o.data_bits, s.o.stop_bits);
    if (!s.ctx) {
      if (error) *error = "cannot use serial device " + s.o.device + ": " + modbus_strerror(errno);
      return false;
    }
    modbus_set_slave(s.ctx, s.o.unit);
    if (modbus_connect(s.ctx) == -1) {
      if (error) *error = "cannot open serial device " + s.o.device + ": " + modbus_strerror(errno);
      modbus_free(s.ctx);
      s.ctx = nullptr;
      return false;
    }
  }
  if (!s.ctx) {
    if (error) *error = "cannot create the Modbus context";
    return false;
  }
  s.t0 = std::chrono::steady_clock::now();
  {
    std::lock_guard lock(s.m);
    s.refreshValueRegisters();
    s.writeSceneRegisters();
  }
  s.stopping = false;
  if (s.o.transport == Transport::Tcp) {
    s.thread = std::thread([&s] { s.runTcp(); });
  } else {
    s.thread = std::thread([&s] { s.runRtu(); });
  }
  return true;
}

void SimServer::stop() {
  Impl& s = *impl_;
  s.stopping = true;
  if (s.thread.joinable()) s.thread.join();
  if (s.listen_fd >= 0) ::close(s.listen_fd);
  s.listen_fd = -1;
  if (s.ctx) {
    if (s.o.transport == Transport::Rtu) modbus_close(s.ctx);
    modbus_free(s.ctx);
    s.ctx = nullptr;
  }
  if (s.map) modbus_mapping_free(s.map);
  s.map = nullptr;
}

int SimServer::port() const {
  return impl_->bound_port;
}

void SimServer::setLength(double mm) {
  std::lock_guard lock(impl_->m);
  impl_->length = mm;
}

void SimServer::setFault(SimFaultKind kind, bool on) {
  std::lock_guard lock(impl_->m);
  impl_->runtime_fault[static_cast<int>(kind)] = on;
}

void SimServer::setPose(int robot, int point, const std::array<double, 3>& tcp) {
  std::lock_guard lock(impl_->m);
  impl_->robot = robot;
  impl_->point = point;
  impl_->tcp = tcp;
  if (impl_->map) impl_->writeSceneRegisters();
}

double SimServer::trueLength() const {
  std::lock_guard lock(impl_->m);
  return impl_->trueLengthLocked();
}

SimStats SimServer::stats() const {
  std::lock_guard lock(impl_->m);
  return impl_->stats;
}

}  // namespace wirecal::sensor
