#include "sensor/Registers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace wirecal::sensor {

namespace {

// The value's bytes A B C D (big-endian) placed into registers for the given order.
void placeBytes(const uint8_t b[4], WordOrder o, uint16_t out[2]) {
  auto word = [](uint8_t hi, uint8_t lo) { return static_cast<uint16_t>((hi << 8) | lo); };
  switch (o) {
    case WordOrder::ABCD:
      out[0] = word(b[0], b[1]);
      out[1] = word(b[2], b[3]);
      break;
    case WordOrder::CDAB:
      out[0] = word(b[2], b[3]);
      out[1] = word(b[0], b[1]);
      break;
    case WordOrder::BADC:
      out[0] = word(b[1], b[0]);
      out[1] = word(b[3], b[2]);
      break;
    case WordOrder::DCBA:
      out[0] = word(b[3], b[2]);
      out[1] = word(b[1], b[0]);
      break;
  }
}

void takeBytes(const uint16_t r[2], WordOrder o, uint8_t b[4]) {
  auto hi = [](uint16_t w) { return static_cast<uint8_t>(w >> 8); };
  auto lo = [](uint16_t w) { return static_cast<uint8_t>(w & 0xFF); };
  switch (o) {
    case WordOrder::ABCD:
      b[0] = hi(r[0]), b[1] = lo(r[0]), b[2] = hi(r[1]), b[3] = lo(r[1]);
      break;
    case WordOrder::CDAB:
      b[0] = hi(r[1]), b[1] = lo(r[1]), b[2] = hi(r[0]), b[3] = lo(r[0]);
      break;
    case WordOrder::BADC:
      b[0] = lo(r[0]), b[1] = hi(r[0]), b[2] = lo(r[1]), b[3] = hi(r[1]);
      break;
    case WordOrder::DCBA:
      b[0] = lo(r[1]), b[1] = hi(r[1]), b[2] = lo(r[0]), b[3] = hi(r[0]);
      break;
  }
}

bool byteSwapped16(WordOrder o) {
  return o == WordOrder::BADC || o == WordOrder::DCBA;
}

uint16_t swap16(uint16_t w) {
  return static_cast<uint16_t>((w >> 8) | (w << 8));
}

}  // namespace

int registerCount(DataType t) {
  return t == DataType::U16 || t == DataType::S16 ? 1 : 2;
}

const char* dataTypeName(DataType t) {
  switch (t) {
    case DataType::U16:
      return "u16";
    case DataType::S16:
      return "s16";
    case DataType::U32:
      return "u32";
    case DataType::S32:
      return "s32";
    case DataType::Float32:
      return "float32";
  }
  return "?";
}

const char* wordOrderName(WordOrder o) {
  switch (o) {
    case WordOrder::ABCD:
      return "ABCD";
    case WordOrder::CDAB:
      return "CDAB";
    case WordOrder::BADC:
      return "BADC";
    case WordOrder::DCBA:
      return "DCBA";
  }
  return "?";
}

std::optional<DataType> dataTypeFromString(const std::string& s) {
  for (DataType t : {DataType::U16, DataType::S16, DataType::U32, DataType::S32, DataType::Float32})
    if (s == dataTypeName(t)) return t;
  if (s == "float") return DataType::Float32;
  return std::nullopt;
}

std::optional<WordOrder> wordOrderFromString(const std::string& s) {
  std::string u = s;
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return std::toupper(c); });
  for (WordOrder o : {WordOrder::ABCD, WordOrder::CDAB, WordOrder::BADC, WordOrder::DCBA})
    if (u == wordOrderName(o)) return o;
  return std::nullopt;
}

