#include <catch2/catch.hpp>

#include <string>
#include <variant>

#include "session/CsvImport.h"
#include "session/Session.h"
#include "support/DataSets.h"

using wirecal::session::CalibrationPoint;
using wirecal::session::Robot;
using wirecal::session::Sample;
using wirecal::session::Session;
using wirecal::session::Vec3;

namespace {

Sample makeSample(const std::string& robot, int point, int sample, double length) {
  Sample s;
  s.robot = robot;
  s.point = point;
  s.sample = sample;
  s.wire_length_mm = length;
  s.tcp_mm = Vec3(100.0 * point, 10.0 * sample, length);
  return s;
}

// Two robots, samples deliberately out of order (points and sample numbers interleaved).
Session makeScrambledSession() {
  Session s;
  s.robots = {Robot{"R1", "abb"}, Robot{"R2", "kuka"}};
  s.points = {CalibrationPoint{1, std::nullopt, ""}, CalibrationPoint{2, Vec3(0, 0, 50), "on Z"},
              CalibrationPoint{3, Vec3(40, 0, 0), "on X"}};
  s.samples = {makeSample("R2", 3, 2, 502), makeSample("R1", 2, 3, 203), makeSample("R1", 1, 2, 102),
               makeSample("R2", 1, 1, 401), makeSample("R1", 2, 1, 201), makeSample("R1", 1, 1, 101),
               makeSample("R2", 3, 1, 501), makeSample("R1", 2, 2, 202)};
  s.samples[1].enabled = false;  // R1 point 2 sample 3
  s.samples[1].reason = "bumped";
  s.samples[2].validation = true;  // R1 point 1 sample 2
  s.samples[2].raw = "0x1234 0xABCD";
  return s;
}

}  // namespace

TEST_CASE("Session finds robots by name", "[session]") {
  const Session s = makeScrambledSession();
  REQUIRE(s.findRobot("R1") == &s.robots[0]);
  REQUIRE(s.findRobot("R2") == &s.robots[1]);
  CHECK(s.findRobot("R3") == nullptr);
  CHECK(s.findRobot("") == nullptr);
  CHECK(s.findRobot("r1") == nullptr);  // names are case-sensitive
  CHECK(s.robotIndex("R1") == 0);
  CHECK(s.robotIndex("R2") == 1);
  CHECK(s.robotIndex("R3") == -1);
  CHECK(Session{}.robotIndex("R1") == -1);
  CHECK(Session{}.findRobot("R1") == nullptr);
}

TEST_CASE("toProblem chooses the reference robot", "[session]") {
  const Session s = makeScrambledSession();
  SECTION("empty reference: the first robot") {
    const auto p = s.toProblem("");
    REQUIRE(p);
    CHECK(p->reference == 0);
  }
  SECTION("named reference") {
    const auto p = s.toProblem("R2");
    REQUIRE(p);
    CHECK(p->reference == 1);
    REQUIRE(p->robots.size() == 2);
    CHECK(p->robots[0].name == "R1");  // the robot order stays the session's order
    CHECK(p->robots[1].name == "R2");
  }
  SECTION("unknown reference: no problem") {
    CHECK_FALSE(s.toProblem("R3").has_value());
    CHECK_FALSE(s.toProblem("r2").has_value());
  }
  SECTION("a session without robots gives no problem") {
    CHECK_FALSE(Session{}.toProblem("").has_value());
    CHECK_FALSE(Session{}.toProblem("R1").has_value());
  }
}

