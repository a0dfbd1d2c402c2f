// Register decoding and Modbus frames against the wire-level vectors of the sensor documentation.

#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include "sensor/Registers.h"

using namespace wirecal::sensor;

namespace {
std::vector<uint8_t> bytes(std::initializer_list<int> b) {
  std::vector<uint8_t> out;
  for (int x : b)
    out.push_back(static_cast<uint8_t>(x));
  return out;
}
}  // namespace

TEST_CASE("Read requests match the documented wire bytes, CRC included", "[sensor]") {
  CHECK(rtuReadRequest(1, 3, 0, 2) == bytes({0x01, 0x03, 0x00, 0x00, 0x00, 0x02, 0xC4, 0x0B}));
  CHECK(rtuReadRequest(1, 4, 0, 2) == bytes({0x01, 0x04, 0x00, 0x00, 0x00, 0x02, 0x71, 0xCB}));
}

TEST_CASE("The documented u32 reply decodes to 123456 counts", "[sensor]") {
  const auto frame = bytes({0x01, 0x03, 0x04, 0x00, 0x01, 0xE2, 0x40, 0xE2, 0xA3});
  const RtuReply r = parseRtuReadReply(frame, 1, 3, 2);
  REQUIRE(r.error.empty());
  REQUIRE(r.registers == std::vector<uint16_t>{0x0001, 0xE240});
  CHECK(decodeRegisters(r.registers, DataType::U32, WordOrder::ABCD) == 123456.0);
  CHECK(registersHex(r.registers) == "0001 E240");
}

TEST_CASE("The documented float32 reply decodes to 1226.5 mm", "[sensor]") {
  const auto frame = bytes({0x01, 0x04, 0x04, 0x44, 0x99, 0x50, 0x00, 0x03, 0x5B});
  const RtuReply r = parseRtuReadReply(frame, 1, 4, 2);
  REQUIRE(r.error.empty());
  CHECK(decodeRegisters(r.registers, DataType::Float32, WordOrder::ABCD) == 1226.5);
}

TEST_CASE("Corrupted, foreign and exception replies are recognised", "[sensor]") {
  auto frame = bytes({0x01, 0x03, 0x04, 0x00, 0x01, 0xE2, 0x40, 0xE2, 0xA3});
  auto bad = frame;
  bad[4] ^= 0x10;
  CHECK(parseRtuReadReply(bad, 1, 3, 2).error == "CRC mismatch");
  CHECK_THAT(parseRtuReadReply(frame, 2, 3, 2).error, Catch::Contains("from unit 1"));
  CHECK_THAT(parseRtuReadReply(frame, 1, 3, 1).error, Catch::Contains("expected 2"));
  // Exception 02 to function 03, with its CRC computed here from the polynomial definition.
  std::vector<uint8_t> ex = bytes({0x01, 0x83, 0x02});
  const uint16_t c = crc16(ex);
  ex.push_back(static_cast<uint8_t>(c & 0xFF));
  ex.push_back(static_cast<uint8_t>(c >> 8));
  const RtuReply r = parseRtuReadReply(ex, 1, 3, 2);
  CHECK(r.exception == 2);
  CHECK(parseRtuReadReply(bytes({0x01, 0x03}), 1, 3, 2).error.find("too short") != std::string::npos);
}

