#include "store/Store.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QUuid>
#include <QVariant>
#include <cmath>
#include <functional>

#include "session/SessionEditor.h"
#include "session/SessionFile.h"

namespace wirecal::store {

namespace {

constexpr int kSchemaVersion = 2;

// Text as bound to the database. Never a null QString: Qt SQL binds a null string as NULL, and every
// text column is NOT NULL. A leading U+FEFF is content here, but Qt's UTF-8 decoder and SQLite's UTF-16
// binding each take one for a byte-order mark and drop it: the leading ones are decoded apart, and
// one more is put in front for SQLite to drop.
QString q(const std::string& s) {
  static const std::string kBom = "\xEF\xBB\xBF";
  size_t boms = 0;
  while (s.compare(boms * 3, 3, kBom) == 0)
    ++boms;
  QString r = QString::fromStdString(s.substr(boms * 3));
  if (boms > 0) r.prepend(QString(static_cast<qsizetype>(boms + 1), QChar(0xFEFF)));
  if (r.isNull()) r = QStringLiteral("");
  return r;
}

// Schema migrations: step i brings a database from version i to i + 1.
const std::vector<std::vector<const char*>> kMigrations = {
    {
        "CREATE TABLE wirecal_meta (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
        "CREATE TABLE sessions (id TEXT PRIMARY KEY, name TEXT NOT NULL, cell TEXT NOT NULL, operator TEXT "
        "NOT NULL,"
        " created TEXT NOT NULL, reference TEXT NOT NULL, status TEXT NOT NULL, sensor TEXT NOT NULL,"
        " revision_of TEXT REFERENCES sessions(id))",
        "CREATE TABLE robots (session_id TEXT NOT NULL REFERENCES sessions(id) ON DELETE CASCADE, position "
        "INTEGER "
        "NOT NULL, name TEXT NOT NULL, brand TEXT NOT NULL, PRIMARY KEY (session_id, position))",
        "CREATE TABLE points (session_id TEXT NOT NULL REFERENCES sessions(id) ON DELETE CASCADE, number "
        "INTEGER "
        "NOT NULL, nominal_x REAL, nominal_y REAL, nominal_z REAL, instruction TEXT NOT NULL, PRIMARY KEY "
        "(session_id, number))",
        "CREATE TABLE samples (session_id TEXT NOT NULL REFERENCES sessions(id) ON DELETE CASCADE, robot "
        "TEXT NOT "
        "NULL, point INTEGER NOT NULL, sample INTEGER NOT NULL, wire_length_mm REAL NOT NULL, x_mm REAL NOT "
        "NULL, "
        "y_mm REAL NOT NULL, z_mm REAL NOT NULL, enabled INTEGER NOT NULL, reason TEXT NOT NULL, validation "
        "INTEGER NOT NULL, timestamp TEXT NOT NULL, raw TEXT NOT NULL, notes TEXT NOT NULL, PRIMARY KEY "
        "(session_id, robot, point, sample))",
        "CREATE TABLE results (id INTEGER PRIMARY KEY AUTOINCREMENT, session_id TEXT NOT NULL REFERENCES "
        "sessions(id) ON DELETE CASCADE, created TEXT NOT NULL, method TEXT NOT NULL, options TEXT NOT NULL, "
        "software TEXT NOT NULL, input_hash TEXT NOT NULL, json TEXT NOT NULL)",
        "CREATE TABLE exports (id INTEGER PRIMARY KEY AUTOINCREMENT, session_id TEXT NOT NULL REFERENCES "
        "sessions(id) ON DELETE CASCADE, created TEXT NOT NULL, format TEXT NOT NULL, text TEXT NOT NULL, "
        "hash TEXT "
        "NOT NULL, operator TEXT NOT NULL)",
    },
    {
        // A deleted sample stays, marked with when it was deleted, so that its number is never used again
        // and the delete can be undone; '' for a sample in use.
        "ALTER TABLE samples ADD COLUMN deleted TEXT NOT NULL DEFAULT ''",
    },
};

}  // namespace

struct Store::Impl {
  QString connection;
  QSqlDatabase db() const { return QSqlDatabase::database(connection, false); }

