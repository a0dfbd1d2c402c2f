#pragma once
// Number and list formatting for the solver's messages (C locale, fixed decimals).

#include <charconv>
#include <string>
#include <vector>

namespace wirecal::calib::text {

// std::to_chars formats as printf("%.*f") in the C locale, whatever the process locale is.
inline std::string fixed(double v, int decimals = 2) {
  char buf[512];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (res.ec != std::errc()) return std::to_string(v);
  return std::string(buf, res.ptr);
}

// "1, 2, 5"
inline std::string joinInts(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

}  // namespace wirecal::calib::text
