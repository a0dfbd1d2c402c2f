#pragma once
// TCP positions as operators paste them from a teach pendant or a spreadsheet.

#include <cstddef>
#include <optional>
#include <string>

#include "geometry/Transform.h"

namespace wirecal::session {

// Accepts "X 1295.78 Y -46.49 Z 1042.74" (also "X: ..", "X=..", any case, commas), "[1295.78, -46.49,
// 1042.74]", "1295.78\t-46.49\t1042.74" (spreadsheet cells) and "1295.78 -46.49 1042.74". Extra
// values after the three (orientation) are ignored. The decimal separator is always '.', except
// that a tab- or semicolon-separated line may use ',' as in some locales' spreadsheets. Text longer
// than kMaxTcpTextLength characters is not a position (nullopt): no pendant line is that long, and the
// standard library's regex matcher recurses once per character of a match, so a long paste (some
// 30000 digits or blanks) would overflow the stack.
inline constexpr std::size_t kMaxTcpTextLength = 1000;
std::optional<geometry::Vec3> parseTcpText(const std::string& text);

}  // namespace wirecal::session