  bool exec(const QString& sql, std::string* error) const {
    QSqlQuery query(db());
    if (!query.exec(sql)) {
      if (error)
        *error =
            "database: " + query.lastError().text().toStdString() + " (" + sql.left(60).toStdString() + ")";
      return false;
    }
    return true;
  }

  bool writeSetup(const session::Session& s, std::string* err);

  // Marks a sample in use deleted at `when`, or ('' for when) a deleted one in use again; a sample that
  // is not there (in use, or deleted) is an error.
  bool markDeleted(const std::string& id, const std::string& robot, int point, int sample,
                   const std::string& when, std::string* error) {
    return transaction(
        [&](std::string* err) {
          QSqlQuery query(db());
          query.prepare(QStringLiteral(
              "UPDATE samples SET deleted = ? WHERE session_id = ? AND robot = ? AND point = ? "
              "AND sample = ? AND (deleted = '') = ?"));
          query.addBindValue(q(when));
          query.addBindValue(q(id));
          query.addBindValue(q(robot));
          query.addBindValue(point);
          query.addBindValue(sample);
          query.addBindValue(when.empty() ? 0 : 1);
          if (!query.exec()) {
            if (err) *err = "database: " + query.lastError().text().toStdString();
            return false;
          }
          if (query.numRowsAffected() != 1) {
            if (err)
              *err = std::string("database: no ") + (when.empty() ? "deleted " : "") + "sample " +
                     std::to_string(sample) + " of point " + std::to_string(point) + " for " + robot +
                     " in session " + id;
            return false;
          }
          return true;
        },
        error);
  }
  bool deleteRows(const char* table, const std::string& id, std::string* err);

  bool transaction(const std::function<bool(std::string*)>& body, std::string* error) {
    QSqlDatabase d = db();
    if (!d.transaction()) {
      if (error) *error = "database: cannot start a transaction: " + d.lastError().text().toStdString();
      return false;
    }
    if (!body(error)) {
      d.rollback();
      return false;
    }
    if (!d.commit()) {
      if (error) *error = "database: commit failed: " + d.lastError().text().toStdString();
      d.rollback();
      return false;
    }
    return true;
  }

