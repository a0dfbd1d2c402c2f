// Core's messages as the wizard words them: in English exactly core's text (the English wizard says what
// the command line says), in German and Chinese a translation of every code, with every number in the
// language's locale and no placeholder left.

#include <catch2/catch.hpp>

#include <QApplication>
#include <QLocale>
#include <QRegularExpression>

#include "ui/wizard/CoreText.h"
#include "ui/wizard/Language.h"

using namespace wirecal;
using namespace wirecal::ui;
using calib::Message;
using calib::MessageCode;

namespace {

// A message of the code with every field set (each code shows the ones it uses).
Message example(MessageCode code) {
  Message m;
  m.code = code;
  m.robot = "KUKA";
  m.other = "ABB";
  m.point = 3;
  m.ints = {7, 8, 9, 10};
  m.values = {1.234, 2.468, 1594.4, 3.71, 5.17};
  m.samples = {6, 7, 10};
  m.stale = {6};
  m.names = {"KUKA", "ABB"};
  m.cause.push_back(calib::message(MessageCode::ToolZAxisUndefined));
  return calib::composed(std::move(m));
}

// Every code, and the variants a code words differently (one or several, with or without a detail).
std::vector<Message> examples() {
  std::vector<Message> out;
  for (int i = 1; i < calib::kMessageCodeCount; ++i)
    out.push_back(example(static_cast<MessageCode>(i)));
  Message m = example(MessageCode::Solved);
  m.ints = {1};
  out.push_back(calib::composed(m));
  m = example(MessageCode::NoToolFrameNeedsPoints);
  m.ints = {1};
  out.push_back(calib::composed(m));
  for (bool stale : {false, true})
    for (size_t n : {1, 3}) {
      m = example(MessageCode::RejectedSamples);
      m.samples.resize(n);
      if (!stale) m.stale.clear();
      out.push_back(calib::composed(m));
    }
  m = example(MessageCode::ExportNoToolFrame);
  m.cause.clear();
  out.push_back(calib::composed(m));
  m = calib::forRobot(calib::pointMessage(MessageCode::PointNotConverged, 2), "ABB");
  out.push_back(m);
  m = example(MessageCode::PointCoplanar);
  m.robot.clear();
  out.push_back(calib::composed(m));
  return out;
}

QString english(const Message& m) {
  return QString::fromStdString(m.text);
}

}  // namespace

TEST_CASE("Core's messages: English as core writes them, German and Chinese translated", "[language]") {
  const auto list = examples();
  REQUIRE(list.size() > static_cast<size_t>(calib::kMessageCodeCount));
  installLanguage(qApp, QStringLiteral("en"));
  for (const auto& m : list) {
    INFO(calib::messageCodeName(m.code) << ": " << m.text);
    CHECK(messageText(m) == english(m));
  }
  // Without a code, or with one this wizard does not know, core's text is shown.
  CHECK(messageText(calib::plainMessage("as core says it")) == QStringLiteral("as core says it"));
  Message unknown = example(MessageCode::PointCoplanar);
  unknown.code = static_cast<MessageCode>(calib::kMessageCodeCount);
  CHECK(messageText(unknown) == english(example(MessageCode::PointCoplanar)));

  static const QRegularExpression placeholder(QStringLiteral("%\\d"));
  for (const char* code : {"de", "zh_CN"}) {
    INFO("language " << code);
    REQUIRE(installLanguage(qApp, QLatin1String(code)) == QLatin1String(code));
    for (const auto& m : list) {
      const QString t = messageText(m);
      INFO(calib::messageCodeName(m.code) << ": " << t.toStdString());
      CHECK(t != english(m));
      CHECK_FALSE(t.contains(placeholder));
      // The numbers the English text shows, in the language's locale (German: decimal comma).
      if (m.code == MessageCode::AcceptanceFailed)
        for (size_t i = 0; i < 3; ++i)  // measured, predicted, allowed
          CHECK(t.contains(QLocale().toString(m.values[i], 'f', 2)));
      if (!m.robot.empty() && english(m).contains(QString::fromStdString(m.robot)))
        CHECK(t.contains(QString::fromStdString(m.robot)));
    }
    if (QLatin1String(code) == QLatin1String("de")) {
      const QString t = messageText(example(MessageCode::AdviceAtBase));
      INFO(t.toStdString());
      CHECK(t.contains(QStringLiteral("1,23 mm")));
      CHECK(t.contains(QStringLiteral("1594 mm")));
    }
    // Capture refusals and sample states.
    sensor::Capture c;
    c.refusal = sensor::CaptureRefusal::NotSteady;
    c.spread_mm = 0.734;
    c.limit_mm = 0.5;
    c.error = "the reading is not steady (sd 0.73 mm, limit 0.50 mm): wait until the robot stands still";
    const QString steady = captureText(c);
    CHECK_FALSE(steady.contains(QStringLiteral("steady")));
    CHECK(steady.contains(QLocale().toString(0.73, 'f', 2)));
    // Sensor settings problems: every one translated, its number kept as it is.
    for (int i = 1; i < sensor::kConfigIssueCount; ++i) {
      sensor::SensorConfig::Check k;
      k.issue = static_cast<sensor::ConfigIssue>(i);
      k.value = 65536;
      k.text = sensor::configIssueText(k.issue, k.value);
      const QString t = configIssueText(k);
      INFO(k.text << " -> " << t.toStdString());
      CHECK(t != QString::fromStdString(k.text));
      if (k.text.find("65536") != std::string::npos) CHECK(t.contains(QStringLiteral("65536")));
    }
    for (auto s : {calib::SampleStatus::Used, calib::SampleStatus::Outlier, calib::SampleStatus::Stale,
                   calib::SampleStatus::Disabled, calib::SampleStatus::Validation})
      CHECK(sampleStatusText(s) != QLatin1String(calib::sampleStatusName(s)));
  }
  installLanguage(qApp, QStringLiteral("en"));
  sensor::Capture c;
  c.refusal = sensor::CaptureRefusal::TooFewReadings;
  c.readings = 3;
  c.readings_needed = 10;
  CHECK(
      captureText(c) ==
      QStringLiteral("Cannot capture yet: 3 of 10 readings since the robot moved or the last fault; wait."));
  CHECK(sampleStatusText(calib::SampleStatus::Outlier) == QStringLiteral("outlier"));
  // In English, a settings problem reads exactly as core writes it.
  for (int i = 0; i < sensor::kConfigIssueCount; ++i) {
    sensor::SensorConfig::Check k;
    k.issue = static_cast<sensor::ConfigIssue>(i);
    k.value = 65536;
    k.text = sensor::configIssueText(k.issue, k.value);
    CHECK(configIssueText(k) == QString::fromStdString(k.text));
  }
}
