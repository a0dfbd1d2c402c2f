#include "ui/wizard/SessionController.h"
#include "ui/wizard/CoreText.h"
#include "ui/wizard/Text.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QStandardPaths>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>

#include "report/Report.h"
#include "session/CsvExport.h"
#include "session/ResultJson.h"
#include "session/SessionFile.h"

namespace wirecal::ui {

namespace {

// The instructions a new session starts with, in the operator's language (stored as shown).
const char* const kDefaultInstructions[3] = {
    QT_TRANSLATE_NOOP("SessionController",
                      "Point 1: mount the cable exit at the upper position on the calibration tool's Z axis"),
    QT_TRANSLATE_NOOP("SessionController",
                      "Point 2: move the cable exit to the lower position on the calibration tool's Z axis"),
    QT_TRANSLATE_NOOP("SessionController",
                      "Point 3: move the cable exit to the position on the calibration tool's X axis"),
};

// The sensor settings as stored in the session (one preset object).
std::string configToJson(const sensor::SensorConfig& c) {
  const std::string doc = sensor::presetsToJson({c});
  const auto d = QJsonDocument::fromJson(QByteArray::fromStdString(doc)).object();
  const auto first = d[QLatin1String("presets")].toArray().first().toObject();
  return QJsonDocument(first).toJson(QJsonDocument::Compact).toStdString();
}

std::optional<sensor::SensorConfig> configFromJson(const std::string& json) {
  if (json.empty()) return std::nullopt;
  const std::string doc = R"({"schema":"wirecal.sensor-presets/1","presets":[)" + json + "]}";
  std::string error;
  const auto p = sensor::presetsFromJson(doc, &error);
  if (!p || p->empty()) return std::nullopt;
  return p->front();
}

}  // namespace

SessionController::SessionController(const QString& data_dir, QObject* parent, const QString& db_path)
    : QObject(parent), data_dir_(data_dir) {
  QDir().mkpath(data_dir_);
  const QString db = db_path.isEmpty() ? QDir(data_dir_).filePath(QStringLiteral("wirecal.sqlite")) : db_path;
  std::string error;
  store_ = store::Store::open(db.toStdString(), &error);
  if (!store_)
    store_error_ = tr("The session database cannot be used: %1. Sessions are saved as files in %2 instead.")
                       .arg(qs(error), data_dir_);
  config_ = *sensor::builtInPreset("generic-float32");
  newSession();
}

SessionController::~SessionController() {
  stopSensor();
  stopDemoSimulator();
}

// ---- sessions ----

void SessionController::newSession() {
  stopSensor();
  session_ = {};
  session_.id = session::newSessionId();
  session_.created = session::nowIso8601();
  // The default name in the operator's language, stored as shown (like the robots' names below).
  session_.name = tr("Calibration %1").arg(qs(session_.created.substr(0, 10))).toStdString();
  session_.status = "teaching";
  // Default names in the operator's language; the operator renames them on the Setup page.
  session_.robots = {{tr("Robot %1").arg(1).toStdString(), "abb"},
                     {tr("Robot %1").arg(2).toStdString(), "kuka"}};
  session_.reference = session_.robots.front().name;
  for (int k = 1; k <= 3; ++k)
    session_.points.push_back(
        {k, std::nullopt,
         QCoreApplication::translate("SessionController", kDefaultInstructions[k - 1]).toStdString()});
  read_only_ = false;
  deleted_.clear();
  result_.reset();
  plan_.reset();
  Q_EMIT sessionChanged();
  Q_EMIT solved();
}

bool SessionController::openSession(const QString& key, QString* error) {
  std::string e;
  auto s =
      store_ ? store_->loadSession(key.toStdString(), &e) : session::readSessionFile(key.toStdString(), &e);
  if (!s) {
    if (error) *error = qs(e);
    return false;
  }
  stopSensor();
  session_ = std::move(*s);
  if (session_.id.empty()) session_.id = session::newSessionId();
  if (const auto c = configFromJson(session_.sensor)) config_ = *c;
  deleted_.clear();
  result_.reset();
  plan_.reset();
  read_only_ = false;
  Q_EMIT sessionChanged();
  solveAsync();
  return true;
}

std::vector<SessionSummary> SessionController::listSessions() const {
  std::vector<SessionSummary> out;
  if (store_) {
    for (const auto& r : store_->listSessions())
      out.push_back({qs(r.id), qs(r.id), qs(r.name), qs(r.cell), qs(r.operator_name), qs(r.status),
                     qs(r.created), r.samples});
    return out;
  }
  const QDir dir(data_dir_);
  for (const QFileInfo& fi : dir.entryInfoList({QStringLiteral("*.wirecal.json")}, QDir::Files, QDir::Time)) {
    std::string e;
    const auto s = session::readSessionFile(fi.absoluteFilePath().toStdString(), &e);
    if (!s) continue;
    out.push_back({fi.absoluteFilePath(), qs(s->id), qs(s->name), qs(s->cell), qs(s->operator_name),
                   qs(s->status), qs(s->created), static_cast<int>(s->samples.size())});
  }
  return out;
}

bool SessionController::openReadOnly(const QString& key, QString* error) {
  if (!openSession(key, error)) return false;
  read_only_ = true;
  Q_EMIT sessionChanged();
  return true;
}

bool SessionController::reviseSession(const QString& key, QString* error) {
  if (!store_) return openSession(key, error);
  std::string e;
  const auto rev = store_->startRevision(key.toStdString(), &e);
  if (!rev) {
    if (error) *error = qs(e);
    return false;
  }
  return openSession(qs(rev->id), error);
}

std::vector<store::SessionRow> SessionController::history(const store::SessionFilter& filter) const {
  return store_ ? store_->listSessions(filter) : std::vector<store::SessionRow>{};
}

session::ResultComparison SessionController::compareSessions(const QString& a, const QString& b) const {
  session::ResultComparison none;
  std::optional<session::StoredResult> r[2];
  const QString ids[2] = {a, b};
  for (int i = 0; i < 2; ++i) {
    const auto rec = store_ ? store_->latestResult(ids[i].toStdString()) : std::nullopt;
    if (!rec) {
      calib::Message m;
      m.code = calib::MessageCode::CompareNotSolved;
      m.other = ids[i].toStdString();
      none.note_message = calib::composed(std::move(m));
      none.note = none.note_message.text;
      return none;
    }
    std::string error;
    r[i] = session::parseStoredResult(rec->json, &error);
    if (!r[i]) {
      none.note_message = calib::plainMessage(error);
      none.note = error;
      return none;
    }
  }
  return session::compareResults(*r[0], *r[1]);
}

std::vector<session::DriftSeries> SessionController::cellDrift(const QString& cell) const {
  if (!store_) return {};
  store::SessionFilter f;
  f.cell = cell.toStdString();
  std::vector<session::CellCalibration> list;
  for (const auto& row : store_->listSessions(f)) {
    if (!row.result_json) continue;
    if (auto r = session::parseStoredResult(*row.result_json, nullptr))
      list.push_back({row.id, row.name, row.created, std::move(*r)});
  }
  return session::cellDrift(std::move(list));
}

void SessionController::resolveStoredAsync(const QString& id) {
  resolve_ = {};
  resolve_.session_id = id;
  resolve_.current_software = QStringLiteral("WireCal ") + QStringLiteral(WIRECAL_VERSION);
  std::string error;
  const auto s = store_ ? store_->loadSession(id.toStdString(), &error) : std::nullopt;
  const auto rec = s ? store_->latestResult(id.toStdString()) : std::nullopt;
  const auto stored = rec ? session::parseStoredResult(rec->json, &error) : std::nullopt;
  const auto opts = rec ? session::optionsFromJson(rec->options_json, &error) : std::nullopt;
  const auto problem = s ? s->toProblem(s->reference) : std::nullopt;
  if (!s || !rec || !stored || !opts || !problem) {
    resolve_.error = !s     ? qs(error)
                     : !rec ? tr("This session has no stored result to compare with.")
                            : qs(error);
    Q_EMIT resolved();
    return;
  }
  resolve_.stored_software = qs(rec->software);
  resolve_.stored_created = qs(rec->created);
  resolve_.same_input = session::inputHash(*problem) == rec->input_hash;
  auto* watcher = new QFutureWatcher<session::ResultComparison>(this);
  connect(watcher, &QFutureWatcher<session::ResultComparison>::finished, this, [this, watcher, id] {
    watcher->deleteLater();
    if (resolve_.session_id != id) return;  // another re-solve was asked for meanwhile
    resolve_.comparison = watcher->result();
    Q_EMIT resolved();
  });
  watcher->setFuture(QtConcurrent::run([p = *problem, o = *opts, a = *stored] {
    const auto now = calib::solveCalibration(p, o);
    const auto b = session::parseStoredResult(session::resultToJson(now, p), nullptr);
    if (!b) return session::ResultComparison{};
    return session::compareResults(a, *b);
  }));
}

void SessionController::writeReportAsync(const QString& path, const QByteArray& snapshot_png) {
  report::ReportInput input;
  std::string error;
  if (store_) {
    auto in = report::inputFromStore(*store_, session_.id, &error);
    if (!in) {
      Q_EMIT reportWritten(path, qs(error));
      return;
    }
    input = std::move(*in);
  } else {
    input.session = session_;
    input.options = options();
  }
  input.snapshot_png = snapshot_png.toStdString();
  auto* watcher = new QFutureWatcher<report::ReportOutcome>(this);
  connect(watcher, &QFutureWatcher<report::ReportOutcome>::finished, this, [this, watcher, path] {
    watcher->deleteLater();
    const auto out = watcher->result();
    Q_EMIT reportWritten(path, out.ok ? QString() : qs(out.error));
  });
  watcher->setFuture(
      QtConcurrent::run([input, p = path.toStdString()] { return report::writeReport(input, p); }));
}

QString SessionController::sessionKey() const {
  if (store_) return qs(session_.id);
  return QDir(data_dir_).filePath(qs(session_.id) + QStringLiteral(".wirecal.json"));
}

void SessionController::autosave() {
  if (read_only_) return;
  session_.sensor = configToJson(config_);
  std::string error;
  if (store_) {
    // An exported session is not edited in place: the edit starts a revision linked to it.
    if (store_->hasExports(session_.id)) {
      const std::string old = session_.id;
      const auto rev = store_->startRevision(old, &error);
      if (!rev) {
        Q_EMIT message(tr("Could not start a revision: %1").arg(qs(error)));
        return;
      }
      session_.id = rev->id;
      session_.created = rev->created;
      session_.status = "teaching";
      Q_EMIT message(
          tr("Session %1 was exported: this change starts revision %2").arg(qs(old), qs(session_.id)));
    }
    if (!store_->saveSession(session_, &error))
      Q_EMIT message(tr("Could not save the session: %1").arg(qs(error)));
    return;
  }
  if (!session::writeSessionFile(sessionKey().toStdString(), session_, &error))
    Q_EMIT message(tr("Could not save the session: %1").arg(qs(error)));
}

void SessionController::changed(bool resolve) {
  autosave();
  Q_EMIT sessionChanged();
  if (resolve) solveAsync();
}

// ---- setup ----

void SessionController::setInfo(const QString& name, const QString& cell, const QString& op) {
  session_.name = name.toStdString();
  session_.cell = cell.toStdString();
  session_.operator_name = op.toStdString();
  changed(false);
}

void SessionController::setRobots(const std::vector<session::Robot>& robots, const QString& reference) {
  // Samples of a renamed robot follow it (robots are matched by position in the list).
  for (size_t i = 0; i < robots.size() && i < session_.robots.size(); ++i)
    if (robots[i].name != session_.robots[i].name)
      for (auto& s : session_.samples)
        if (s.robot == session_.robots[i].name) s.robot = robots[i].name;
  session_.robots = robots;
  session_.reference = reference.toStdString();
  changed();
}

void SessionController::setNominal(int point, const std::optional<geometry::Vec3>& n) {
  for (auto& p : session_.points)
    if (p.number == point) p.nominal_G_mm = n;
  changed();
}

QString SessionController::reference() const {
  if (!session_.reference.empty()) return qs(session_.reference);
  return session_.robots.empty() ? QString() : qs(session_.robots.front().name);
}

// ---- sensor ----

void SessionController::setSensorMode(SensorMode m) {
  mode_ = m;
  if (m == SensorMode::Manual) stopSensor();
}

void SessionController::setSensorConfig(const sensor::SensorConfig& c) {
  config_ = c;
  autosave();
}

void SessionController::startSensor() {
  stopSensor();
  if (mode_ == SensorMode::Manual) return;
  poller_ = std::make_unique<sensor::SensorPoller>(sensor::makeModbusSensor(config_), config_);
  poller_->subscribe([this](const sensor::SensorUpdate& u) {
    // From the poller's thread to the GUI thread; dropped if this object is gone.
    QMetaObject::invokeMethod(
        this,
        [this, st = u.status] {
          status_ = st;
          Q_EMIT sensorUpdated();
        },
        Qt::QueuedConnection);
  });
  poller_->start();
}

void SessionController::stopSensor() {
  if (!poller_) return;
  poller_->stop();
  poller_.reset();
  status_ = {};
  Q_EMIT sensorUpdated();
}

bool SessionController::sensorRunning() const {
  return poller_ && poller_->running();
}

void SessionController::noteMotion() {
  if (poller_) poller_->noteMotion();
}

// ---- demo ----

bool SessionController::startDemo(QString* error) {
  stopSensor();
  stopDemoSimulator();
  demo_ = sensor::makeDemoCell(1);
  demo_dir_ = std::make_unique<QTemporaryDir>();
  const QString scene = demo_dir_->filePath(QStringLiteral("demo-scene.json"));
  {
    QFile f(scene);
    if (!f.open(QIODevice::WriteOnly) ||
        f.write(QByteArray::fromStdString(sensor::sceneToJson(demo_->scene))) < 0) {
      if (error) *error = tr("cannot write the demo scene to %1").arg(scene);
      return false;
    }
  }
  sim_port_ = 0;
  if (!restartDemoSimulator(error)) return false;
  session_ = {};
  session_.id = session::newSessionId();
  session_.created = session::nowIso8601();
  session_.name = "Demo " + session_.created.substr(0, 16);
  session_.cell = "Demo cell";
  session_.operator_name = "Demo";
  session_.status = "teaching";
  for (size_t r = 0; r < demo_->scene.robots.size(); ++r)
    session_.robots.push_back({demo_->scene.robots[r].name, demo_->brands[r]});
  session_.reference = session_.robots.front().name;
  for (int k = 1; k <= 3; ++k) {
    const auto& n = demo_->nominal_G_mm[static_cast<size_t>(k - 1)];
    session_.points.push_back(
        {k, geometry::Vec3(n[0], n[1], n[2]),
         QCoreApplication::translate("SessionController", kDefaultInstructions[k - 1]).toStdString()});
  }
  deleted_.clear();
  demo_next_.clear();
  result_.reset();
  plan_.reset();
  read_only_ = false;
  mode_ = SensorMode::Demo;
  config_ = *sensor::builtInPreset("wirecal-sim");
  config_.port = sim_port_;
  config_.name = "demo simulator";
  autosave();
  startSensor();
  Q_EMIT sessionChanged();
  Q_EMIT solved();
  return true;
}

bool SessionController::demoRunning() const {
  return sim_ && sim_->state() == QProcess::Running;
}

void SessionController::stopDemoSimulator() {
  if (!sim_) return;
  sim_->terminate();
  if (!sim_->waitForFinished(2000)) sim_->kill();
  sim_->waitForFinished(1000);
  sim_.reset();
}

bool SessionController::restartDemoSimulator(QString* error) {
  if (!demo_dir_) {
    if (error) *error = tr("the demo is not running");
    return false;
  }
  stopDemoSimulator();
  QString program =
      QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("wirecal-sensor-sim"));
  if (!QFileInfo::exists(program)) {
    const QString found = QStandardPaths::findExecutable(QStringLiteral("wirecal-sensor-sim"));
    if (!found.isEmpty()) program = found;
  }
  if (const QByteArray env = qgetenv("WIRECAL_SENSOR_SIM"); !env.isEmpty())
    program = QString::fromLocal8Bit(env);
  sim_ = std::make_unique<QProcess>();
  sim_->setProcessChannelMode(QProcess::SeparateChannels);
  sim_->start(program, {QStringLiteral("--tcp"), QStringLiteral("127.0.0.1:%1").arg(sim_port_),
                        QStringLiteral("--scene"), demo_dir_->filePath(QStringLiteral("demo-scene.json")),
                        QStringLiteral("--seed"), QStringLiteral("7"), QStringLiteral("--exit-with-parent")});
  if (!sim_->waitForStarted(3000)) {
    if (error) *error = tr("cannot start the sensor simulator %1: %2").arg(program, sim_->errorString());
    sim_.reset();
    return false;
  }
  QByteArray out;
  QElapsedTimer t;
  t.start();
  while (!out.contains('\n') && t.elapsed() < 5000 && sim_->waitForReadyRead(200))
    out += sim_->readAllStandardOutput();
  const QString line = QString::fromUtf8(out);
  const int colon = line.lastIndexOf(QLatin1Char(':'), line.indexOf(QLatin1String(" (unit")));
  const int port = line.mid(colon + 1, line.indexOf(QLatin1String(" (unit")) - colon - 1).toInt();
  if (port <= 0) {
    if (error)
      *error =
          tr("the sensor simulator did not start: %1").arg(QString::fromUtf8(sim_->readAllStandardError()));
    stopDemoSimulator();
    return false;
  }
  sim_port_ = port;
  return true;
}