  // Inserted, or updated in place when (robot, point, sample) exists. deleted: '' for a sample in use,
  // else when it was deleted.
  bool insertSample(const std::string& id, const session::Sample& s, std::string* error,
                    const std::string& deleted = {}) {
    QSqlQuery query(db());
    query.prepare(QStringLiteral(
        "INSERT INTO samples (session_id, robot, point, sample, wire_length_mm, x_mm, y_mm, z_mm, enabled, "
        "reason, validation, timestamp, raw, notes, deleted) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
        "?, ?) "
        "ON CONFLICT (session_id, robot, point, sample) DO UPDATE SET wire_length_mm = "
        "excluded.wire_length_mm, "
        "x_mm = excluded.x_mm, y_mm = excluded.y_mm, z_mm = excluded.z_mm, enabled = excluded.enabled, "
        "reason = excluded.reason, validation = excluded.validation, timestamp = excluded.timestamp, "
        "raw = excluded.raw, notes = excluded.notes, deleted = excluded.deleted"));
    QString notes = QStringLiteral("");
    for (const auto& [k, v] : s.notes)
      notes += q(k) + QLatin1Char('\x1f') + q(v) + QLatin1Char('\x1e');
    for (const QVariant& v :
         {QVariant(q(id)), QVariant(q(s.robot)), QVariant(s.point), QVariant(s.sample),
          QVariant(s.wire_length_mm), QVariant(s.tcp_mm.x()), QVariant(s.tcp_mm.y()), QVariant(s.tcp_mm.z()),
          QVariant(s.enabled ? 1 : 0), QVariant(q(s.reason)), QVariant(s.validation ? 1 : 0),
          QVariant(q(s.timestamp)), QVariant(q(s.raw)), QVariant(notes), QVariant(q(deleted))})
      query.addBindValue(v);
    if (!query.exec()) {
      if (error) *error = "database: cannot save a sample: " + query.lastError().text().toStdString();
      return false;
    }
    return true;
  }
};

Store::Store() : d_(std::make_unique<Impl>()) {}

Store::~Store() {
  {
    QSqlDatabase d = d_->db();
    if (d.isOpen()) d.close();
  }
  QSqlDatabase::removeDatabase(d_->connection);
}

int Store::schemaVersion() {
  return kSchemaVersion;
}

std::string Store::defaultDataDir() {
  if (const QString env = qEnvironmentVariable("WIRECAL_DATA_DIR"); !env.isEmpty()) return env.toStdString();
  // The application data folder of organisation and application "WireCal" (set by both programs
  // before this is asked), as the wizard has always used it: ~/.local/share/WireCal/WireCal on Linux,
  // the roaming AppData folder on Windows.
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath(QStringLiteral("sessions"))
      .toStdString();
}

std::string Store::defaultPath() {
  if (const QString env = qEnvironmentVariable("WIRECAL_DB"); !env.isEmpty()) return env.toStdString();
  return QDir(QString::fromStdString(defaultDataDir()))
      .filePath(QStringLiteral("wirecal.sqlite"))
      .toStdString();
}

std::unique_ptr<Store> Store::open(const std::string& path, std::string* error) {
  auto fail = [&](const std::string& m) -> std::unique_ptr<Store> {
    if (error) *error = path + ": " + m;
    return nullptr;
  };
  const QFileInfo fi(q(path));
  if (fi.exists() && fi.size() > 0) {
    QFile f(q(path));
    if (!f.open(QIODevice::ReadOnly)) return fail("cannot read the file: " + f.errorString().toStdString());
    if (f.read(16) != QByteArray("SQLite format 3\0", 16))
      return fail("not a WireCal database (not an SQLite file); it was left untouched");
  }
  std::unique_ptr<Store> s(new Store);
  s->d_->connection = QStringLiteral("wirecal-store-") + QUuid::createUuid().toString(QUuid::WithoutBraces);
  {
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), s->d_->connection);
    db.setDatabaseName(q(path));
    if (!db.open()) return fail("cannot open the database: " + db.lastError().text().toStdString());
  }
  std::string e;
  QSqlQuery check(s->d_->db());
  if (!check.exec(QStringLiteral("PRAGMA quick_check")) || !check.next() ||
      check.value(0).toString() != QLatin1String("ok"))
    return fail("the database is damaged (" +
                (check.lastError().isValid() ? check.lastError().text().toStdString()
                                             : check.value(0).toString().toStdString()) +
                "); it was left untouched: restore a backup or use another file with --db");
  check.finish();
  QSqlQuery tables(s->d_->db());
  tables.exec(QStringLiteral("SELECT name FROM sqlite_master WHERE type = 'table'"));
  bool has_meta = false, has_other = false;
  while (tables.next()) {
    const QString name = tables.value(0).toString();
    if (name == QLatin1String("wirecal_meta"))
      has_meta = true;
    else if (!name.startsWith(QLatin1String("sqlite_")))
      has_other = true;
  }
  tables.finish();
  if (!has_meta && has_other)
    return fail("not a WireCal database (it holds other tables); it was left untouched");
  int version = 0;
  if (has_meta) {
    QSqlQuery v(s->d_->db());
    if (v.exec(QStringLiteral("SELECT value FROM wirecal_meta WHERE key = 'schema_version'")) && v.next())
      version = v.value(0).toInt();
    v.finish();
    if (version > kSchemaVersion)
      return fail("written by a newer WireCal (schema " + std::to_string(version) + ", this one knows " +
                  std::to_string(kSchemaVersion) + "); update WireCal");
  }
  if (!s->d_->exec(QStringLiteral("PRAGMA journal_mode = WAL"), &e) ||
      !s->d_->exec(QStringLiteral("PRAGMA foreign_keys = ON"), &e) ||
      !s->d_->exec(QStringLiteral("PRAGMA synchronous = FULL"), &e))
    return fail(e);
  for (int from = version; from < kSchemaVersion; ++from) {
    const bool ok = s->d_->transaction(
        [&](std::string* err) {
          for (const char* sql : kMigrations[static_cast<size_t>(from)])
            if (!s->d_->exec(QString::fromLatin1(sql), err)) return false;
          QSqlQuery up(s->d_->db());
          up.prepare(QStringLiteral(
              "INSERT OR REPLACE INTO wirecal_meta (key, value) VALUES ('schema_version', ?)"));
          up.addBindValue(QString::number(from + 1));
          if (!up.exec()) {
            if (err) *err = up.lastError().text().toStdString();
            return false;
          }
          return true;
        },
        &e);
    if (!ok) return fail("cannot upgrade the database: " + e);
  }
  return s;
}

