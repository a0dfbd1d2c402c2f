#pragma once
// Text conversions shared by the wizard's pages.

#include <QString>
#include <string>

namespace wirecal::ui {

inline QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

}  // namespace wirecal::ui
