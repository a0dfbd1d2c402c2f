#include "session/SessionFile.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QStringDecoder>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>
#include <tuple>

#include "session/AtomicFile.h"
#include "session/CsvTable.h"
#include "session/SampleChecks.h"

namespace wirecal::session {

namespace {

constexpr const char* kSchema = "wirecal.session/1";

// Qt decodes UTF-8 dropping a byte order mark (U+FEFF) at the start of a string, in QString::fromUtf8
// and in QJsonDocument's parser alike, so a name starting with one lost it and could then clash with
// another. Strings are decoded keeping it, and the JSON text spells it as the escape \ufeff, which the
// parser keeps.
QString q(const std::string& s) {
  QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::ConvertInitialBom);
  return utf8(QByteArrayView(s.data(), static_cast<qsizetype>(s.size())));
}
// Qt's JSON parser drops a raw U+FEFF at the start of a string (a key keeps its place in the object's
// order as if it were there), but keeps the escape \ufeff: JSON text is parsed and written with the
// escape. U+FEFF occurs only inside strings in JSON.
QByteArray bomsEscaped(QByteArray json) {
  return json.replace("\xEF\xBB\xBF", "\\ufeff");
}
std::string text(const QJsonDocument& d, QJsonDocument::JsonFormat format) {
  return bomsEscaped(d.toJson(format)).toStdString();
}
std::string s(const QJsonValue& v) {
  return v.toString().toStdString();
}
QJsonArray vec(const Vec3& v) {
  return QJsonArray{v.x(), v.y(), v.z()};
}
QLatin1String k(const char* key) {
  return QLatin1String(key);
}

}  // namespace

std::string nowIso8601() {
  return QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
}

std::string newSessionId() {
  const QString t = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  const quint32 r = QRandomGenerator::global()->generate() & 0xFFFF;
  return (t + QStringLiteral("-%1").arg(r, 4, 16, QLatin1Char('0'))).toStdString();
}

std::string sessionToJson(const Session& ss) {
  QJsonObject root;
  root[k("schema")] = QString::fromLatin1(kSchema);
  root[k("id")] = q(ss.id);
  root[k("name")] = q(ss.name);
  root[k("cell")] = q(ss.cell);
  root[k("operator")] = q(ss.operator_name);
  root[k("created")] = q(ss.created);
  root[k("reference")] = q(ss.reference);
  root[k("status")] = q(ss.status);
  if (!ss.sensor.empty()) {
    const QJsonDocument d = QJsonDocument::fromJson(bomsEscaped(QByteArray::fromStdString(ss.sensor)));
    if (d.isObject()) root[k("sensor")] = d.object();
  }
  QJsonArray robots;
  for (const auto& r : ss.robots)
    robots.append(QJsonObject{{QStringLiteral("name"), q(r.name)}, {QStringLiteral("brand"), q(r.brand)}});
  root[k("robots")] = robots;
  QJsonArray points;
  for (const auto& p : ss.points) {
    QJsonObject o{{QStringLiteral("number"), p.number}, {QStringLiteral("instruction"), q(p.instruction)}};
    if (p.nominal_G_mm) o[k("nominal_G_mm")] = vec(*p.nominal_G_mm);
    points.append(o);
  }
  root[k("points")] = points;
  QJsonArray samples;
  for (const auto& x : ss.samples) {
    QJsonObject o{
        {QStringLiteral("robot"), q(x.robot)},       {QStringLiteral("point"), x.point},
        {QStringLiteral("sample"), x.sample},        {QStringLiteral("wire_length_mm"), x.wire_length_mm},
        {QStringLiteral("tcp_mm"), vec(x.tcp_mm)},   {QStringLiteral("enabled"), x.enabled},
        {QStringLiteral("validation"), x.validation}};
    if (!x.reason.empty()) o[k("reason")] = q(x.reason);
    if (!x.timestamp.empty()) o[k("timestamp")] = q(x.timestamp);
    if (!x.raw.empty()) o[k("raw")] = q(x.raw);
    if (!x.notes.empty()) {
      QJsonObject n;
      for (const auto& [key, value] : x.notes)
        n[q(key)] = q(value);
      o[k("notes")] = n;
    }
    samples.append(o);
  }
  root[k("samples")] = samples;
  return text(QJsonDocument(root), QJsonDocument::Indented);
}