std::optional<geometry::Vec3> SessionController::nextDemoPose(const std::string& robot, int point,
                                                              QString* error) {
  if (!demo_) {
    if (error) *error = tr("the demo is not running");
    return std::nullopt;
  }
  int r = -1;
  for (size_t i = 0; i < demo_->scene.robots.size(); ++i)
    if (demo_->scene.robots[i].name == robot) r = static_cast<int>(i);
  if (r < 0 || point < 1 || point > 3) {
    if (error) *error = tr("robot %1 is not part of the demo cell").arg(qs(robot));
    return std::nullopt;
  }
  int& j = demo_next_[{robot, point}];
  const auto tcp = demo_->teachPose(r, point - 1, j++);
  std::string e;
  if (!sensor::writeSimPose("127.0.0.1", sim_port_, 1, r + 1, point, tcp, &e)) {
    if (error) *error = qs(e);
    return std::nullopt;
  }
  noteMotion();
  return geometry::Vec3(tcp[0], tcp[1], tcp[2]);
}

// ---- teaching ----

std::vector<const session::Sample*> SessionController::samples(const std::string& robot, int point) const {
  std::vector<const session::Sample*> out;
  for (const auto& s : session_.samples)
    if (s.robot == robot && s.point == point) out.push_back(&s);
  std::sort(out.begin(), out.end(), [](auto* a, auto* b) { return a->sample < b->sample; });
  return out;
}

