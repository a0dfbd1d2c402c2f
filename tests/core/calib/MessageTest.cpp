// Core's structured messages: every message a solve produces carries the numbers, names and points its
// English text shows, the text is the one composed from those fields, the English lists (what the
// command line, JSON and report print) hold exactly the messages' texts, and real and synthetic data
// give the codes they should.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <set>

#include "calib/Calibration.h"
#include "calib/Message.h"
#include "calib/Text.h"
#include "session/CsvImport.h"
#include "session/History.h"
#include "support/DataSets.h"
#include "support/SyntheticCell.h"

using namespace wirecal;
using namespace wirecal::calib;
using wirecal::testing::paperData;
using wirecal::testing::robotCaliData;

namespace {

Problem load(const std::string& path) {
  auto r = session::importMeasurementCsvFile(path);
  REQUIRE(std::holds_alternative<session::Session>(r));
  auto p = std::get<session::Session>(r).toProblem("");
  REQUIRE(p.has_value());
  return *p;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The decimals the text shows each value with (see englishText()).
int decimals(MessageCode code, size_t i) {
  switch (code) {
    case MessageCode::AdviceAtBase:
    case MessageCode::AdviceAtPointOfUse:
      return i == 2 ? 0 : 2;
    case MessageCode::RotationDominatesBase:
    case MessageCode::RotationDominatesPointOfUse:
      return i == 0 ? 3 : 0;
    case MessageCode::AdviceSpread:
      return i == 0 ? 0 : 2;
    case MessageCode::OffsetExplainsResiduals:
      return i == 0 ? 1 : 2;
    default:
      return 2;
  }
}

// The message's text is composed from its fields and shows every one of them.
void checkMessage(const Message& m) {
  INFO(messageCodeName(m.code) << ": " << m.text);
  CHECK(m.code != MessageCode::None);  // every message of a solve has a code
  CHECK_FALSE(m.text.empty());
  CHECK(m.text == englishText(m));
  if (!m.robot.empty()) CHECK(contains(m.text, m.robot));
  if (!m.other.empty()) CHECK(contains(m.text, m.other));
  if (m.point > 0) CHECK(contains(m.text, "point " + std::to_string(m.point)));
  for (int i : m.ints)
    CHECK(contains(m.text, std::to_string(i)));
  for (size_t i = 0; i < m.values.size(); ++i)
    CHECK(contains(m.text, text::fixed(m.values[i], decimals(m.code, i))));
  if (!m.samples.empty()) CHECK(contains(m.text, text::joinInts(m.samples)));
  if (!m.stale.empty()) CHECK(contains(m.text, text::joinInts(m.stale)));
  for (const auto& n : m.names)
    CHECK(contains(m.text, n));
  CHECK(m.cause.size() <= 1);
  for (const auto& c : m.cause) {
    CHECK(contains(m.text, c.text));
    if (c.code != MessageCode::None) checkMessage(c);
  }
}

void checkList(const std::vector<std::string>& texts, const std::vector<Message>& messages) {
  REQUIRE(texts.size() == messages.size());
  for (size_t i = 0; i < texts.size(); ++i) {
    CHECK(texts[i] == messages[i].text);
    checkMessage(messages[i]);
  }
}

void checkOne(const std::string& text, const Message& m) {
  CHECK(text == m.text);
  if (!text.empty()) checkMessage(m);
}

// Every English text of a result has its message, and every message is sound; returns the codes seen.
std::multiset<MessageCode> checkResult(const CalibrationResult& res) {
  std::multiset<MessageCode> codes;
  checkOne(res.message, res.status_message);
  checkList(res.warnings, res.warning_messages);
  for (const auto& m : res.warning_messages)
    codes.insert(m.code);
  for (const auto& r : res.robots) {
    checkList(r.uncertainty_advice, r.advice_messages);
    for (const auto& m : r.advice_messages)
      codes.insert(m.code);
    checkOne(r.tool_frame_note, r.tool_frame_message);
    for (const auto& p : r.points) {
      checkOne(p.fit.error, p.fit.error_message);
      checkList(p.fit.warnings, p.fit.warning_messages);
    }
  }
  for (const auto& s : res.checks.split_half) {
    checkOne(s.note, s.note_message);
    checkOne(s.halves, s.halves_message);
    checkList(s.warnings, s.warning_messages);
    for (const Message* m : {&s.note_message, &s.halves_message})
      if (!m->empty()) codes.insert(m->code);
    for (const auto& m : s.warning_messages)
      codes.insert(m.code);
  }
  return codes;
}

const Message* findCode(const std::vector<Message>& list, MessageCode code) {
  const auto it = std::find_if(list.begin(), list.end(), [&](const Message& m) { return m.code == code; });
  return it == list.end() ? nullptr : &*it;
}

}  // namespace

TEST_CASE("Every message code has a name and an English text", "[message]") {
  std::set<std::string> names;
  for (int i = 1; i < kMessageCodeCount; ++i) {
    const auto code = static_cast<MessageCode>(i);
    INFO("code " << i);
    CHECK(names.insert(messageCodeName(code)).second);
    Message m;
    m.code = code;
    CHECK_FALSE(englishText(m).empty());  // even without its fields: no crash, a sentence
  }
  CHECK(std::string(messageCodeName(MessageCode::PointCoplanar)) == "PointCoplanar");
  // A text without a code stays as it is.
  CHECK(englishText(plainMessage("as typed")) == "as typed");
}

TEST_CASE("The paper's two robots: the messages and their numbers", "[message][paper]") {
  const auto res = solveCalibration(load(paperData("dual_robot.csv")), CalibrationOptions{});
  REQUIRE(res.ok());
  const auto codes = checkResult(res);
  CHECK(res.status_message.code == MessageCode::Solved);
  CHECK(res.status_message.ints == std::vector<int>{2});
  CHECK(res.status_message.other == "joint");
  CHECK(codes.count(MessageCode::RejectedSamples) == 1);
  CHECK(codes.count(MessageCode::PointCoplanar) == 1);
  CHECK(codes.count(MessageCode::DistanceSpread) == 2);
  CHECK(codes.count(MessageCode::AdviceAtBase) == 1);
  CHECK(codes.count(MessageCode::RotationDominatesBase) == 1);
  CHECK(codes.count(MessageCode::AdviceSpread) == 1);
  CHECK(codes.count(MessageCode::SplitHalfTooFewSamples) == 1);
  CHECK(codes.count(MessageCode::SplitHalfSamples) == 1);
  CHECK(res.warning_messages.size() == 4);

  // ABB point 3: samples 6, 7 and 10 rejected, 6 a stale reading.
  const Message* rej = findCode(res.warning_messages, MessageCode::RejectedSamples);
  REQUIRE(rej);
  CHECK(rej->robot == "ABB");
  CHECK(rej->point == 3);
  CHECK(rej->samples == std::vector<int>{6, 7, 10});
  CHECK(rej->stale == std::vector<int>{6});
  CHECK_THAT(rej->text, Catch::EndsWith("; check them, re-teach or re-enable them if they are right"));
  Message one = *rej;  // one sample: the sentence in the singular
  one.samples = {7};
  one.stale.clear();
  CHECK(composed(one).text ==
        "ABB point 3: rejected sample 7; check it, re-teach or re-enable it if it is right");
  // KUKA point 3 is nearly coplanar: the numbers are the fit's own.
  const Message* cop = findCode(res.warning_messages, MessageCode::PointCoplanar);
  REQUIRE(cop);
  CHECK(cop->robot == "KUKA");
  CHECK(cop->point == 3);
  const PointFit& kuka3 = res.findRobot("KUKA")->findPoint(3)->fit;
  CHECK(cop->values == std::vector<double>{kuka3.thickness_mm, kuka3.extent_mm, kuka3.normal_sd_mm});
  CHECK(cop->text == "KUKA " + kuka3.warning_messages.at(0).text);
  // The distance spreads are the checks' numbers.
  int spreads = 0;
  for (const auto& m : res.warning_messages) {
    if (m.code != MessageCode::DistanceSpread) continue;
    ++spreads;
    REQUIRE(m.ints.size() == 2);
    bool found = false;
    for (const auto& d : res.checks.inter_point_distances)
      found |=
          d.point_a == m.ints[0] && d.point_b == m.ints[1] && m.values == std::vector<double>{d.spread_mm};
    CHECK(found);
  }
  CHECK(spreads == 2);
  // The advice is about KUKA's base origin, with its uncertainty figures.
  const auto& kuka = *res.findRobot("KUKA");
  REQUIRE(kuka.advice_messages.size() == 3);
  const Message& at = kuka.advice_messages[0];
  CHECK(at.code == MessageCode::AdviceAtBase);
  CHECK(at.robot == "KUKA");
  REQUIRE(at.values.size() == 5);
  CHECK(at.values[0] == kuka.at_tool.sd_mm);
  CHECK(at.values[1] == kuka.at_tool.r95_mm);
  CHECK(at.values[3] == kuka.at_origin.sd_mm);
  CHECK(at.values[4] == kuka.at_origin.r95_mm);
  CHECK(kuka.advice_messages[1].code == MessageCode::RotationDominatesBase);
  CHECK(kuka.advice_messages[2].code == MessageCode::AdviceSpread);
  // Split-half: ABB point 3 kept 7 samples; KUKA's halves are samples 1-5 and 6-10.
  const auto& sh = res.checks.split_half;
  REQUIRE(sh.size() == 2);
  CHECK(sh[0].note_message.code == MessageCode::SplitHalfTooFewSamples);
  CHECK(sh[0].note_message.point == 3);
  CHECK(sh[0].note_message.ints == std::vector<int>{7});
  CHECK(sh[1].halves_message.code == MessageCode::SplitHalfSamples);
  CHECK(sh[1].halves_message.ints == std::vector<int>{1, 5, 6, 10});
}

TEST_CASE("The paper's data with a point of use, in paper mode, single robot and RobotCali",
          "[message][paper]") {
  const Problem dual = load(paperData("dual_robot.csv"));
  CalibrationOptions o;
  o.point_of_use_mm = Vec3(1200, 0, 300);
  auto codes = checkResult(solveCalibration(dual, o));
  CHECK(codes.count(MessageCode::AdviceAtPointOfUse) == 1);
  CHECK(codes.count(MessageCode::AdviceAtBase) == 0);

  o = CalibrationOptions{};
  o.frame_method = FrameMethod::Paper;
  const auto paper = solveCalibration(dual, o);
  REQUIRE(paper.ok());
  codes = checkResult(paper);
  CHECK(codes.count(MessageCode::PaperNotRigid) == 1);
  CHECK(codes.count(MessageCode::PointCoplanarMirror) == 1);

  const auto single = solveCalibration(load(paperData("single_robot.csv")), CalibrationOptions{});
  REQUIRE(single.ok());
  codes = checkResult(single);
  CHECK(codes.count(MessageCode::RejectedSamples) == 1);
  CHECK(single.warning_messages.at(0).samples == std::vector<int>{7});
  CHECK(codes.count(MessageCode::SplitHalfWarning) == 1);
  const auto& w = single.checks.split_half.at(0).warning_messages.at(0);
  CHECK(w.ints == std::vector<int>{2});
  REQUIRE(w.cause.size() == 1);
  // The half's teach points lie flat (whether a mirror of the half's fit is found depends on the starts).
  CHECK(
      (w.cause[0].code == MessageCode::PointCoplanar || w.cause[0].code == MessageCode::PointCoplanarMirror));
  CHECK(w.cause[0].point == 1);

  const auto one = solveCalibration(load(robotCaliData("irb120_single_point.csv")), CalibrationOptions{});
  REQUIRE(one.ok());
  codes = checkResult(one);
  CHECK(codes.count(MessageCode::RobotNoToolFrame) == 1);
  CHECK(codes.count(MessageCode::SplitHalfNeedsPoints) == 1);
  const auto& tf = one.robots.at(0).tool_frame_message;
  CHECK(tf.code == MessageCode::NoToolFrameNeedsPoints);
  CHECK(tf.robot == "IRB120");
  CHECK(tf.ints == std::vector<int>{1});
}

TEST_CASE("Synthetic faults give their codes with their numbers", "[message]") {
  testing::CellSpec spec;
  spec.seed = 41;
  spec.names = {"ABB", "KUKA"};
  spec.outliers = {{1, 0, 3}};
  spec.stale = {{1, 1, 5}};
  spec.coplanar = {{1, 2}};
  testing::Cell cell = testing::makeCell(spec);
  // A held-out sample 5 mm off: the acceptance gate fails.
  auto held = cell.problem.robots[0].points[1].samples.back();
  held.sample += 1;
  held.validation = true;
  held.wire_length_mm += 5.0;
  cell.problem.robots[0].points[1].samples.push_back(held);
  const auto res = solveCalibration(cell.problem, CalibrationOptions{});
  REQUIRE(res.ok());
  const auto codes = checkResult(res);
  CHECK(codes.count(MessageCode::AcceptanceFailed) == 1);
  CHECK(codes.count(MessageCode::RejectedSamples) == 2);
  CHECK(codes.count(MessageCode::PointCoplanar) + codes.count(MessageCode::PointCoplanarMirror) == 1);
  const Message* acc = findCode(res.warning_messages, MessageCode::AcceptanceFailed);
  REQUIRE(acc);
  REQUIRE(res.checks.validation.samples.size() == 1);
  const auto& v = res.checks.validation.samples[0];
  CHECK(acc->robot == "ABB");
  CHECK(acc->point == 2);
  CHECK(acc->ints == std::vector<int>{held.sample});
  CHECK(acc->values == std::vector<double>{v.measured_mm, v.predicted_mm, v.threshold_mm});

  // Teaching not complete: the robot, the point and the count.
  testing::Cell partial = testing::makeCell(spec);
  partial.problem.robots[1].points[2].samples.resize(3);
  const Message m = problemMessage(partial.problem);
  CHECK(m.code == MessageCode::ProblemTooFewSamples);
  CHECK(m.robot == "KUKA");
  CHECK(m.point == 3);
  CHECK(m.ints == std::vector<int>{3});
  CHECK(m.text == validateProblem(partial.problem));
  checkMessage(m);
  const auto fitted = fitAvailablePoints(partial.problem, CalibrationOptions{});
  CHECK(fitted.status_message.code == MessageCode::ProblemTooFewSamples);
  checkResult(fitted);
  CHECK(problemMessage(cell.problem).empty());

  // Collinear points: the failure says which robots and why, in every frame method.
  testing::CellSpec line = spec;
  line.outliers.clear();
  line.stale.clear();
  line.coplanar.clear();
  line.points_G = {Vec3(0, 0, 170), Vec3(0, 0, 85), Vec3(0, 0, 10)};
  const testing::Cell collinear = testing::makeCell(line);
  for (FrameMethod method : {FrameMethod::Joint, FrameMethod::Register, FrameMethod::Points}) {
    CalibrationOptions o;
    o.frame_method = method;
    const auto failed = solveCalibration(collinear.problem, o);
    INFO(frameMethodName(method) << ": " << failed.message);
    REQUIRE_FALSE(failed.ok());
    checkResult(failed);
    const Message& s = failed.status_message;
    CHECK(s.code == MessageCode::CannotRelate);
    CHECK(s.robot == "KUKA");
    CHECK(s.other == "ABB");
    REQUIRE(s.cause.size() == 1);
    if (method == FrameMethod::Points) {
      CHECK(s.cause[0].code == MessageCode::NoToolFrame);
      REQUIRE(s.cause[0].cause.size() == 1);
      CHECK(s.cause[0].cause[0].code == MessageCode::ToolXAxisUndefined);
    } else {
      CHECK(s.cause[0].code == MessageCode::RegistrationCollinear);
    }
  }

  // Invalid options: the option's own reason, as text.
  CalibrationOptions bad;
  bad.frame_method = FrameMethod::Register;
  bad.estimate_offset = true;
  const auto refused = solveCalibration(cell.problem, bad);
  CHECK(refused.status_message.code == MessageCode::InvalidOptions);
  REQUIRE(refused.status_message.cause.size() == 1);
  CHECK(refused.status_message.cause[0].code == MessageCode::None);
  CHECK(refused.message == "invalid options: " + refused.status_message.cause[0].text);
}

TEST_CASE("A point that cannot be fitted says which robot and point, and how many samples", "[message]") {
  PointData pd;
  pd.point = 2;
  for (int j = 1; j <= 3; ++j) {
    Observation o;
    o.sample = j;
    o.tcp_mm = Vec3(1000.0 + j, 0, 0);
    o.wire_length_mm = 500;
    pd.samples.push_back(o);
  }
  const auto fit = fitPoint(pd, MultilaterationOptions{});
  const PointFit& f = fit.candidates.at(0);
  REQUIRE_FALSE(f.ok);
  CHECK(f.error_message.code == MessageCode::PointTooFewSamples);
  CHECK(f.error_message.point == 2);
  CHECK(f.error_message.ints == std::vector<int>{3});
  CHECK(f.error == f.error_message.text);
  checkMessage(f.error_message);
  const Message named = forRobot(f.error_message, "KUKA");
  CHECK(named.text == "KUKA " + f.error);
  checkMessage(named);

  SECTION("when stale readings took the others, the message says so") {
    // Seven poses far apart; the wire reading of the last four repeats the third's bit for bit.
    pd.samples.clear();
    for (int j = 1; j <= 7; ++j) {
      Observation o;
      o.sample = j;
      o.tcp_mm = Vec3(1000.0 + 100 * j, 50.0 * (j % 3), 30.0 * (j % 2));
      o.wire_length_mm = j <= 3 ? 500.0 + j : 503.0;
      pd.samples.push_back(o);
    }
    const auto g = fitPoint(pd, MultilaterationOptions{});
    const PointFit& h = g.candidates.at(0);
    REQUIRE_FALSE(h.ok);
    CHECK(h.error_message.code == MessageCode::PointTooFewSamples);
    CHECK(h.error_message.ints == std::vector<int>{3, 4});
    CHECK_THAT(h.error, Catch::Contains("usable samples 3, at least 4") &&
                            Catch::Contains("rejected as stale readings 4"));
    checkMessage(h.error_message);
  }
}

TEST_CASE("Comparing stored results: the reason as a message", "[message]") {
  session::StoredResult a, b;
  a.ok = true;
  b.ok = false;
  auto c = session::compareResults(a, b);
  CHECK(c.note_message.code == MessageCode::CompareNotSuccessful);
  CHECK(c.note == c.note_message.text);
  b.ok = true;
  a.reference = "ABB";
  b.reference = "KUKA";
  c = session::compareResults(a, b);
  CHECK(c.note_message.code == MessageCode::CompareDifferentReference);
  CHECK(c.note_message.robot == "ABB");
  CHECK(c.note_message.other == "KUKA");
  checkMessage(c.note_message);
  b.reference = "ABB";
  c = session::compareResults(a, b);
  CHECK(c.note_message.code == MessageCode::CompareNoCommonRobot);
  CHECK(c.note == c.note_message.text);
  session::StoredRobot kuka;
  kuka.name = "KUKA";
  kuka.has_pose = true;
  a.robots.push_back(kuka);
  c = session::compareResults(a, b);
  CHECK(c.note_message.code == MessageCode::CompareMissingRobots);
  CHECK(c.note_message.names == std::vector<std::string>{"KUKA"});
  checkMessage(c.note_message);
}

TEST_CASE("Numbers in messages are printed as printf's %.*f", "[message]") {
  // text::fixed rounds most numbers itself and leaves the rest (near a half, huge, non-finite) to
  // std::to_chars; printf of the C library is the independent reference, on random magnitudes from
  // 1e-4 to 1e11 and on values next to the halves where the rounding direction is decided.
  auto reference = [](double v, int d) {
    char buf[512];
    std::snprintf(buf, sizeof buf, "%.*f", d, v);
    return std::string(buf);
  };
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(-1, 1);
  int differ = 0, n = 0;
  auto check = [&](double v, int d) {
    ++n;
    if (text::fixed(v, d) != reference(v, d) && differ++ < 5) FAIL_CHECK(v << " with " << d << " decimals");
  };
  for (int i = 0; i < 40000; ++i) {
    const int d = i % 7;
    check(u(rng) * std::pow(10.0, static_cast<int>(rng() % 16) - 4), d);
    const double half = (std::floor(u(rng) * 1e5) + 0.5) / std::pow(10.0, d);
    for (double v : {half, std::nextafter(half, 1e300), std::nextafter(half, -1e300)})
      check(v, d);
  }
  for (double v : {0.0, -0.0, 0.005, -0.005, 0.015, 0.125, -0.125, -0.0049, 9.995, 1e12, 1099511627775.9,
                   1e300, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    for (int d = 0; d <= 8; ++d)
      check(v, d);
  CHECK(differ == 0);
  CHECK(n > 160000);
}
