// The SQLite store: lossless sessions, one transaction per change, revisions after export, and
// refusal (without touching the file) of foreign, damaged and newer databases.

#include <catch2/catch.hpp>

#include <QCryptographicHash>
#include <QFile>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <filesystem>
#include <fstream>

#include "session/SessionFile.h"
#include "store/Store.h"
#include "support/TempDir.h"

using namespace wirecal;
namespace fs = std::filesystem;

namespace {

fs::path freshDir() {
  return testing::freshTempDir("wirecal-store-test");
}

session::Session demo() {
  session::Session s;
  s.id = session::newSessionId();
  s.name = "Cell 7 \xe6\xa0\xa1\xe5\x87\x86";
  s.cell = "Cell 7";
  s.operator_name = "Jo";
  s.created = "2026-12-13T10:00:00Z";
  s.reference = "ABB";
  s.status = "teaching";
  s.sensor = R"({"name":"generic-float32"})";
  s.robots = {{"ABB", "abb"}, {"KUKA", "kuka"}};
  s.points = {
      {1, geometry::Vec3(0, 0, 170), "upper"}, {2, std::nullopt, ""}, {3, geometry::Vec3(190, 0, 0), "x"}};
  for (int i = 1; i <= 6; ++i) {
    session::Sample x;
    x.robot = i % 2 ? "ABB" : "KUKA";
    x.point = 1 + i % 3;
    x.sample = i;
    x.wire_length_mm = 612.0 + 1.0 / 3.0 + i;
    x.tcp_mm = geometry::Vec3(1295.78 + i / 7.0, -46.49, 1042.74);
    x.enabled = i != 2;
    x.reason = i == 2 ? "bumped" : "";
    x.validation = i == 6;
    x.timestamp = "2026-12-13T10:00:0" + std::to_string(i) + "Z";
    x.raw = "4499 5000";
    if (i == 4) x.notes = {{"comment", "a, b"}};
    s.samples.push_back(x);
  }
  return s;
}

store::ResultRecord result(const std::string& input_hash, const std::string& json) {
  store::ResultRecord r;
  r.method = "joint";
  r.options_json = "{}";
  r.software = "WireCal test";
  r.input_hash = input_hash;
  r.json = json;
  return r;
}

store::ExportRecord exportOf(const std::string& format, const std::string& text, const std::string& op) {
  store::ExportRecord e;
  e.format = format;
  e.text = text;
  e.operator_name = op;
  return e;
}

// text, cell, robot, operator, from day, to day
store::SessionFilter filter(const std::string& text, const std::string& cell = {},
                            const std::string& robot = {}, const std::string& op = {},
                            const std::string& from = {}, const std::string& to = {}) {
  store::SessionFilter f;
  f.text = text;
  f.cell = cell;
  f.robot = robot;
  f.operator_name = op;
  f.from_day = from;
  f.to_day = to;
  return f;
}

std::string md5(const fs::path& p) {
  QFile f(QString::fromStdString(p.string()));
  REQUIRE(f.open(QIODevice::ReadOnly));
  return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Md5).toHex().toStdString();
}

}  // namespace

TEST_CASE("Store: a session survives the database without loss, across reopening", "[store]") {
  const auto dir = freshDir();
  const std::string db = (dir / "w.sqlite").string();
  const session::Session s = demo();
  std::string error;
  {
    auto store = store::Store::open(db, &error);
    REQUIRE(store);
    REQUIRE(store->saveSession(s, &error));
  }
  auto store = store::Store::open(db, &error);
  REQUIRE(store);
  const auto back = store->loadSession(s.id, &error);
  REQUIRE(back);
  // The session file is the lossless form: compare through it.
  CHECK(session::sessionToJson(*back) == session::sessionToJson(s));
  const auto rows = store->listSessions();
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].samples == 6);
  CHECK(rows[0].robots == std::vector<std::string>{"ABB", "KUKA"});
  CHECK_FALSE(rows[0].result_json);
}

TEST_CASE("Store: text that starts with U+FEFF survives the database", "[store]") {
  // SQLite takes a leading U+FEFF of UTF-16 text as a byte-order mark and drops it: a robot
  // "\ufeffABB" came back as "ABB" (and clashed with a robot of that name).
  const std::string bom = "\xEF\xBB\xBF";
  session::Session s = demo();
  s.name = bom + bom + "Cell 4";
  s.operator_name = bom;
  s.robots[0].name = bom + "ABB";
  for (auto& x : s.samples)
    if (x.robot == "ABB") {
      x.robot = bom + "ABB";
      x.reason = bom + "r";
    }
  const auto dir = freshDir();
  std::string error;
  auto store = store::Store::open((dir / "w.sqlite").string(), &error);
  REQUIRE(store);
  REQUIRE(store->saveSession(s, &error));
  const auto back = store->loadSession(s.id, &error);
  REQUIRE(back);
  CHECK(back->name == s.name);
  CHECK(back->robots[0].name == bom + "ABB");
  CHECK(session::sessionToJson(*back) == session::sessionToJson(s));
  // And the search finds it by the same text.
  CHECK(store->listSessions(filter(bom + "Cell")).size() == 1);
}

