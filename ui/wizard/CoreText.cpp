#include "ui/wizard/CoreText.h"

#include <QCoreApplication>
#include <QLocale>
#include <QStringList>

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

namespace wirecal::ui {

namespace {

using calib::MessageCode;

QString q(const std::string& s) {
  return QString::fromStdString(s);
}

// "6, 7, 10" (sample or point numbers).
QString numbers(const std::vector<int>& v) {
  QStringList parts;
  for (int i : v)
    parts << QString::number(i);
  return parts.join(QStringLiteral(", "));
}

}  // namespace

QString messageText(const calib::Message& m) {
  const QString robot = q(m.robot), other = q(m.other), point = QString::number(m.point);
  // The message's numbers in the operator's locale, as many decimals as core shows.
  const QLocale locale;
  auto value = [&](size_t i, int decimals = 2) {
    return locale.toString(i < m.values.size() ? m.values[i] : 0.0, 'f', decimals);
  };
  auto integer = [&](size_t i) { return QString::number(i < m.ints.size() ? m.ints[i] : 0); };
  const QString cause = m.cause.empty() ? QString() : messageText(m.cause.front());
  QString point_text;  // a point fit's message, to be prefixed with the robot's name
  switch (m.code) {
    case MessageCode::None:
      return q(m.text);
    case MessageCode::PointTooFewSamples:
      if (m.ints.size() > 1 && m.ints[1] > 0)
        point_text = QCoreApplication::translate(
                         "CoreMessage",
                         "point %1: usable samples %2, at least 4 are needed; rejected as stale readings %3 "
                         "(check that the sensor's value changes as the wire moves, then teach again)")
                         .arg(point, integer(0), integer(1));
      else
        point_text =
            QCoreApplication::translate(
                "CoreMessage", "point %1: %2 usable samples, at least 4 are needed (teach more poses)")
                .arg(point, integer(0));
      break;
    case MessageCode::PointUndetermined:
      point_text = QCoreApplication::translate("CoreMessage",
                                               "point %1: the teach points do not determine the position")
                       .arg(point);
      break;
    case MessageCode::PointNotConverged:
      point_text =
          QCoreApplication::translate("CoreMessage", "point %1: the fit did not converge").arg(point);
      break;
    case MessageCode::PointCoplanar:
      point_text =
          QCoreApplication::translate(
              "CoreMessage",
              "point %1: the teach points lie close to one plane (%2 mm thick over %3 mm): the point's "
              "distance along the plane normal is poorly determined (sd %4 mm); teach poses at "
              "different distances from that plane")
              .arg(point, value(0), value(1), value(2));
      break;
    case MessageCode::PointCoplanarMirror:
      point_text =
          QCoreApplication::translate(
              "CoreMessage",
              "point %1: the teach points lie close to one plane (%2 mm thick over %3 mm): the point's "
              "distance along the plane normal is poorly determined (sd %4 mm) and a mirror solution "
              "fits the wire lengths as well; teach poses at different distances from that plane")
              .arg(point, value(0), value(1), value(2));
      break;
    case MessageCode::PointGlobalSearch:
      point_text = QCoreApplication::translate(
                       "CoreMessage",
                       "point %1: the local fit failed; the position comes from the bounded global search")
                       .arg(point);
      break;

    case MessageCode::ToolZAxisUndefined:
      return QCoreApplication::translate(
          "CoreMessage", "calibration points 1 and 2 coincide: the tool's Z axis is undefined");
    case MessageCode::ToolXAxisUndefined:
      return QCoreApplication::translate(
          "CoreMessage",
          "calibration point 3 lies on the line through points 1 and 2 (collinear points): the tool's X axis "
          "is undefined; point 3 must be off the Z axis");
    case MessageCode::ToolPointsCoincide:
      return QCoreApplication::translate("CoreMessage", "calibration points coincide");
    case MessageCode::PaperDivisionByZero:
      return QCoreApplication::translate("CoreMessage",
                                         "the paper's eq. (9) divides by zero for this layout");
    case MessageCode::NoToolFrame:
      return QCoreApplication::translate("CoreMessage", "no tool frame: %1").arg(cause);
    case MessageCode::NoToolFrameNeedsPoints:
      return (m.ints.size() == 1 ? QCoreApplication::translate(
                                       "CoreMessage",
                                       "no tool frame: it needs calibration points 1, 2 (on the tool's "
                                       "Z axis) and 3 (on its X axis); %1 measured point %2")
                                 : QCoreApplication::translate(
                                       "CoreMessage",
                                       "no tool frame: it needs calibration points 1, 2 (on the tool's "
                                       "Z axis) and 3 (on its X axis); %1 measured points %2"))
          .arg(robot, numbers(m.ints));

    case MessageCode::RegistrationSizeMismatch:
      return QCoreApplication::translate("CoreMessage", "registration: point lists differ in length");
    case MessageCode::RegistrationTooFewPoints:
      return QCoreApplication::translate(
          "CoreMessage", "registration needs at least 3 calibration points measured by both robots");
    case MessageCode::RegistrationBadWeights:
      return QCoreApplication::translate("CoreMessage", "registration: weights must be positive");
    case MessageCode::RegistrationCollinear:
      return QCoreApplication::translate(
          "CoreMessage",
          "the calibration points are collinear: the rotation about their common line is undetermined; point "
          "3 must lie off the line through points 1 and 2");

    case MessageCode::JointInconsistent:
      return QCoreApplication::translate("CoreMessage", "joint solve: inconsistent problem sizes");
    case MessageCode::JointTooFewLengths:
      return QCoreApplication::translate("CoreMessage", "joint solve: %1 wire lengths for %2 unknowns")
          .arg(integer(0), integer(1));
    case MessageCode::JointUndetermined:
      return QCoreApplication::translate(
          "CoreMessage",
          "joint solve: the data do not determine every unknown (the calibration points may be collinear)");
    case MessageCode::JointDiverged:
      return QCoreApplication::translate("CoreMessage", "joint solve diverged");

    case MessageCode::InvalidOptions:
      return QCoreApplication::translate("CoreMessage", "invalid options: %1").arg(cause);
    case MessageCode::ProblemNoRobots:
      return QCoreApplication::translate("CoreMessage", "no samples: the input holds no robot");
    case MessageCode::ProblemNoReference:
      return QCoreApplication::translate("CoreMessage", "the reference robot is not in the input");
    case MessageCode::ProblemDuplicateRobot:
      return QCoreApplication::translate("CoreMessage", "robot '%1' appears twice").arg(robot);
    case MessageCode::ProblemRobotNoSamples:
      return QCoreApplication::translate("CoreMessage", "robot '%1' has no samples").arg(robot);
    case MessageCode::ProblemNonFinite:
      return QCoreApplication::translate("CoreMessage", "robot '%1' point %2 sample %3: non-finite value")
          .arg(robot, point, integer(0));
    case MessageCode::ProblemTooFewSamples:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "robot '%1' point %2 has %3 enabled samples; at least 4 are needed (10 "
                 "or more recommended): teach more poses")
          .arg(robot, point, integer(0));

    case MessageCode::Solved:
      return (m.ints.size() == 1 && m.ints[0] == 1
                  ? QCoreApplication::translate("CoreMessage", "solved %1 robot with frame method %2")
                  : QCoreApplication::translate("CoreMessage", "solved %1 robots with frame method %2"))
          .arg(integer(0), other);
    case MessageCode::CannotRelate:
      return QCoreApplication::translate("CoreMessage", "cannot relate %1 to %2: %3")
          .arg(robot, other, cause);
    case MessageCode::MirrorWeakEvidence:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "%1 point %2: the mirror solution could not be ruled out with "
                 "confidence; teach poses at different distances from the teach plane")
          .arg(robot, point);
    case MessageCode::MirrorLayoutPrior:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "%1 point %2: mirror solution resolved only by the layout prior; teach poses at different "
                 "distances from the teach plane, or give the nominal tool geometry")
          .arg(robot, point);
    case MessageCode::PaperNotRigid:
      return QCoreApplication::translate("CoreMessage",
                                         "frame method 'paper': eqs. (6), (8), (9) as printed; tool_frame "
                                         "and T_reference_robot are NOT rigid "
                                         "transforms (columns of length about 0.85); use only to compare "
                                         "with the paper's published numbers");
    case MessageCode::AcceptanceFailed:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "acceptance check failed: %1 point %2 validation sample %3 measured %4 "
                 "mm, predicted %5 mm (allowed %6 mm): do not export; re-check the tool "
                 "and re-teach that point")
          .arg(robot, point, integer(0), value(0), value(1), value(2));
    case MessageCode::RejectedSamples: {
      const bool one = m.samples.size() == 1;
      if (m.stale.empty())
        return (one ? QCoreApplication::translate("CoreMessage",
                                                  "%1 point %2: rejected sample %3; check it, re-teach or "
                                                  "re-enable it if it is right")
                    : QCoreApplication::translate("CoreMessage",
                                                  "%1 point %2: rejected samples %3; check them, re-teach or "
                                                  "re-enable them if they are right"))
            .arg(robot, point, numbers(m.samples));
      return (one ? QCoreApplication::translate("CoreMessage",
                                                "%1 point %2: rejected sample %3 (stale reading, repeats the "
                                                "previous value: %4); check it, re-teach or re-enable it if "
                                                "it is right")
                  : QCoreApplication::translate(
                        "CoreMessage",
                        "%1 point %2: rejected samples %3 (stale reading, repeats the "
                        "previous value: %4); check them, re-teach or re-enable them if "
                        "they are right"))
          .arg(robot, point, numbers(m.samples), numbers(m.stale));
    }
    case MessageCode::RobotNoToolFrame:
      return QCoreApplication::translate("CoreMessage", "%1: %2", "a robot's name, then what is said of it")
          .arg(robot, cause);
    case MessageCode::DistanceSpread:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "distance between points %1 and %2 differs by %3 mm between robots: a "
                 "point is measured badly; check its residuals and re-teach it")
          .arg(integer(0), integer(1), value(0));
    case MessageCode::OffsetExplainsResiduals:
      return QCoreApplication::translate("CoreMessage",
                                         "a wire zero offset of about %1 mm explains the residuals: RMS %2 "
                                         "-> %3 mm; solve with the offset estimated")
          .arg(value(0, 1), value(1), value(2));

    case MessageCode::AdviceAtBase:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "At the calibration tool the pose of %1 is known to %2 mm (1 sigma, r95 "
                 "%3 mm); at %1's base origin, %4 mm from the tool, to %5 mm (r95 %6 mm).")
          .arg(robot, value(0), value(1), value(2, 0), value(3), value(4));
    case MessageCode::AdviceAtPointOfUse:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "At the calibration tool the pose of %1 is known to %2 mm (1 sigma, r95 "
                 "%3 mm); at the point of use, %4 mm from the tool, to %5 mm (r95 %6 mm).")
          .arg(robot, value(0), value(1), value(2, 0), value(3), value(4));
    case MessageCode::RotationDominatesBase:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "The rotation uncertainty (%1 deg) times the lever arm of %2 mm from "
                 "the tool to %3's base origin dominates: the calibration points span "
                 "only %4 mm.")
          .arg(value(0, 3), value(1, 0), robot, value(2, 0));
    case MessageCode::RotationDominatesPointOfUse:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "The rotation uncertainty (%1 deg) times the lever arm of %2 mm from "
                 "the tool to the point of use dominates: the calibration points span "
                 "only %3 mm.")
          .arg(value(0, 3), value(1, 0), value(2, 0));
    case MessageCode::AdviceSpread:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "Spreading the calibration points twice as far apart (%1 mm) would "
                 "bring it to about %2 mm; teaching twice as many poses to about %3 mm.")
          .arg(value(0, 0), value(1), value(2));

    case MessageCode::SplitHalfNeedsPoints:
      return QCoreApplication::translate("CoreMessage", "needs calibration points 1, 2 and 3");
    case MessageCode::SplitHalfTooFewSamples:
      return QCoreApplication::translate("CoreMessage",
                                         "point %1 has %2 usable samples; each half needs at least 4")
          .arg(point, integer(0));
    case MessageCode::SplitHalfFailed:
      return QCoreApplication::translate("CoreMessage", "half %1: %2").arg(integer(0), cause);
    case MessageCode::SplitHalfWarning:
      return QCoreApplication::translate("CoreMessage", "split-half %1, %2").arg(integer(0), cause);
    case MessageCode::SplitHalfSamples:
      return QCoreApplication::translate("CoreMessage", "samples %1-%2 vs %3-%4")
          .arg(integer(0), integer(1), integer(2), integer(3));

    case MessageCode::ExportNoRobot:
      return QCoreApplication::translate("CoreMessage", "no robot named '%1' in the result").arg(robot);
    case MessageCode::ExportNoPose:
      return QCoreApplication::translate(
                 "CoreMessage",
                 "robot '%1' has no pose in the result (it needs at least the three calibration points)")
          .arg(robot);
    case MessageCode::ExportNoToolFrame:
      if (cause.isEmpty())
        return QCoreApplication::translate("CoreMessage", "robot '%1' has no calibration tool frame")
            .arg(robot);
      return QCoreApplication::translate("CoreMessage", "robot '%1' has no calibration tool frame: %2")
          .arg(robot, cause);
    case MessageCode::ExportNeedPoses:
      return QCoreApplication::translate("CoreMessage", "robots '%1' and '%2' both need a pose in the result")
          .arg(robot, other);
    case MessageCode::CompareNotSuccessful:
      return QCoreApplication::translate("CoreMessage", "only successful calibrations can be compared");
    case MessageCode::CompareDifferentReference:
      return QCoreApplication::translate("CoreMessage",
                                         "the two calibrations use different reference robots (%1 and %2): "
                                         "their poses are in different frames")
          .arg(robot, other);
    case MessageCode::CompareMissingRobots: {
      QStringList names;
      for (const auto& n : m.names)
        names << q(n);
      return QCoreApplication::translate("CoreMessage", "not in both calibrations: %1")
          .arg(names.join(QLatin1Char(' ')));
    }
    case MessageCode::CompareNoCommonRobot:
      return QCoreApplication::translate("CoreMessage", "no robot located in both calibrations");
    case MessageCode::CompareNotSolved:
      return QCoreApplication::translate("CoreMessage", "session %1 has not been solved").arg(other);
  }
  if (point_text.isEmpty()) return q(m.text);  // a code this wizard does not know
  if (m.robot.empty()) return point_text;
  return QCoreApplication::translate("CoreMessage", "%1 %2",
                                     "a robot's name, then what is said of one of its points (point 3: ...)")
      .arg(robot, point_text);
}

