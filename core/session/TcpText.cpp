#include "session/TcpText.h"

#include <charconv>
#include <cmath>
#include <regex>

namespace wirecal::session {

namespace {
bool number(std::string t, double& out) {
  if (!t.empty() && t[0] == '+') t.erase(0, 1);
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(out);
}
const char* kNum = R"([-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?)";
}  // namespace

std::optional<geometry::Vec3> parseTcpText(const std::string& raw) {
  if (raw.size() > kMaxTcpTextLength) return std::nullopt;
  std::string text = raw;
  // Labelled: X .. Y .. Z ..
  {
    geometry::Vec3 v;
    bool all = true;
    const char* keys[3] = {"Xx", "Yy", "Zz"};
    for (int i = 0; i < 3 && all; ++i) {
      const std::regex re(std::string("(?:^|[^A-Za-z])[") + keys[i] + R"(]\s*[:=]?\s*()" + kNum + ")");
      std::smatch m;
      all = std::regex_search(text, m, re) && number(m[1].str(), v[i]);
    }
    if (all) return v;
  }
  // Spreadsheet cells with a decimal comma: "1295,78\t-46,49\t1042,74" or "1295,78;-46,49;1042,74".
  if (text.find('\t') != std::string::npos || text.find(';') != std::string::npos) {
    std::string t = text;
    bool comma_decimal = std::regex_search(t, std::regex(R"(\d,\d)")) && t.find('.') == std::string::npos;
    if (comma_decimal) {
      for (char& c : t)
        if (c == ',') c = '.';
    }
    text = t;
  }
  std::vector<double> v;
  const std::regex re(kNum);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    double d = 0;
    if (!number(it->str(), d)) return std::nullopt;
    v.push_back(d);
  }
  if (v.size() < 3) return std::nullopt;
  // Anything that is not a number, a separator or a bracket means this is not a position.
  if (std::regex_search(text, std::regex(R"([^-+0-9.eE\s,;\[\]\(\)\t])"))) return std::nullopt;
  return geometry::Vec3(v[0], v[1], v[2]);
}

}  // namespace wirecal::session