TEST_CASE("The four word orders place the bytes A B C D as documented", "[sensor]") {
  // 0x12345678: A = 12, B = 34, C = 56, D = 78.
  const double v = static_cast<double>(0x12345678);
  CHECK(encodeRegisters(v, DataType::U32, WordOrder::ABCD) == std::vector<uint16_t>{0x1234, 0x5678});
  CHECK(encodeRegisters(v, DataType::U32, WordOrder::CDAB) == std::vector<uint16_t>{0x5678, 0x1234});
  CHECK(encodeRegisters(v, DataType::U32, WordOrder::BADC) == std::vector<uint16_t>{0x3412, 0x7856});
  CHECK(encodeRegisters(v, DataType::U32, WordOrder::DCBA) == std::vector<uint16_t>{0x7856, 0x3412});
  const uint16_t cdab[2] = {0x5678, 0x1234};
  CHECK(decodeRegisters(cdab, DataType::U32, WordOrder::CDAB) == v);
  CHECK(decodeRegisters(cdab, DataType::U32, WordOrder::ABCD) == static_cast<double>(0x56781234));
  // 1226.5f = 0x44995000.
  const uint16_t f_badc[2] = {0x9944, 0x0050};
  CHECK(decodeRegisters(f_badc, DataType::Float32, WordOrder::BADC) == 1226.5);
  const uint16_t f_dcba[2] = {0x0050, 0x9944};
  CHECK(decodeRegisters(f_dcba, DataType::Float32, WordOrder::DCBA) == 1226.5);
}

TEST_CASE("Signed and 16-bit types decode with their sign and byte order", "[sensor]") {
  const uint16_t minus_one[1] = {0xFFFF};
  CHECK(decodeRegisters(minus_one, DataType::S16, WordOrder::ABCD) == -1.0);
  CHECK(decodeRegisters(minus_one, DataType::U16, WordOrder::ABCD) == 65535.0);
  const uint16_t w[1] = {0x0102};
  CHECK(decodeRegisters(w, DataType::U16, WordOrder::ABCD) == 258.0);
  CHECK(decodeRegisters(w, DataType::U16, WordOrder::BADC) == 513.0);
  const uint16_t s32[2] = {0xFFFE, 0x1DC0};  // -123456 = 0xFFFE1DC0
  CHECK(decodeRegisters(s32, DataType::S32, WordOrder::ABCD) == -123456.0);
  CHECK(encodeRegisters(-123456, DataType::S32, WordOrder::CDAB) == std::vector<uint16_t>{0x1DC0, 0xFFFE});
  // Integer encodings clamp at the type's range instead of wrapping.
  CHECK(encodeRegisters(70000, DataType::U16, WordOrder::ABCD) == std::vector<uint16_t>{0xFFFF});
  CHECK(encodeRegisters(-5, DataType::U32, WordOrder::ABCD) == std::vector<uint16_t>{0, 0});
  // Too few registers is not a value.
  CHECK(std::isnan(decodeRegisters(std::span<const uint16_t>(w, 1), DataType::Float32, WordOrder::ABCD)));
}

TEST_CASE("Random values survive every type and word order", "[sensor]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> len(0, 10000);
  for (auto o : {WordOrder::ABCD, WordOrder::CDAB, WordOrder::BADC, WordOrder::DCBA}) {
    for (int i = 0; i < 200; ++i) {
      const double mm = len(rng);
      const float f = static_cast<float>(mm);
      CHECK(decodeRegisters(encodeRegisters(mm, DataType::Float32, o), DataType::Float32, o) ==
            static_cast<double>(f));
      const double counts = std::round(mm * 100);
      CHECK(decodeRegisters(encodeRegisters(counts, DataType::U32, o), DataType::U32, o) == counts);
      CHECK(decodeRegisters(encodeRegisters(-counts, DataType::S32, o), DataType::S32, o) == -counts);
      const double small = std::round(mm) - 5000;
      CHECK(decodeRegisters(encodeRegisters(small, DataType::S16, o), DataType::S16, o) == small);
    }
  }
}

TEST_CASE("Names of types and orders parse back", "[sensor]") {
  for (auto t : {DataType::U16, DataType::S16, DataType::U32, DataType::S32, DataType::Float32})
    CHECK(dataTypeFromString(dataTypeName(t)) == t);
  for (auto o : {WordOrder::ABCD, WordOrder::CDAB, WordOrder::BADC, WordOrder::DCBA})
    CHECK(wordOrderFromString(wordOrderName(o)) == o);
  CHECK(wordOrderFromString("cdab") == WordOrder::CDAB);
  CHECK_FALSE(dataTypeFromString("double"));
  CHECK_FALSE(wordOrderFromString("ABDC"));
}
