#pragma once
// Text conversions shared by the wizard's pages.

#include <QCoreApplication>
#include <QString>
#include <string>

namespace wirecal::ui {

inline QString qs(const std::string& s) {
  return QString::fromStdString(s);
}

// A session's stored status word ("teaching", "solved", "exported") in the operator's language.
inline QString statusText(const std::string& status) {
  if (status == "teaching") return QCoreApplication::translate("SessionStatus", "teaching");
  if (status == "solved") return QCoreApplication::translate("SessionStatus", "solved");
  if (status == "exported") return QCoreApplication::translate("SessionStatus", "exported");
  return qs(status);
}

}  // namespace wirecal::ui