CaptureOutcome SessionController::capture(const std::string& robot, int point, const geometry::Vec3& tcp,
                                          std::optional<double> manual_length, bool validation) {
  CaptureOutcome o;
  if (read_only_) {
    o.message = tr("This session is open read-only: start a new revision to add samples.");
    return o;
  }
  if (!session_.findRobot(robot)) {
    o.message = tr("Unknown robot %1.").arg(qs(robot));
    return o;
  }
  if (!tcp.allFinite()) {
    o.message = tr("Enter the TCP position (X, Y, Z in mm) from the pendant first.");
    return o;
  }
  session::Sample s;
  s.robot = robot;
  s.point = point;
  s.tcp_mm = tcp;
  s.validation = validation;
  s.timestamp = session::nowIso8601();
  if (mode_ == SensorMode::Manual || manual_length) {
    if (!manual_length || !(*manual_length > 0)) {
      o.message = tr("Enter the wire length in mm.");
      return o;
    }
    s.wire_length_mm = *manual_length;
  } else {
    if (!poller_) {
      o.message = tr("The sensor is not connected: go back to Setup and test the connection.");
      return o;
    }
    const sensor::Capture c = poller_->capture(true);
    if (!c.ok) {
      o.message = captureText(c);
      return o;
    }
    if (!(c.length_mm > 0)) {
      // A wire length is positive: the sensor's offset or scale is wrong, or the wire is not drawn.
      o.message = tr("The sensor reads %1 mm, but a wire length is greater than 0 mm: check the sensor's "
                     "scale and offset in Setup, or draw the wire out.")
                      .arg(QLocale().toString(c.length_mm, 'f', 2));
      return o;
    }
    s.wire_length_mm = c.length_mm;
    s.raw = c.reading.rawHex();
  }
  int next = 1;
  for (const auto& x : session_.samples)
    if (x.robot == robot && x.point == point) next = std::max(next, x.sample + 1);
  s.sample = next;
  session_.samples.push_back(s);
  o.ok = true;
  o.sample = next;
  o.message = tr("Captured sample %1 of point %2 for %3: %4 mm")
                  .arg(next)
                  .arg(point)
                  .arg(qs(robot))
                  .arg(QString::number(s.wire_length_mm, 'f', 2));
  changed();
  return o;
}

