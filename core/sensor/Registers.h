#pragma once
// Register-level encoding of a wire-length value, and Modbus frames at the byte level.
// Plain C++: no libmodbus here, so the decoding can be checked against wire-level vectors on its own.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace wirecal::sensor {

enum class DataType { U16, S16, U32, S32, Float32 };
// Byte order of the value's big-endian bytes A B C D across the registers: ABCD = high word first,
// CDAB = low word first (word swap), BADC = bytes swapped in each word, DCBA = both.
// For 16-bit types only the byte order within the word counts (ABCD/CDAB: AB, BADC/DCBA: BA).
enum class WordOrder { ABCD, CDAB, BADC, DCBA };

int registerCount(DataType t);
const char* dataTypeName(DataType t);
const char* wordOrderName(WordOrder o);
std::optional<DataType> dataTypeFromString(const std::string& s);
std::optional<WordOrder> wordOrderFromString(const std::string& s);

// The raw value (counts, or the float's value) held by registerCount(t) registers.
double decodeRegisters(std::span<const uint16_t> regs, DataType t, WordOrder o);
// The registers holding `value` (rounded and clamped to the type's range for integer types).
std::vector<uint16_t> encodeRegisters(double value, DataType t, WordOrder o);

// Register words as upper-case hex, space separated ("0001 E240"): the `raw` column of a capture.
std::string registersHex(std::span<const uint16_t> regs);

// Modbus RTU CRC-16 (polynomial 0xA001, initial 0xFFFF); transmitted low byte first.
uint16_t crc16(std::span<const uint8_t> bytes);

// The RTU request frame for reading `count` registers (function 3 or 4) from `address`.
std::vector<uint8_t> rtuReadRequest(int unit, int function, int address, int count);

// A parsed RTU reply to a read request: the registers, or what is wrong with the frame.
struct RtuReply {
  std::vector<uint16_t> registers;
  int exception = 0;  // Modbus exception code when the function code has its high bit set
  std::string error;  // empty when the frame is valid
};
RtuReply parseRtuReadReply(std::span<const uint8_t> frame, int unit, int function, int count);

}  // namespace wirecal::sensor