bool Store::Impl::writeSetup(const session::Session& s, std::string* err) {
  QSqlQuery query(db());
  query.prepare(QStringLiteral(
      "INSERT INTO sessions (id, name, cell, operator, created, reference, status, sensor, "
      "revision_of) VALUES (?, ?, ?, ?, ?, ?, ?, ?, NULL) ON CONFLICT(id) DO UPDATE SET name = "
      "excluded.name, cell = excluded.cell, operator = excluded.operator, reference = "
      "excluded.reference, status = excluded.status, sensor = excluded.sensor"));
  for (const std::string& v :
       {s.id, s.name, s.cell, s.operator_name, s.created.empty() ? session::nowIso8601() : s.created,
        s.reference, s.status.empty() ? std::string("teaching") : s.status, s.sensor})
    query.addBindValue(q(v));
  if (!query.exec()) {
    if (err) *err = "database: cannot save the session: " + query.lastError().text().toStdString();
    return false;
  }
  if (!deleteRows("robots", s.id, err) || !deleteRows("points", s.id, err)) return false;
  for (size_t i = 0; i < s.robots.size(); ++i) {
    QSqlQuery r(db());
    r.prepare(QStringLiteral("INSERT INTO robots (session_id, position, name, brand) VALUES (?, ?, ?, ?)"));
    r.addBindValue(q(s.id));
    r.addBindValue(static_cast<int>(i));
    r.addBindValue(q(s.robots[i].name));
    r.addBindValue(q(s.robots[i].brand));
    if (!r.exec()) {
      if (err) *err = "database: " + r.lastError().text().toStdString();
      return false;
    }
  }
  for (const auto& p : s.points) {
    QSqlQuery r(db());
    r.prepare(QStringLiteral(
        "INSERT INTO points (session_id, number, nominal_x, nominal_y, nominal_z, instruction) "
        "VALUES (?, ?, ?, ?, ?, ?)"));
    r.addBindValue(q(s.id));
    r.addBindValue(p.number);
    for (int k = 0; k < 3; ++k)
      r.addBindValue(p.nominal_G_mm ? QVariant((*p.nominal_G_mm)[k]) : QVariant());
    r.addBindValue(q(p.instruction));
    if (!r.exec()) {
      if (err) *err = "database: " + r.lastError().text().toStdString();
      return false;
    }
  }
  return true;
}

bool Store::Impl::deleteRows(const char* table, const std::string& id, std::string* err) {
  QSqlQuery del(db());
  del.prepare(QStringLiteral("DELETE FROM %1 WHERE session_id = ?").arg(QLatin1String(table)));
  del.addBindValue(q(id));
  if (!del.exec()) {
    if (err) *err = "database: " + del.lastError().text().toStdString();
    return false;
  }
  return true;
}

