#include "ui/wizard/Pendant.h"

#include <QCoreApplication>

#include "geometry/Conventions.h"

namespace wirecal::ui {

QString pendantFrameHint(const std::string& brand) {
  const auto b = geometry::brandFromString(brand);
  if (!b)
    return QCoreApplication::translate(
        "Pendant",
        "On the pendant, select the robot base frame (no user frame or work object) and the wire adapter's "
        "tool data: then the position shown is the TCP in the robot base frame.");
  switch (*b) {
    case geometry::Brand::Kuka:
      return QCoreApplication::translate(
          "Pendant",
          "KUKA: select BASE 0 ($NULLFRAME, not a BASE of the cell) and the wire adapter as TOOL; the "
          "Cartesian actual position is then the TCP in the robot base (ROBROOT), where ROBROOT is WORLD.");
    case geometry::Brand::Abb:
      return QCoreApplication::translate(
          "Pendant",
          "ABB: in Jogging select Work object wobj0 and as Tool the wire adapter's tooldata; the position "
          "is then the TCP in the robot base frame (where the base frame is the world frame).");
    case geometry::Brand::Fanuc:
      return QCoreApplication::translate(
          "Pendant",
          "FANUC: select user frame 0 (UFRAME 0) and the wire adapter's UTOOL number; the position "
          "(POSITION, USER) is then the TCP in the robot base (World).");
    case geometry::Brand::Ur:
      return QCoreApplication::translate(
          "Pendant",
          "Universal Robots: in the Move tab select Feature Base and as TCP the wire adapter's TCP; X, Y, "
          "Z are then the TCP in the robot base.");
    case geometry::Brand::Yaskawa:
      return QCoreApplication::translate(
          "Pendant",
          "Yaskawa: show the current position in ROBOT coordinates (not USER or BASE) with the wire "
          "adapter's tool number: that is the TCP in the robot base.");
    case geometry::Brand::Staubli:
      return QCoreApplication::translate(
          "Pendant",
          "Staubli: jog in the World frame (not a user frame) with the wire adapter's tool selected: the "
          "position shown is then the TCP in the robot base.");
  }
  return {};
}

QString tcpTextErrorText(session::TcpTextError error) {
  using session::TcpTextError;
  const char* reason = nullptr;
  switch (error) {
    case TcpTextError::None:
      return {};
    case TcpTextError::Empty:
      reason = QT_TRANSLATE_NOOP("TcpText", "No TCP position entered.");
      break;
    case TcpTextError::TooLong:
      reason = QT_TRANSLATE_NOOP("TcpText",
                                 "The text is too long for a TCP position (more than 1000 characters).");
      break;
    case TcpTextError::AmbiguousComma:
      reason = QT_TRANSLATE_NOOP(
          "TcpText",
          "A comma between digits can be a decimal comma or separate two numbers here: label the numbers "
          "(X 1295,78 Y -46,49 Z 1042,74), use decimal points or paste spreadsheet cells.");
      break;
    case TcpTextError::NotANumber:
      reason = QT_TRANSLATE_NOOP(
          "TcpText", "A number cannot be read (thousands separators as in 1,295.78 are not accepted).");
      break;
    case TcpTextError::NotAPosition:
      reason = QT_TRANSLATE_NOOP("TcpText", "This is not a TCP position.");
      break;
    case TcpTextError::TooFewNumbers:
      reason = QT_TRANSLATE_NOOP("TcpText", "A TCP position needs three numbers: X, Y and Z in mm.");
      break;
  }
  return QCoreApplication::translate("TcpText", reason) + QLatin1Char(' ') +
         QCoreApplication::translate(
             "TcpText",
             "Accepted: X 1295.78 Y -46.49 Z 1042.74 (also with decimal commas: X 1295,78 Y -46,49 Z "
             "1042,74), "
             "[1295.78, -46.49, 1042.74], 1295.78 -46.49 1042.74 and spreadsheet cells separated by tabs or "
             "semicolons.");
}

}  // namespace wirecal::ui