TEST_CASE("Store: single samples are saved, replaced and deleted in their own transactions", "[store]") {
  const auto dir = freshDir();
  std::string error;
  auto store = store::Store::open((dir / "w.sqlite").string(), &error);
  REQUIRE(store);
  session::Session s = demo();
  REQUIRE(store->saveSession(s, &error));
  session::Sample x = s.samples[0];
  x.sample = 99;
  REQUIRE(store->saveSample(s.id, x, &error));
  x.enabled = false;
  x.reason = "outlier, confirmed";
  REQUIRE(store->saveSample(s.id, x, &error));  // replaced, not duplicated
  auto back = store->loadSession(s.id, &error);
  REQUIRE(back);
  CHECK(back->samples.size() == 7);
  CHECK_FALSE(back->samples.back().enabled);
  CHECK(back->samples.back().reason == "outlier, confirmed");
  REQUIRE(store->deleteSample(s.id, x.robot, x.point, 99, &error));
  CHECK(store->loadSession(s.id, &error)->samples.size() == 6);
  // A sample for a session that does not exist violates the foreign key: refused, nothing written.
  CHECK_FALSE(store->saveSample("no-such-session", x, &error));
  CHECK_THAT(error, Catch::Contains("FOREIGN KEY"));
}

TEST_CASE("Store: results and exports are recorded, and an exported session is revised, not edited",
          "[store]") {
  const auto dir = freshDir();
  std::string error;
  auto store = store::Store::open((dir / "w.sqlite").string(), &error);
  REQUIRE(store);
  const session::Session s = demo();
  REQUIRE(store->saveSession(s, &error));
  REQUIRE(store->recordResult(s.id, result("abc", R"({"schema":"wirecal.result/1"})"), &error));
  CHECK(store->latestResult(s.id)->input_hash == "abc");
  CHECK_FALSE(store->hasExports(s.id));
  REQUIRE(store->recordExport(s.id, exportOf("kuka", "DECL FRAME x={X 1}", "Jo"), &error));
  CHECK(store->hasExports(s.id));
  CHECK(store->loadSession(s.id, &error)->status == "exported");
  const auto rev = store->startRevision(s.id, &error);
  REQUIRE(rev);
  CHECK(rev->id != s.id);
  CHECK(rev->samples.size() == s.samples.size());
  const auto rows = store->listSessions();
  REQUIRE(rows.size() == 2);
  bool linked = false;
  for (const auto& r : rows)
    linked = linked || (r.id == rev->id && r.revision_of == s.id);
  CHECK(linked);
  CHECK(store->revisionOf(rev->id) == s.id);
  CHECK(store->revisionOf(s.id).empty());
  CHECK(rows.back().result_json.has_value() != rows.front().result_json.has_value());
}

TEST_CASE("Store: the history is searched and filtered by cell, robot, operator and date", "[store]") {
  const auto dir = freshDir();
  std::string error;
  auto store = store::Store::open((dir / "w.sqlite").string(), &error);
  REQUIRE(store);
  auto make = [&](const std::string& name, const std::string& cell, const std::string& op,
                  const std::string& created, std::vector<session::Robot> robots) {
    session::Session s = demo();
    s.id = session::newSessionId();
    s.name = name;
    s.cell = cell;
    s.operator_name = op;
    s.created = created;
    s.robots = std::move(robots);
    s.samples.clear();
    REQUIRE(store->saveSession(s, &error));
    return s.id;
  };
  const auto a =
      make("Weekly check", "Cell 7", "Jo", "2026-11-02T07:30:00Z", {{"ABB", "abb"}, {"KUKA", "kuka"}});
  const auto b =
      make("After crash", "Cell 7", "Ana", "2026-12-01T23:59:59Z", {{"ABB", "abb"}, {"FANUC", "fanuc"}});
  const auto c =
      make("Commissioning", "Cell 9", "Jo", "2026-12-10T12:00:00Z", {{"UR10", "ur"}, {"KUKA", "kuka"}});
  auto ids = [&](const store::SessionFilter& f) {
    std::vector<std::string> out;
    for (const auto& r : store->listSessions(f))
      out.push_back(r.id);
    return out;
  };
  using V = std::vector<std::string>;
  CHECK(ids(filter("")) == V{c, b, a});  // newest first
  CHECK(ids(filter("", "Cell 7")) == V{b, a});
  CHECK(ids(filter("", "", "KUKA")) == V{c, a});
  CHECK(ids(filter("", "", "", "Jo")) == V{c, a});
  CHECK(ids(filter("", "", "", "", "2026-12-01")) == V{c, b});  // the whole first day counts
  CHECK(ids(filter("", "", "", "", "", "2026-12-01")) == V{b, a});
  CHECK(ids(filter("", "", "", "", "2026-11-03", "2026-12-09")) == V{b});
  CHECK(ids(filter("crash")) == V{b});   // name
  CHECK(ids(filter("fanuc")) == V{b});   // robot name, case-insensitive
  CHECK(ids(filter("cell 9")) == V{c});  // cell
  CHECK(ids(filter("ana")) == V{b});     // operator
  CHECK(ids(filter("50%_'")).empty());   // no pattern characters, no SQL
  CHECK(ids(filter("", "Cell 7", "KUKA", "Jo")) == V{a});
  CHECK(ids(filter("", "Cell 7", "UR10")).empty());
}