bool Store::saveSession(const session::Session& s, std::string* error) {
  if (s.id.empty()) {
    if (error) *error = "the session has no id";
    return false;
  }
  return d_->transaction(
      [&](std::string* err) {
        if (!d_->writeSetup(s, err) || !d_->deleteRows("samples", s.id, err)) return false;
        for (const auto& x : s.samples)
          if (!d_->insertSample(s.id, x, err)) return false;
        const std::string now = session::nowIso8601();
        for (const auto& x : s.deleted_samples)
          if (!d_->insertSample(s.id, x, err, now)) return false;
        return true;
      },
      error);
}

bool Store::saveSetup(const session::Session& s, std::string* error) {
  if (s.id.empty()) {
    if (error) *error = "the session has no id";
    return false;
  }
  return d_->transaction([&](std::string* err) { return d_->writeSetup(s, err); }, error);
}

bool Store::saveSample(const std::string& id, const session::Sample& sample, std::string* error) {
  return d_->transaction([&](std::string* err) { return d_->insertSample(id, sample, err); }, error);
}

bool Store::deleteSample(const std::string& id, const std::string& robot, int point, int sample,
                         std::string* error) {
  return d_->markDeleted(id, robot, point, sample, session::nowIso8601(), error);
}

bool Store::restoreSample(const std::string& id, const std::string& robot, int point, int sample,
                          std::string* error) {
  return d_->markDeleted(id, robot, point, sample, {}, error);
}

std::optional<session::Session> Store::loadSession(const std::string& id, std::string* error) const {
  QSqlQuery query(d_->db());
  query.prepare(QStringLiteral(
      "SELECT name, cell, operator, created, reference, status, sensor FROM sessions WHERE id = ?"));
  query.addBindValue(q(id));
  if (!query.exec() || !query.next()) {
    if (error) *error = "no session with id '" + id + "' in the database";
    return std::nullopt;
  }
  session::Session s;
  s.id = id;
  s.name = query.value(0).toString().toStdString();
  s.cell = query.value(1).toString().toStdString();
  s.operator_name = query.value(2).toString().toStdString();
  s.created = query.value(3).toString().toStdString();
  s.reference = query.value(4).toString().toStdString();
  s.status = query.value(5).toString().toStdString();
  s.sensor = query.value(6).toString().toStdString();
  QSqlQuery r(d_->db());
  r.prepare(QStringLiteral("SELECT name, brand FROM robots WHERE session_id = ? ORDER BY position"));
  r.addBindValue(q(id));
  r.exec();
  while (r.next())
    s.robots.push_back({r.value(0).toString().toStdString(), r.value(1).toString().toStdString()});
  QSqlQuery p(d_->db());
  p.prepare(
      QStringLiteral("SELECT number, nominal_x, nominal_y, nominal_z, instruction FROM points WHERE "
                     "session_id = ? ORDER BY number"));
  p.addBindValue(q(id));
  p.exec();
  while (p.next()) {
    session::CalibrationPoint cp;
    cp.number = p.value(0).toInt();
    if (!p.value(1).isNull())
      cp.nominal_G_mm = geometry::Vec3(p.value(1).toDouble(), p.value(2).toDouble(), p.value(3).toDouble());
    cp.instruction = p.value(4).toString().toStdString();
    s.points.push_back(cp);
  }
  QSqlQuery x(d_->db());
  x.prepare(
      QStringLiteral("SELECT robot, point, sample, wire_length_mm, x_mm, y_mm, z_mm, enabled, reason, "
                     "validation, timestamp, raw, "
                     "notes, deleted FROM samples WHERE session_id = ? ORDER BY rowid"));
  x.addBindValue(q(id));
  x.exec();
  while (x.next()) {
    session::Sample a;
    a.robot = x.value(0).toString().toStdString();
    a.point = x.value(1).toInt();
    a.sample = x.value(2).toInt();
    a.wire_length_mm = x.value(3).toDouble();
    a.tcp_mm = geometry::Vec3(x.value(4).toDouble(), x.value(5).toDouble(), x.value(6).toDouble());
    a.enabled = x.value(7).toInt() != 0;
    a.reason = x.value(8).toString().toStdString();
    a.validation = x.value(9).toInt() != 0;
    a.timestamp = x.value(10).toString().toStdString();
    a.raw = x.value(11).toString().toStdString();
    for (const QString& kv : x.value(12).toString().split(QLatin1Char('\x1e'), Qt::SkipEmptyParts)) {
      const auto parts = kv.split(QLatin1Char('\x1f'));
      a.notes.emplace_back(parts.value(0).toStdString(), parts.value(1).toStdString());
    }
    (x.value(13).toString().isEmpty() ? s.samples : s.deleted_samples).push_back(a);
  }
  return s;
}