double decodeRegisters(std::span<const uint16_t> regs, DataType t, WordOrder o) {
  if (regs.size() < static_cast<size_t>(registerCount(t))) return std::numeric_limits<double>::quiet_NaN();
  if (registerCount(t) == 1) {
    const uint16_t w = byteSwapped16(o) ? swap16(regs[0]) : regs[0];
    return t == DataType::U16 ? static_cast<double>(w) : static_cast<double>(static_cast<int16_t>(w));
  }
  const uint16_t r[2] = {regs[0], regs[1]};
  uint8_t b[4] = {};
  takeBytes(r, o, b);
  const uint32_t u = (uint32_t{b[0]} << 24) | (uint32_t{b[1]} << 16) | (uint32_t{b[2]} << 8) | b[3];
  switch (t) {
    case DataType::U32:
      return static_cast<double>(u);
    case DataType::S32:
      return static_cast<double>(static_cast<int32_t>(u));
    case DataType::Float32: {
      float f;
      std::memcpy(&f, &u, sizeof f);
      return static_cast<double>(f);
    }
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

std::vector<uint16_t> encodeRegisters(double value, DataType t, WordOrder o) {
  auto clampRound = [value](double lo, double hi) {
    if (!std::isfinite(value)) return value > 0 ? hi : lo;
    return std::clamp(std::round(value), lo, hi);
  };
  if (registerCount(t) == 1) {
    uint16_t w = t == DataType::U16 ? static_cast<uint16_t>(clampRound(0, 65535))
                                    : static_cast<uint16_t>(static_cast<int16_t>(clampRound(-32768, 32767)));
    if (byteSwapped16(o)) w = swap16(w);
    return {w};
  }
  uint32_t u = 0;
  switch (t) {
    case DataType::U32:
      u = static_cast<uint32_t>(clampRound(0, 4294967295.0));
      break;
    case DataType::S32:
      u = static_cast<uint32_t>(static_cast<int32_t>(clampRound(-2147483648.0, 2147483647.0)));
      break;
    default: {
      const float f = static_cast<float>(value);
      std::memcpy(&u, &f, sizeof u);
    }
  }
  const uint8_t b[4] = {static_cast<uint8_t>(u >> 24), static_cast<uint8_t>(u >> 16),
                        static_cast<uint8_t>(u >> 8), static_cast<uint8_t>(u)};
  uint16_t r[2] = {};
  placeBytes(b, o, r);
  return {r[0], r[1]};
}

std::string registersHex(std::span<const uint16_t> regs) {
  std::string out;
  char buf[8];
  for (size_t i = 0; i < regs.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%04X", i ? " " : "", regs[i]);
    out += buf;
  }
  return out;
}

uint16_t crc16(std::span<const uint8_t> bytes) {
  uint16_t crc = 0xFFFF;
  for (uint8_t byte : bytes) {
    crc ^= byte;
    for (int k = 0; k < 8; ++k)
      crc = (crc & 1) ? static_cast<uint16_t>((crc >> 1) ^ 0xA001) : static_cast<uint16_t>(crc >> 1);
  }
  return crc;
}

std::vector<uint8_t> rtuReadRequest(int unit, int function, int address, int count) {
  std::vector<uint8_t> f = {static_cast<uint8_t>(unit),         static_cast<uint8_t>(function),
                            static_cast<uint8_t>(address >> 8), static_cast<uint8_t>(address & 0xFF),
                            static_cast<uint8_t>(count >> 8),   static_cast<uint8_t>(count & 0xFF)};
  const uint16_t crc = crc16(f);
  f.push_back(static_cast<uint8_t>(crc & 0xFF));
  f.push_back(static_cast<uint8_t>(crc >> 8));
  return f;
}

RtuReply parseRtuReadReply(std::span<const uint8_t> frame, int unit, int function, int count) {
  RtuReply r;
  if (frame.size() < 5) {
    r.error = "reply too short (" + std::to_string(frame.size()) + " bytes)";
    return r;
  }
  const uint16_t crc = crc16(frame.first(frame.size() - 2));
  const uint16_t got = static_cast<uint16_t>(frame[frame.size() - 2] | (frame[frame.size() - 1] << 8));
  if (crc != got) {
    r.error = "CRC mismatch";
    return r;
  }
  if (frame[0] != unit) {
    r.error = "reply from unit " + std::to_string(frame[0]) + ", expected " + std::to_string(unit);
    return r;
  }
  if (frame[1] == (function | 0x80)) {
    r.exception = frame[2];
    r.error = "Modbus exception " + std::to_string(frame[2]);
    return r;
  }
  if (frame[1] != function) {
    r.error = "reply to function " + std::to_string(frame[1]) + ", expected " + std::to_string(function);
    return r;
  }
  const size_t bytes = frame[2];
  if (bytes != static_cast<size_t>(2 * count) || frame.size() != 3 + bytes + 2) {
    r.error = "reply holds " + std::to_string(bytes) + " data bytes, expected " + std::to_string(2 * count);
    return r;
  }
  for (int i = 0; i < count; ++i)
    r.registers.push_back(static_cast<uint16_t>((frame[3 + 2 * i] << 8) | frame[4 + 2 * i]));
  return r;
}

}  // namespace wirecal::sensor
