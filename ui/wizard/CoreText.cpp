#include "ui/wizard/CoreText.h"

#include <QCoreApplication>

namespace wirecal::ui {

QString faultText(const sensor::Fault& f) {
  switch (f.kind) {
    case sensor::FaultKind::None:
      return {};
    case sensor::FaultKind::Timeout:
      return QCoreApplication::translate("SensorFault",
                                         "No reply from the sensor: check the unit id, the baud rate, the "
                                         "wiring and that the sensor is on.");
    case sensor::FaultKind::Crc:
      return QCoreApplication::translate("SensorFault",
                                         "Corrupted reply: check the cable, the line termination and that "
                                         "the baud rate matches the sensor.");
    case sensor::FaultKind::WrongSlave:
      return QCoreApplication::translate(
          "SensorFault", "A reply from another device: two devices on the line share the unit id.");
    case sensor::FaultKind::Exception:
      return QCoreApplication::translate(
          "SensorFault", "The sensor refused the request: check the register address and the function code.");
    case sensor::FaultKind::ConnectionRefused:
      return QCoreApplication::translate(
          "SensorFault",
          "Nothing answers at this address: check the address, the port and that the sensor is on.");
    case sensor::FaultKind::Disconnected:
      return QCoreApplication::translate(
          "SensorFault",
          "The connection to the sensor dropped: WireCal reconnects by itself; check the cable.");
    case sensor::FaultKind::DeviceMissing:
      return QCoreApplication::translate(
          "SensorFault",
          "The serial port does not exist or cannot be opened: check the port name and the USB adapter.");
    case sensor::FaultKind::BadData:
      return QCoreApplication::translate(
          "SensorFault", "The sensor sent a malformed reply: check the register count and the word order.");
    case sensor::FaultKind::Implausible:
      return QCoreApplication::translate(
          "SensorFault",
          "The value is outside the plausible range or jumped: check the scale, the offset and the wire.");
    case sensor::FaultKind::Stale:
      return QCoreApplication::translate(
          "SensorFault",
          "The value has not changed while the robot moved: the sensor may be frozen; check it.");
    case sensor::FaultKind::Config:
      return QCoreApplication::translate(
          "SensorFault", "The sensor settings are not valid: correct them on the Setup page.");
  }
  return {};
}

QString faultDetail(const sensor::Fault& f) {
  if (f.message.empty()) return {};
  return QCoreApplication::translate("SensorFault", "Technical detail: %1")
      .arg(QString::fromStdString(f.message));
}

QString formatLabel(exporters::Format f) {
  // The descriptions of exporters::formatDescription(), marked here for translation.
  static const char* const kDescriptions[] = {
      QT_TRANSLATE_NOOP("ExportFormat", "ABB RAPID wobjdata (mm; quaternion q1 = w first, q1 >= 0)"),
      QT_TRANSLATE_NOOP("ExportFormat", "ABB system parameters MOC.cfg, ROBOT base frame (metres; u0 = w)"),
      QT_TRANSLATE_NOOP("ExportFormat", "KUKA KRL FRAME (mm, deg; R = Rz(A) Ry(B) Rx(C), B in [-90, 90])"),
      QT_TRANSLATE_NOOP("ExportFormat", "FANUC user frame (mm, deg; fixed axes R = Rz(R) Ry(P) Rx(W))"),
      QT_TRANSLATE_NOOP(
          "ExportFormat",
          "Universal Robots script pose p[x, y, z, rx, ry, rz] (metres; rotation vector in rad)"),
      QT_TRANSLATE_NOOP("ExportFormat",
                        "Staubli VAL3 frame {x, y, z, rx, ry, rz} (mm, deg; R = Rx Ry Rz intrinsic)"),
      QT_TRANSLATE_NOOP("ExportFormat", "Yaskawa user frame x, y, z, rx, ry, rz (mm, deg; R = Rz Ry Rx)"),
      QT_TRANSLATE_NOOP("ExportFormat", "WireCal transform file {\"matrix\": 4x4, \"name\": ...} (mm)"),
      QT_TRANSLATE_NOOP("ExportFormat", "4x4 matrix as CSV, rows (mm)"),
      QT_TRANSLATE_NOOP("ExportFormat", "4x4 matrix as text, rows (mm)"),
  };
  // A description that changed in core without this list is shown in core's English words.
  const char* core = exporters::formatDescription(f);
  QString text = QString::fromLatin1(core);
  for (const char* d : kDescriptions)
    if (QLatin1String(d) == QLatin1String(core)) text = QCoreApplication::translate("ExportFormat", d);
  return QStringLiteral("%1 - %2").arg(QLatin1String(exporters::formatName(f)), text);
}

}  // namespace wirecal::ui