TEST_CASE("toProblem groups samples by robot and point, sorted by sample number", "[session]") {
  const Session s = makeScrambledSession();
  const auto p = s.toProblem("");
  REQUIRE(p);
  REQUIRE(p->robots.size() == 2);

  const auto& r1 = p->robots[0];
  CHECK(r1.name == "R1");
  REQUIRE(r1.points.size() == 2);
  CHECK(r1.points[0].point == 1);
  CHECK(r1.points[1].point == 2);
  REQUIRE(r1.points[0].samples.size() == 2);
  CHECK(r1.points[0].samples[0].sample == 1);
  CHECK(r1.points[0].samples[1].sample == 2);
  REQUIRE(r1.points[1].samples.size() == 3);
  CHECK(r1.points[1].samples[0].sample == 1);
  CHECK(r1.points[1].samples[1].sample == 2);
  CHECK(r1.points[1].samples[2].sample == 3);
  CHECK(r1.findPoint(3) == nullptr);

  const auto& r2 = p->robots[1];
  CHECK(r2.name == "R2");
  REQUIRE(r2.points.size() == 2);
  CHECK(r2.points[0].point == 1);
  CHECK(r2.points[1].point == 3);
  REQUIRE(r2.points[1].samples.size() == 2);
  CHECK(r2.points[1].samples[0].sample == 1);
  CHECK(r2.points[1].samples[1].sample == 2);
  CHECK(r2.findPoint(2) == nullptr);

  SECTION("values, enabled, validation and raw are copied") {
    const auto& o = r1.points[1].samples[2];  // R1 point 2 sample 3
    CHECK(o.wire_length_mm == 203.0);
    CHECK(o.tcp_mm == Vec3(200, 30, 203));
    CHECK_FALSE(o.enabled);
    CHECK_FALSE(o.validation);
    CHECK(o.raw.empty());

    const auto& v = r1.points[0].samples[1];  // R1 point 1 sample 2
    CHECK(v.wire_length_mm == 102.0);
    CHECK(v.tcp_mm == Vec3(100, 20, 102));
    CHECK(v.enabled);
    CHECK(v.validation);
    CHECK(v.raw == "0x1234 0xABCD");

    for (const auto& robot : p->robots)
      for (const auto& point : robot.points)
        for (const auto& obs : point.samples) {  // makeSample encodes point and sample in the TCP
          CHECK(obs.tcp_mm.x() == 100.0 * point.point);
          CHECK(obs.tcp_mm.y() == 10.0 * obs.sample);
        }
  }

  SECTION("nominal points are passed on by number") {
    REQUIRE(p->nominal_points_G_mm.size() == 2);
    CHECK(p->nominal_points_G_mm[0].first == 2);
    CHECK(p->nominal_points_G_mm[0].second == Vec3(0, 0, 50));
    CHECK(p->nominal_points_G_mm[1].first == 3);
    CHECK(p->nominal_points_G_mm[1].second == Vec3(40, 0, 0));
  }
}

TEST_CASE("toProblem keeps a robot without samples and ignores samples of unlisted robots", "[session]") {
  Session s;
  s.robots = {Robot{"A", ""}, Robot{"B", ""}};
  s.samples = {makeSample("A", 1, 1, 10), makeSample("ghost", 1, 1, 20)};
  const auto p = s.toProblem("B");
  REQUIRE(p);
  CHECK(p->reference == 1);
  REQUIRE(p->robots.size() == 2);
  REQUIRE(p->robots[0].points.size() == 1);
  CHECK(p->robots[0].points[0].samples.size() == 1);
  CHECK(p->robots[1].name == "B");
  CHECK(p->robots[1].points.empty());
  CHECK(p->nominal_points_G_mm.empty());
}

TEST_CASE("toProblem keeps the input order of equal sample numbers", "[session]") {
  // Not reachable through the CSV import (duplicates are rejected), but the wizard may produce it.
  Session s;
  s.robots = {Robot{"A", ""}};
  s.samples = {makeSample("A", 1, 2, 30), makeSample("A", 1, 1, 10), makeSample("A", 1, 1, 20)};
  const auto p = s.toProblem("A");
  REQUIRE(p);
  const auto& obs = p->robots[0].points[0].samples;
  REQUIRE(obs.size() == 3);
  CHECK(obs[0].wire_length_mm == 10.0);
  CHECK(obs[1].wire_length_mm == 20.0);
  CHECK(obs[2].wire_length_mm == 30.0);
}

TEST_CASE("toProblem of the paper's dual-robot measurements", "[session][data]") {
  const auto result =
      wirecal::session::importMeasurementCsvFile(wirecal::testing::paperData("dual_robot.csv"));
  REQUIRE(std::holds_alternative<Session>(result));
  const Session& s = std::get<Session>(result);
  const auto p = s.toProblem("KUKA");
  REQUIRE(p);
  CHECK(p->reference == 1);
  REQUIRE(p->robots.size() == 2);
  CHECK(p->robots[0].name == "ABB");
  CHECK(p->robots[1].name == "KUKA");
  for (const auto& r : p->robots) {
    REQUIRE(r.points.size() == 3);
    for (int k = 0; k < 3; ++k) {
      CHECK(r.points[static_cast<std::size_t>(k)].point == k + 1);
      const auto& obs = r.points[static_cast<std::size_t>(k)].samples;
      REQUIRE(obs.size() == 10);
      for (std::size_t j = 0; j < obs.size(); ++j) {
        CHECK(obs[j].sample == static_cast<int>(j) + 1);
        CHECK(obs[j].enabled);
        CHECK_FALSE(obs[j].validation);
      }
    }
  }
  const auto& first = p->robots[0].points[0].samples[0];
  CHECK(first.wire_length_mm == 603.26971);
  CHECK(first.tcp_mm == Vec3(1384.59, -236.38, 819.10));
}