QString captureText(const sensor::Capture& c) {
  const QLocale locale;
  switch (c.refusal) {
    case sensor::CaptureRefusal::None:
      break;
    case sensor::CaptureRefusal::NotReading:
      return QCoreApplication::translate("CaptureRefusal", "Cannot capture: the sensor is not reading.");
    case sensor::CaptureRefusal::Fault:
      return QCoreApplication::translate("CaptureRefusal", "Cannot capture: %1").arg(faultText(c.fault));
    case sensor::CaptureRefusal::TooFewReadings:
      return QCoreApplication::translate(
                 "CaptureRefusal",
                 "Cannot capture yet: %1 of %2 readings since the robot moved or the last fault; wait.")
          .arg(c.readings)
          .arg(c.readings_needed);
    case sensor::CaptureRefusal::NotSteady:
      return QCoreApplication::translate(
                 "CaptureRefusal",
                 "The reading is not steady (sd %1 mm, limit %2 mm): wait until the robot stands still.")
          .arg(locale.toString(c.spread_mm, 'f', 2), locale.toString(c.limit_mm, 'f', 2));
  }
  return QString::fromStdString(c.error);
}

QString configIssueText(const sensor::SensorConfig::Check& c) {
  // Ports, ids and addresses are identifiers: no thousands separator.
  const QString v = QString::number(c.value);
  using I = sensor::ConfigIssue;
  switch (c.issue) {
    case I::None:
      return {};
    case I::HostEmpty:
      return QCoreApplication::translate("SensorSettings", "the sensor's host address is empty");
    case I::TcpPort:
      return QCoreApplication::translate("SensorSettings", "TCP port %1 is not in 1-65535").arg(v);
    case I::DeviceEmpty:
      return QCoreApplication::translate("SensorSettings",
                                         "the serial device is empty (for example /dev/ttyUSB0)");
    case I::Baud:
      return QCoreApplication::translate("SensorSettings", "baud rate %1 is not positive").arg(v);
    case I::Parity:
      return QCoreApplication::translate("SensorSettings", "parity must be N, E or O");
    case I::DataBits:
      return QCoreApplication::translate("SensorSettings", "data bits must be 5-8");
    case I::StopBits:
      return QCoreApplication::translate("SensorSettings", "stop bits must be 1 or 2");
    case I::RtuUnit:
      return QCoreApplication::translate("SensorSettings", "RTU unit id %1 is not in 1-247").arg(v);
    case I::Unit:
      return QCoreApplication::translate("SensorSettings", "unit id %1 is not in 0-255").arg(v);
    case I::Function:
      return QCoreApplication::translate("SensorSettings",
                                         "function must be 3 (holding) or 4 (input registers)");
    case I::Address:
      return QCoreApplication::translate("SensorSettings",
                                         "register address %1: the value's registers must lie within 0-65535 "
                                         "(a 32-bit value takes two)")
          .arg(v);
    case I::Scale:
      return QCoreApplication::translate("SensorSettings", "scale must be a non-zero number (mm per count)");
    case I::Offset:
      return QCoreApplication::translate("SensorSettings", "offset must be a number (mm)");
    case I::PollInterval:
      return QCoreApplication::translate("SensorSettings", "poll interval must be >= 0 ms");
    case I::Timeout:
      return QCoreApplication::translate("SensorSettings", "response timeout must be 10-60000 ms");
    case I::Retries:
      return QCoreApplication::translate("SensorSettings", "retries must be 0-10");
    case I::RangeNegative:
      return QCoreApplication::translate(
          "SensorSettings", "the plausible range starts at 0 mm or above: a wire length is never negative");
    case I::RangeOrder:
      return QCoreApplication::translate("SensorSettings", "the plausible range needs min < max");
    case I::MaxJump:
      return QCoreApplication::translate("SensorSettings", "maximum jump must be >= 0 mm");
    case I::SteadyWindow:
      return QCoreApplication::translate("SensorSettings", "the steady window needs at least 2 readings");
    case I::SteadyThreshold:
      return QCoreApplication::translate("SensorSettings", "the steady threshold must be > 0 mm");
    case I::CaptureWindow:
      return QCoreApplication::translate("SensorSettings", "the capture window needs at least 1 reading");
    case I::StaleTime:
      return QCoreApplication::translate("SensorSettings", "stale time must be >= 0 ms");
  }
  return QString::fromStdString(c.text);
}

QString sampleStatusText(calib::SampleStatus s) {
  switch (s) {
    case calib::SampleStatus::Used:
      return QCoreApplication::translate("SampleStatus", "used");
    case calib::SampleStatus::Disabled:
      return QCoreApplication::translate("SampleStatus", "disabled");
    case calib::SampleStatus::Validation:
      return QCoreApplication::translate("SampleStatus", "validation");
    case calib::SampleStatus::Outlier:
      return QCoreApplication::translate("SampleStatus", "outlier");
    case calib::SampleStatus::Stale:
      return QCoreApplication::translate("SampleStatus", "stale");
  }
  return QString::fromLatin1(calib::sampleStatusName(s));
}

}  // namespace wirecal::ui
