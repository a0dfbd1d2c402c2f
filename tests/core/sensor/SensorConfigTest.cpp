// Sensor settings: validation messages and presets as JSON.

#include <catch2/catch.hpp>

#include "sensor/SensorConfig.h"

using namespace wirecal::sensor;

TEST_CASE("Built-in presets are valid and include float32 and u32 counts maps", "[sensor]") {
  const auto presets = builtInPresets();
  REQUIRE(presets.size() >= 3);
  for (const auto& p : presets)
    CHECK(p.validate() == "");
  const auto g = builtInPreset("generic-float32");
  REQUIRE(g);
  CHECK(g->type == DataType::Float32);
  const auto b = builtInPreset("briter-u32-rtu");
  REQUIRE(b);
  CHECK(b->transport == Transport::Rtu);
  CHECK(b->type == DataType::U32);
  CHECK(b->baud == 9600);
  CHECK(b->lengthFromRaw(123456) == Approx(1234.56));
  CHECK_FALSE(builtInPreset("nope"));
}

TEST_CASE("Invalid settings say what is wrong", "[sensor]") {
  SensorConfig c;
  c.port = 0;
  CHECK_THAT(c.validate(), Catch::Contains("port 0"));
  c = {};
  c.function = 6;
  CHECK_THAT(c.validate(), Catch::Contains("function"));
  c = {};
  c.scale = 0;
  CHECK_THAT(c.validate(), Catch::Contains("scale"));
  c = {};
  c.transport = Transport::Rtu;
  c.parity = 'X';
  CHECK_THAT(c.validate(), Catch::Contains("parity"));
  c = {};
  c.transport = Transport::Rtu;
  c.unit = 0;
  CHECK_THAT(c.validate(), Catch::Contains("1-247"));
  c = {};
  c.min_mm = 10;
  c.max_mm = 5;
  CHECK_THAT(c.validate(), Catch::Contains("min < max"));
  c = {};
  c.min_mm = -50;
  CHECK_THAT(c.validate(), Catch::Contains("never negative"));
  c = {};
  c.address = 65535;
  c.type = DataType::U32;
  CHECK_THAT(c.validate(), Catch::Contains("register address"));
}

TEST_CASE("Presets survive JSON and keep every field", "[sensor]") {
  SensorConfig c;
  c.name = "cell 4 sensor";
  c.transport = Transport::Rtu;
  c.device = "/dev/ttyUSB3";
  c.baud = 19200;
  c.parity = 'E';
  c.stop_bits = 2;
  c.unit = 17;
  c.function = 4;
  c.address = 100;
  c.type = DataType::S32;
  c.order = WordOrder::DCBA;
  c.scale = 0.04;
  c.offset_mm = -12.5;
  c.poll_interval_ms = 150;
  c.response_timeout_ms = 800;
  c.retries = 4;
  c.min_mm = 100;
  c.max_mm = 3000;
  c.max_jump_mm = 40;
  c.steady_window = 7;
  c.steady_threshold_mm = 0.3;
  c.capture_window = 5;
  c.stale_after_ms = 2000;
  c.expect_noise = true;
  std::string error;
  const auto back = presetsFromJson(presetsToJson({c, SensorConfig{}}), &error);
  REQUIRE(back);
  REQUIRE(back->size() == 2);
  const SensorConfig& d = (*back)[0];
  CHECK(d.name == c.name);
  CHECK(d.transport == c.transport);
  CHECK(d.device == c.device);
  CHECK(d.baud == c.baud);
  CHECK(d.parity == c.parity);
  CHECK(d.stop_bits == c.stop_bits);
  CHECK(d.unit == c.unit);
  CHECK(d.function == c.function);
  CHECK(d.address == c.address);
  CHECK(d.type == c.type);
  CHECK(d.order == c.order);
  CHECK(d.scale == c.scale);
  CHECK(d.offset_mm == c.offset_mm);
  CHECK(d.poll_interval_ms == c.poll_interval_ms);
  CHECK(d.response_timeout_ms == c.response_timeout_ms);
  CHECK(d.retries == c.retries);
  CHECK(d.min_mm == c.min_mm);
  CHECK(d.max_mm == c.max_mm);
  CHECK(d.max_jump_mm == c.max_jump_mm);
  CHECK(d.steady_window == c.steady_window);
  CHECK(d.steady_threshold_mm == c.steady_threshold_mm);
  CHECK(d.capture_window == c.capture_window);
  CHECK(d.stale_after_ms == c.stale_after_ms);
  CHECK(d.expect_noise == c.expect_noise);
}

TEST_CASE("Bad presets name the preset and the field", "[sensor]") {
  std::string error;
  CHECK_FALSE(presetsFromJson("{", &error));
  CHECK_THAT(error, Catch::Contains("not JSON"));
  CHECK_FALSE(presetsFromJson(R"({"schema":"other","presets":[]})", &error));
  CHECK_THAT(error, Catch::Contains("schema"));
  CHECK_FALSE(presetsFromJson(R"({"schema":"wirecal.sensor-presets/1","presets":[{"name":"a","port":"x"}]})",
                              &error));
  CHECK_THAT(error, Catch::Contains("'a'") && Catch::Contains("port"));
  CHECK_FALSE(presetsFromJson(
      R"({"schema":"wirecal.sensor-presets/1","presets":[{"name":"b","word_order":"ABDC"}]})", &error));
  CHECK_THAT(error, Catch::Contains("'b'") && Catch::Contains("word order"));
  CHECK_FALSE(
      presetsFromJson(R"({"schema":"wirecal.sensor-presets/1","presets":[{"name":"c","scale":0}]})", &error));
  CHECK_THAT(error, Catch::Contains("'c'") && Catch::Contains("scale"));
}

TEST_CASE("Each settings problem has its kind, its number and the text validate() gives", "[sensor]") {
  auto check = [](const SensorConfig& c, ConfigIssue issue, long value) {
    const auto k = c.check();
    CHECK(k.issue == issue);
    CHECK(k.value == value);
    CHECK(k.text == c.validate());
    CHECK(k.text == configIssueText(issue, value));
    CHECK_FALSE(k.text.empty());
  };
  SensorConfig c;
  CHECK(c.check().issue == ConfigIssue::None);
  CHECK(c.check().text.empty());
  c.port = 70000;
  check(c, ConfigIssue::TcpPort, 70000);
  CHECK_THAT(c.validate(), Catch::Contains("70000"));
  c = {};
  c.transport = Transport::Rtu;
  c.unit = 250;
  check(c, ConfigIssue::RtuUnit, 250);
  c = {};
  c.address = 65535;
  c.type = DataType::U32;
  check(c, ConfigIssue::Address, 65535);
  c = {};
  c.scale = 0;
  check(c, ConfigIssue::Scale, 0);
  c = {};
  c.host.clear();
  check(c, ConfigIssue::HostEmpty, 0);
  // Every issue has a sentence.
  for (int i = 1; i < kConfigIssueCount; ++i)
    CHECK_FALSE(configIssueText(static_cast<ConfigIssue>(i), 7).empty());
}