TEST_CASE("Store: exports are listed with their time, hash and operator", "[store]") {
  const auto dir = freshDir();
  std::string error;
  auto store = store::Store::open((dir / "w.sqlite").string(), &error);
  REQUIRE(store);
  const session::Session s = demo();
  REQUIRE(store->saveSession(s, &error));
  CHECK(store->exports(s.id).empty());
  REQUIRE(store->recordExport(s.id, exportOf("kuka", "{X 1}", "Jo"), &error));
  REQUIRE(store->recordExport(s.id, exportOf("abb-rapid", "PERS wobjdata w", "Ana"), &error));
  const auto list = store->exports(s.id);
  REQUIRE(list.size() == 2);
  CHECK(list[0].format == "kuka");
  CHECK(list[1].operator_name == "Ana");
  CHECK(list[0].hash == QCryptographicHash::hash("{X 1}", QCryptographicHash::Sha256).toHex().toStdString());
  CHECK(list[1].created.size() >= 20);
  REQUIRE(store->recordResult(s.id, result("abc", "{}"), &error));
  CHECK(store->latestResult(s.id)->created.substr(0, 2) == "20");
}

TEST_CASE("Store: foreign, damaged and newer files are refused and left untouched", "[store]") {
  const auto dir = freshDir();
  std::string error;
  SECTION("a text file") {
    const auto p = dir / "notes.sqlite";
    std::ofstream(p) << "this is not a database\n";
    const std::string before = md5(p);
    CHECK_FALSE(store::Store::open(p.string(), &error));
    CHECK_THAT(error, Catch::Contains("not a WireCal database"));
    CHECK(md5(p) == before);
  }
  SECTION("another program's SQLite database") {
    const auto p = dir / "other.sqlite";
    {
      auto db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("foreign"));
      db.setDatabaseName(QString::fromStdString(p.string()));
      REQUIRE(db.open());
      QSqlQuery(db).exec(QStringLiteral("CREATE TABLE customers (id INTEGER, name TEXT)"));
      db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("foreign"));
    const std::string before = md5(p);
    CHECK_FALSE(store::Store::open(p.string(), &error));
    CHECK_THAT(error, Catch::Contains("holds other tables"));
    CHECK(md5(p) == before);
  }
  SECTION("a damaged WireCal database") {
    const auto p = dir / "damaged.sqlite";
    {
      auto store = store::Store::open(p.string(), &error);
      REQUIRE(store);
      REQUIRE(store->saveSession(demo(), &error));
    }
    fs::remove(dir / "damaged.sqlite-wal");
    fs::remove(dir / "damaged.sqlite-shm");
    // Keep the header, overwrite the pages after the first.
    {
      std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(4096);
      const std::string junk(8192, '\x5a');
      f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
    }
    const std::string before = md5(p);
    auto store = store::Store::open(p.string(), &error);
    CHECK_FALSE(store);
    CHECK_THAT(error, Catch::Contains("damaged") || Catch::Contains("not a WireCal"));
    CHECK(md5(p) == before);
  }
  SECTION("a database of a newer WireCal") {
    const auto p = dir / "newer.sqlite";
    {
      auto store = store::Store::open(p.string(), &error);
      REQUIRE(store);
    }
    {
      auto db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("newer"));
      db.setDatabaseName(QString::fromStdString(p.string()));
      REQUIRE(db.open());
      QSqlQuery(db).exec(QStringLiteral("UPDATE wirecal_meta SET value = '99' WHERE key = 'schema_version'"));
      db.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("newer"));
    CHECK_FALSE(store::Store::open(p.string(), &error));
    CHECK_THAT(error, Catch::Contains("newer WireCal"));
  }
}