void SessionController::setSampleEnabled(const std::string& robot, int point, int sample, bool enabled,
                                         const QString& reason) {
  for (auto& s : session_.samples)
    if (s.robot == robot && s.point == point && s.sample == sample) {
      s.enabled = enabled;
      s.reason = enabled ? std::string() : reason.toStdString();
    }
  changed();
}

bool SessionController::deleteSample(const std::string& robot, int point, int sample) {
  const auto it = std::find_if(
      session_.samples.begin(), session_.samples.end(),
      [&](const session::Sample& s) { return s.robot == robot && s.point == point && s.sample == sample; });
  if (it == session_.samples.end()) return false;
  deleted_.push_back(*it);
  session_.samples.erase(it);
  changed();
  return true;
}

bool SessionController::undoDelete() {
  if (deleted_.empty()) return false;
  session_.samples.push_back(deleted_.back());
  deleted_.pop_back();
  changed();
  return true;
}

// ---- results ----

void SessionController::setPointOfUse(const std::optional<geometry::Vec3>& p) {
  point_of_use_ = p;
  solveAsync();
}

calib::CalibrationOptions SessionController::options() const {
  calib::CalibrationOptions o;
  o.point_of_use_mm = point_of_use_;
  return o;
}

void SessionController::solveAsync() {
  if (solving_) {
    solve_again_ = true;
    return;
  }
  auto problem = session_.toProblem(reference().toStdString());
  if (!problem) return;
  solving_ = true;
  const calib::CalibrationOptions o = options();
  struct Out {
    std::shared_ptr<const calib::CalibrationResult> result;
    std::shared_ptr<const calib::Plan> plan;
    bool partial = false;
    std::string json, input_hash;  // the result document and what it was computed from (complete solves)
    calib::CalibrationOptions options;
  };
  auto* watcher = new QFutureWatcher<Out>(this);
  connect(watcher, &QFutureWatcher<Out>::finished, this, [this, watcher] {
    const Out out = watcher->result();
    watcher->deleteLater();
    result_ = out.result;
    plan_ = out.plan;
    partial_ = out.partial;
    // Every complete result is committed with what produced it (once per distinct input).
    if (store_ && !out.partial && out.result && out.result->ok() && !read_only_) {
      const auto last = store_->latestResult(session_.id);
      if (!last || last->input_hash != out.input_hash) {
        std::string error;
        store::ResultRecord record;
        record.method = calib::frameMethodName(out.result->frame_method);
        record.options_json = session::optionsToJson(out.options);
        record.software = std::string("WireCal ") + WIRECAL_VERSION;
        record.input_hash = out.input_hash;
        record.json = out.json;
        if (!store_->recordResult(session_.id, record, &error))
          Q_EMIT message(tr("Could not record the result: %1").arg(qs(error)));
      }
    }
    solving_ = false;
    Q_EMIT solved();
    if (solve_again_) {
      solve_again_ = false;
      solveAsync();
    }
  });
  watcher->setFuture(QtConcurrent::run([p = *problem, o]() {
    Out out;
    out.options = o;
    if (calib::validateProblem(p).empty()) {
      out.result = std::make_shared<const calib::CalibrationResult>(calib::solveCalibration(p, o));
      out.json = session::resultToJson(*out.result, p);
      out.input_hash = session::inputHash(p);
    } else {
      // Still teaching: every point with enough samples, for the residuals and the 3D view.
      out.result = std::make_shared<const calib::CalibrationResult>(calib::fitAvailablePoints(p, o));
      out.partial = true;
    }
    out.plan = std::make_shared<const calib::Plan>(calib::plan(p, o));
    return out;
  }));
}

