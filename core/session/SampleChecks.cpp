#include "session/SampleChecks.h"

#include <cctype>
#include <cmath>

#include "session/CsvTable.h"

namespace wirecal::session {

bool beyondReach(double mm) {
  return !(std::abs(mm) <= kMaxReachMm);
}

std::optional<std::string> robotNameProblem(std::string_view name) {
  for (char ch : name)
    if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t')
      return std::string(
          "the robot name holds a control character (a byte below 0x20); enter the name as plain text");
  return std::nullopt;
}

namespace {

bool digitsAt(std::string_view t, size_t at, size_t n) {
  if (t.size() < at + n) return false;
  for (size_t i = at; i < at + n; ++i)
    if (t[i] < '0' || t[i] > '9') return false;
  return true;
}

}  // namespace

bool isIso8601(std::string_view t) {
  t = trimCsvBlanks(t);  // blanks around the time, as a quoted CSV field may keep them
  if (!(digitsAt(t, 0, 4) && t.size() >= 10 && t[4] == '-' && digitsAt(t, 5, 2) && t[7] == '-' &&
        digitsAt(t, 8, 2)))
    return false;
  size_t i = 10;
  if (i == t.size()) return true;
  if (!(t[i] == 'T' || t[i] == ' ') || !digitsAt(t, i + 1, 2) || t.size() < i + 6 || t[i + 3] != ':' ||
      !digitsAt(t, i + 4, 2))
    return false;
  i += 6;
  if (i < t.size() && t[i] == ':') {
    if (!digitsAt(t, i + 1, 2)) return false;
    i += 3;
    if (i < t.size() && (t[i] == '.' || t[i] == ',')) {
      ++i;
      const size_t start = i;
      while (i < t.size() && t[i] >= '0' && t[i] <= '9')
        ++i;
      if (i == start) return false;
    }
  }
  if (i == t.size()) return true;
  if (t[i] == 'Z') return i + 1 == t.size();
  if (t[i] != '+' && t[i] != '-') return false;
  const std::string_view z = t.substr(i + 1);
  return (z.size() == 2 && digitsAt(z, 0, 2)) || (z.size() == 4 && digitsAt(z, 0, 4)) ||
         (z.size() == 5 && digitsAt(z, 0, 2) && z[2] == ':' && digitsAt(z, 3, 2));
}

bool isHexWords(std::string_view t) {
  // Separated by the blanks a CSV field may carry (those trimCsvBlanks removes at its ends).
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  bool any = false;
  size_t i = 0;
  while (i < t.size()) {
    if (blank(t[i])) {
      ++i;
      continue;
    }
    if (t.size() > i + 1 && t[i] == '0' && (t[i + 1] == 'x' || t[i + 1] == 'X')) i += 2;
    const size_t start = i;
    while (i < t.size() && std::isxdigit(static_cast<unsigned char>(t[i])))
      ++i;
    if (i == start || i - start > 8 || (i < t.size() && !blank(t[i]))) return false;
    any = true;
  }
  return any;
}

}  // namespace wirecal::session