std::optional<Session> sessionFromJson(const std::string& json, std::string* error) {
  auto fail = [error](const std::string& m) -> std::optional<Session> {
    if (error) *error = m;
    return std::nullopt;
  };
  // A byte order mark opening the file is no text; any other U+FEFF is parsed as its escape (the
  // offset of a parse error counts the escapes' bytes then).
  std::string_view body = json;
  if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);
  QJsonParseError pe;
  const QJsonDocument doc =
      QJsonDocument::fromJson(bomsEscaped(QByteArray(body.data(), static_cast<qsizetype>(body.size()))), &pe);
  if (doc.isNull())
    return fail("not a session file: " + pe.errorString().toStdString() + " at byte " +
                std::to_string(pe.offset));
  const QJsonObject root = doc.object();
  if (root[k("schema")].toString() != QLatin1String(kSchema))
    return fail("not a session file: schema is '" + s(root[k("schema")]) + "', expected " + kSchema);
  Session ss;
  ss.id = s(root[k("id")]);
  ss.name = s(root[k("name")]);
  ss.cell = s(root[k("cell")]);
  ss.operator_name = s(root[k("operator")]);
  ss.created = s(root[k("created")]);
  ss.reference = s(root[k("reference")]);
  ss.status = s(root[k("status")]);
  if (root[k("sensor")].isObject())
    ss.sensor = text(QJsonDocument(root[k("sensor")].toObject()), QJsonDocument::Compact);
  auto readVec = [](const QJsonValue& v, Vec3& out) {
    const QJsonArray a = v.toArray();
    if (a.size() != 3) return false;
    for (int i = 0; i < 3; ++i) {
      if (!a[i].isDouble() || !std::isfinite(a[i].toDouble())) return false;
      out[i] = a[i].toDouble();
    }
    return true;
  };
  for (const auto& v : root[k("robots")].toArray()) {
    const QJsonObject o = v.toObject();
    Robot r{s(o[k("name")]), s(o[k("brand")])};
    if (r.name.empty()) return fail("a robot has no name");
    if (auto bad = robotNameProblem(r.name)) return fail("robot '" + r.name + "': " + *bad);
    if (ss.findRobot(r.name)) return fail("robot '" + r.name + "' appears twice");
    ss.robots.push_back(r);
  }
  for (const auto& v : root[k("points")].toArray()) {
    const QJsonObject o = v.toObject();
    CalibrationPoint p;
    p.number = o[k("number")].toInt();
    if (p.number < 1) return fail("a calibration point has no valid number");
    for (const auto& other : ss.points)
      if (other.number == p.number)
        return fail("calibration point " + std::to_string(p.number) + " appears twice");
    p.instruction = s(o[k("instruction")]);
    if (o.contains(k("nominal_G_mm"))) {
      Vec3 n;
      if (!readVec(o[k("nominal_G_mm")], n))
        return fail("point " + std::to_string(p.number) + ": nominal_G_mm must be [x, y, z] in mm");
      p.nominal_G_mm = n;
    }
    ss.points.push_back(p);
  }
  int index = 0;
  std::set<std::tuple<std::string, int, int>> numbers;  // (robot, point, sample) seen
  for (const auto& v : root[k("samples")].toArray()) {
    ++index;
    const QJsonObject o = v.toObject();
    Sample x;
    x.robot = s(o[k("robot")]);
    x.point = o[k("point")].toInt();
    x.sample = o[k("sample")].toInt();
    const std::string where = "sample " + std::to_string(index) + " (robot '" + x.robot + "', point " +
                              std::to_string(x.point) + ", sample " + std::to_string(x.sample) + ")";
    if (!ss.findRobot(x.robot)) return fail(where + ": the robot is not in the session");
    if (x.point < 1 || x.sample < 1) return fail(where + ": point and sample must be >= 1");
    if (!o[k("wire_length_mm")].isDouble() || !std::isfinite(o[k("wire_length_mm")].toDouble()))
      return fail(where + ": wire_length_mm must be a number");
    x.wire_length_mm = o[k("wire_length_mm")].toDouble();
    if (!(x.wire_length_mm > 0))
      return fail(where + ": wire_length_mm must be > 0 (the wire's length in mm), not " +
                  o[k("wire_length_mm")].toVariant().toString().toStdString());
    if (!readVec(o[k("tcp_mm")], x.tcp_mm)) return fail(where + ": tcp_mm must be [x, y, z] in mm");
    // The checks of the measurement CSV: what one way in accepts, the other does.
    if (beyondReach(x.wire_length_mm)) return fail(where + ": wire_length_mm " + kBeyondReach);
    for (int c = 0; c < 3; ++c)
      if (beyondReach(x.tcp_mm[c])) return fail(where + ": tcp_mm " + kBeyondReach);
    x.enabled = o[k("enabled")].toBool(true);
    x.validation = o[k("validation")].toBool(false);
    x.reason = s(o[k("reason")]);
    x.timestamp = s(o[k("timestamp")]);
    x.raw = s(o[k("raw")]);
    if (!x.timestamp.empty() && !isIso8601(x.timestamp))
      return fail(where + ": timestamp '" + x.timestamp + "' is not an ISO 8601 time (2026-12-13T21:15:30Z)");
    if (!x.raw.empty() && !isHexWords(x.raw))
      return fail(where + ": raw '" + x.raw + "' is not the sensor's register words in hex ('4416 1234')");
    const QJsonObject notes = o[k("notes")].toObject();
    for (auto it = notes.begin(); it != notes.end(); ++it)
      x.notes.emplace_back(it.key().toStdString(), it.value().toString().toStdString());
    // The notes in the order of their names as read. Qt orders an object's keys by the text it
    // stored, which is not always the name read back: a lone surrogate escape (\ud800-\udfff)
    // becomes '?'. Written again, such notes came back in another order, and two names that read
    // alike cannot both be written: such a file is refused.
    std::sort(x.notes.begin(), x.notes.end());
    for (std::size_t i = 1; i < x.notes.size(); ++i)
      if (x.notes[i].first == x.notes[i - 1].first)
        return fail(where + ": two notes are named '" + x.notes[i].first + "'");
    if (!numbers.insert({x.robot, x.point, x.sample}).second)
      return fail(where + ": the sample number is used twice");
    ss.samples.push_back(x);
  }
  return ss;
}