std::vector<SessionRow> Store::listSessions(const SessionFilter& f) const {
  std::vector<SessionRow> out;
  QString sql = QStringLiteral(
      "SELECT id, name, cell, operator, created, status, reference, COALESCE(revision_of, ''), (SELECT "
      "COUNT(*) "
      "FROM samples WHERE session_id = sessions.id AND deleted = '') FROM sessions WHERE 1 = 1");
  QVariantList binds;
  if (!f.text.empty()) {
    sql += QStringLiteral(
        " AND (instr(lower(id || ' ' || name || ' ' || cell || ' ' || operator), lower(?)) > 0"
        " OR EXISTS (SELECT 1 FROM robots WHERE session_id = sessions.id AND instr(lower(name), lower(?)) > "
        "0))");
    binds << q(f.text) << q(f.text);
  }
  if (!f.cell.empty()) {
    sql += QStringLiteral(" AND cell = ?");
    binds << q(f.cell);
  }
  if (!f.operator_name.empty()) {
    sql += QStringLiteral(" AND operator = ?");
    binds << q(f.operator_name);
  }
  if (!f.robot.empty()) {
    sql += QStringLiteral(" AND EXISTS (SELECT 1 FROM robots WHERE session_id = sessions.id AND name = ?)");
    binds << q(f.robot);
  }
  if (!f.from_day.empty()) {
    sql += QStringLiteral(" AND substr(created, 1, 10) >= ?");
    binds << q(f.from_day);
  }
  if (!f.to_day.empty()) {
    sql += QStringLiteral(" AND substr(created, 1, 10) <= ?");
    binds << q(f.to_day);
  }
  sql += QStringLiteral(" ORDER BY created DESC, id");
  QSqlQuery query(d_->db());
  query.prepare(sql);
  for (const QVariant& b : binds)
    query.addBindValue(b);
  query.exec();
  while (query.next()) {
    SessionRow r;
    r.id = query.value(0).toString().toStdString();
    r.name = query.value(1).toString().toStdString();
    r.cell = query.value(2).toString().toStdString();
    r.operator_name = query.value(3).toString().toStdString();
    r.created = query.value(4).toString().toStdString();
    r.status = query.value(5).toString().toStdString();
    r.reference = query.value(6).toString().toStdString();
    r.revision_of = query.value(7).toString().toStdString();
    r.samples = query.value(8).toInt();
    out.push_back(r);
  }
  for (auto& r : out) {
    QSqlQuery rb(d_->db());
    rb.prepare(QStringLiteral("SELECT name FROM robots WHERE session_id = ? ORDER BY position"));
    rb.addBindValue(q(r.id));
    rb.exec();
    while (rb.next())
      r.robots.push_back(rb.value(0).toString().toStdString());
    if (const auto res = latestResult(r.id)) r.result_json = res->json;
  }
  return out;
}

std::vector<ExportRecord> Store::exports(const std::string& id) const {
  std::vector<ExportRecord> out;
  QSqlQuery query(d_->db());
  query.prepare(QStringLiteral(
      "SELECT format, text, operator, created, hash FROM exports WHERE session_id = ? ORDER BY id"));
  query.addBindValue(q(id));
  query.exec();
  while (query.next())
    out.push_back({query.value(0).toString().toStdString(), query.value(1).toString().toStdString(),
                   query.value(2).toString().toStdString(), query.value(3).toString().toStdString(),
                   query.value(4).toString().toStdString()});
  return out;
}

