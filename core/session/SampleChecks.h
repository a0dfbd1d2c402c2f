#pragma once
// Checks of a sample's values that every way into a session makes (measurement CSV, session file),
// so that what one accepts the other accepts too: plausible lengths, robot names as plain text, and
// the optional timestamp and raw register words as the interchange contract defines them.

#include <optional>
#include <string>
#include <string_view>

namespace wirecal::session {

// Lengths and coordinates of a robot cell in mm: a kilometre is far beyond any (and a number like
// 1e308 would overflow the solver's squares): most likely metres or micrometres were written.
inline constexpr double kMaxReachMm = 1e6;
inline constexpr const char* kBeyondReach =
    "is more than a kilometre; lengths and TCP coordinates are in mm (check the unit)";
bool beyondReach(double mm);

// Why a robot name cannot be used: a control character (a byte below 0x20 other than a tab).
std::optional<std::string> robotNameProblem(std::string_view name);

// ISO 8601 as the wizard writes it (2026-12-13T21:15:30Z) and its usual variants: a date alone, a
// space for the T, minutes without seconds, fractions of a second, Z or an offset (+01:00, +0100);
// blanks around it are allowed (a quoted CSV field keeps them).
bool isIso8601(std::string_view text);

// Register words in hex, separated by blanks, each with or without 0x: "4416 1234", "0x4416 0x1234".
bool isHexWords(std::string_view text);

}  // namespace wirecal::session