std::optional<Session> readSessionFile(const std::string& path, std::string* error) {
  std::ifstream in;
  std::string content;
  std::optional<CsvError> e = openCsvFile(path, "session", in);
  if (!e) e = readCsvContent(in, content);
  if (e) {
    if (error) *error = "cannot read " + path + ": " + e->message;
    return std::nullopt;
  }
  std::string why;
  auto ss = sessionFromJson(content, &why);
  if (!ss && error) *error = path + ": " + why;
  return ss;
}

ImportResult importInputFile(const std::string& path) {
  // Read once: the input may be a pipe (--input /dev/stdin, <(...)), which cannot be read twice.
  const std::string source = csvSourceName(path);
  std::ifstream in;
  if (auto e = openCsvFile(path, "measurement CSV or session", in))
    return ImportError{source, e->line, e->column, e->message};
  std::string content;
  if (auto e = readCsvContent(in, content)) return ImportError{source, e->line, e->column, e->message};
  std::string_view h(content);
  if (h.substr(0, 3) == "\xEF\xBB\xBF") h.remove_prefix(3);
  const size_t first = h.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && h[first] == '{') {
    std::string error;
    auto session = sessionFromJson(content, &error);
    if (!session) return ImportError{"", 0, "", path + ": " + error};
    return *session;
  }
  std::istringstream csv(content);
  ImportResult result = importMeasurementCsv(csv, source);
  if (auto* session = std::get_if<Session>(&result))
    session->name = std::filesystem::path(path).stem().string();
  return result;
}

bool writeSessionFile(const std::string& path, const Session& session, std::string* error) {
  return writeFileAtomic(path, sessionToJson(session), error);
}

}  // namespace wirecal::session
