// wirecal-cli session import / sessions list / session show / session export, as a user runs them.

#include <catch2/catch.hpp>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/Process.h"

using wirecal::testing::runCommand;
namespace fs = std::filesystem;

namespace {
const std::string kCli = WIRECAL_CLI_PATH;
const std::string kDual = std::string(WIRECAL_SHARED_DIR) + "/data/mao2023/dual_robot.csv";

fs::path freshDir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("wirecal-session-cli-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string lastLine(const std::string& out) {
  std::istringstream in(out);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty() && line.rfind("imported", 0) != 0) last = line;
  return last;
}

QJsonObject json(const std::string& out) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(out.substr(out.find('{')))).object();
}
}  // namespace

TEST_CASE("session import, list, show and export round trip without loss", "[session-cli]") {
  const auto dir = freshDir("roundtrip");
  const std::string db = (dir / "a.sqlite").string(), db2 = (dir / "b.sqlite").string();
  auto r = runCommand(kCli + " session import --db " + db + " --input " + kDual + " --name 'Paper cell'");
  REQUIRE(r.code == 0);
  const std::string id = lastLine(r.out);
  REQUIRE_FALSE(id.empty());

  r = runCommand(kCli + " sessions list --db " + db + " --json");
  REQUIRE(r.code == 0);
  const QJsonArray list = json(r.out)[QStringLiteral("sessions")].toArray();
  REQUIRE(list.size() == 1);
  const QJsonObject s = list[0].toObject();
  CHECK(s[QStringLiteral("id")].toString().toStdString() == id);
  CHECK(s[QStringLiteral("name")].toString() == QStringLiteral("Paper cell"));
  CHECK(s[QStringLiteral("samples")].toInt() == 60);
  CHECK(s[QStringLiteral("robots")].toArray().size() == 2);
  CHECK(s[QStringLiteral("result")].isNull());
  CHECK_FALSE(s[QStringLiteral("created")].toString().isEmpty());

  r = runCommand(kCli + " session show --db " + db + " --id " + id);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("robot KUKA: point 1 10 samples"));

  // A session file moves the session to another database without loss.
  const std::string file = (dir / "s.wirecal.json").string();
  REQUIRE(runCommand(kCli + " session export --db " + db + " --id " + id + " --output " + file).code == 0);
  REQUIRE(runCommand(kCli + " session import --db " + db2 + " --input " + file).code == 0);
  const auto a = runCommand(kCli + " session show --db " + db + " --id " + id + " --json");
  const auto b = runCommand(kCli + " session show --db " + db2 + " --id " + id + " --json");
  REQUIRE(a.code == 0);
  CHECK(a.out == b.out);

  // The CSV export solves exactly as the original file.
  const std::string csv = (dir / "s.csv").string();
  REQUIRE(runCommand(kCli + " session export --db " + db + " --id " + id + " --output " + csv).code == 0);
  const auto s1 = runCommand(kCli + " solve --input " + kDual + " --reference KUKA --json");
  const auto s2 = runCommand(kCli + " solve --input " + csv + " --reference KUKA --json");
  REQUIRE(s2.code == 0);
  CHECK(json(s1.out)[QStringLiteral("robots")] == json(s2.out)[QStringLiteral("robots")]);
}

TEST_CASE("session import is all or nothing; bad databases and ids get clear messages", "[session-cli]") {
  const auto dir = freshDir("errors");
  const std::string db = (dir / "a.sqlite").string();
  const auto bad = dir / "bad.csv";
  std::ofstream(bad)
      << "robot,point,sample,wire_length_mm,x_mm,y_mm,z_mm\nA,1,1,500,1,2,3\nA,1,2,oops,1,2,3\n";
  auto r = runCommand(kCli + " session import --db " + db + " --input " + bad.string());
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("bad.csv:3") && Catch::Contains("wire_length_mm"));
  r = runCommand(kCli + " sessions list --db " + db + " --json");
  REQUIRE(r.code == 0);
  CHECK(json(r.out)[QStringLiteral("sessions")].toArray().isEmpty());

  r = runCommand(kCli + " session show --db " + db + " --id nope");
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("no session with id 'nope'"));

  const auto foreign = dir / "notes.txt";
  std::ofstream(foreign) << "shopping list\n";
  r = runCommand(kCli + " sessions list --db " + foreign.string());
  CHECK(r.code == 1);
  CHECK_THAT(r.out, Catch::Contains("not a WireCal database"));
  std::ifstream in(foreign);
  std::string line;
  std::getline(in, line);
  CHECK(line == "shopping list");

  REQUIRE(runCommand(kCli + " session import --db " + db + " --input " + kDual).code == 0);
  const std::string id = lastLine(
      runCommand(kCli + " session import --db " + (dir / "c.sqlite").string() + " --input " + kDual).out);
  const std::string file = (dir / "x.json").string();
  REQUIRE(runCommand(kCli + " session export --db " + (dir / "c.sqlite").string() + " --id " + id +
                     " --output " + file)
              .code == 0);
  REQUIRE(runCommand(kCli + " session import --db " + db + " --input " + file).code == 0);
  r = runCommand(kCli + " session import --db " + db + " --input " + file);
  CHECK(r.code == 2);
  CHECK_THAT(r.out, Catch::Contains("already in the database"));
}