session::SceneData SessionController::scene() const {
  // While teaching, the partial result holds the point fits made so far.
  return session::buildScene(session_, reference().toStdString(), result_.get());
}

// ---- export ----

exporters::ExportResult SessionController::exportText(const std::string& robot,
                                                      const exporters::ExportTarget& target,
                                                      exporters::Format format, QString* error) const {
  exporters::ExportResult r;
  if (!result_ || !result_->ok()) {
    if (error) *error = tr("Solve the calibration first (Review page).");
    return r;
  }
  const auto sel = exporters::selectTransform(*result_, robot, target, format);
  if (!sel.ok) {
    if (error) *error = messageText(sel.error_message);
    return r;
  }
  exporters::ExportMeta meta = sel.meta;
  meta.source = "session " + session_.name + " (" + session_.id + "), cell " + session_.cell + ", operator " +
                session_.operator_name;
  meta.software = std::string("WireCal ") + WIRECAL_VERSION;
  r = exporters::exportTransform(sel.T, format, meta);
  if (!r.ok && error) *error = qs(r.error);
  return r;
}

void SessionController::recordExport(const QString& format, const QString& text, const QString& where) {
  std::string error;
  if (store_) {
    store::ExportRecord record;
    record.format = format.toStdString();
    record.text = text.toStdString();
    record.operator_name = session_.operator_name;
    if (!store_->saveSession(session_, &error) || !store_->recordExport(session_.id, record, &error))
      Q_EMIT message(tr("Could not record the export: %1").arg(qs(error)));
  }
  session_.status = "exported";
  if (!store_) autosave();
  Q_EMIT message(tr("Exported %1 (%2)").arg(format, where));
}

}  // namespace wirecal::ui