std::string Store::revisionOf(const std::string& id) const {
  QSqlQuery query(d_->db());
  query.prepare(QStringLiteral("SELECT COALESCE(revision_of, '') FROM sessions WHERE id = ?"));
  query.addBindValue(q(id));
  return query.exec() && query.next() ? query.value(0).toString().toStdString() : std::string();
}

bool Store::hasExports(const std::string& id) const {
  QSqlQuery query(d_->db());
  query.prepare(QStringLiteral("SELECT COUNT(*) FROM exports WHERE session_id = ?"));
  query.addBindValue(q(id));
  return query.exec() && query.next() && query.value(0).toInt() > 0;
}

std::optional<session::Session> Store::startRevision(const std::string& id, std::string* error) {
  auto s = loadSession(id, error);
  if (!s) return std::nullopt;
  s->id = session::newSessionId();
  s->name = session::revisionName(s->name);
  s->created = session::nowIso8601();
  s->status = "teaching";
  if (!saveSession(*s, error)) return std::nullopt;
  QSqlQuery link(d_->db());
  link.prepare(QStringLiteral("UPDATE sessions SET revision_of = ? WHERE id = ?"));
  link.addBindValue(q(id));
  link.addBindValue(q(s->id));
  if (!link.exec()) {
    if (error) *error = "database: " + link.lastError().text().toStdString();
    return std::nullopt;
  }
  return s;
}

bool Store::recordResult(const std::string& id, const ResultRecord& r, std::string* error) {
  return d_->transaction(
      [&](std::string* err) {
        QSqlQuery query(d_->db());
        query.prepare(
            QStringLiteral("INSERT INTO results (session_id, created, method, options, software, input_hash, "
                           "json) VALUES (?, ?, ?, "
                           "?, ?, ?, ?)"));
        for (const std::string& v :
             {id, session::nowIso8601(), r.method, r.options_json, r.software, r.input_hash, r.json})
          query.addBindValue(q(v));
        if (!query.exec()) {
          if (err) *err = "database: cannot record the result: " + query.lastError().text().toStdString();
          return false;
        }
        return true;
      },
      error);
}

bool Store::recordExport(const std::string& id, const ExportRecord& e, std::string* error) {
  return d_->transaction(
      [&](std::string* err) {
        QSqlQuery query(d_->db());
        query.prepare(
            QStringLiteral("INSERT INTO exports (session_id, created, format, text, hash, operator) VALUES "
                           "(?, ?, ?, ?, ?, ?)"));
        const QByteArray hash =
            QCryptographicHash::hash(QByteArray::fromStdString(e.text), QCryptographicHash::Sha256).toHex();
        for (const QString& v : {q(id), q(session::nowIso8601()), q(e.format), q(e.text),
                                 QString::fromLatin1(hash), q(e.operator_name)})
          query.addBindValue(v);
        if (!query.exec()) {
          if (err) *err = "database: cannot record the export: " + query.lastError().text().toStdString();
          return false;
        }
        QSqlQuery st(d_->db());
        st.prepare(QStringLiteral("UPDATE sessions SET status = 'exported' WHERE id = ?"));
        st.addBindValue(q(id));
        return st.exec();
      },
      error);
}

std::optional<ResultRecord> Store::latestResult(const std::string& id) const {
  QSqlQuery query(d_->db());
  query.prepare(
      QStringLiteral("SELECT method, options, software, input_hash, json, created FROM results WHERE "
                     "session_id = ? ORDER BY id DESC LIMIT 1"));
  query.addBindValue(q(id));
  if (!query.exec() || !query.next()) return std::nullopt;
  ResultRecord r;
  for (auto [i, field] : {std::pair{0, &r.method},
                          {1, &r.options_json},
                          {2, &r.software},
                          {3, &r.input_hash},
                          {4, &r.json},
                          {5, &r.created}})
    *field = query.value(i).toString().toStdString();
  return r;
}

}  // namespace wirecal::store
