#pragma once
// Number and list formatting for the solver's messages (C locale, fixed decimals).

#include <sstream>
#include <string>
#include <vector>

namespace wirecal::calib::text {

inline std::string fixed(double v, int decimals = 2) {
  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

// "1, 2, 5"
inline std::string joinInts(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

}  // namespace wirecal::calib::text
