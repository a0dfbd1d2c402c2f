#include "calib/Message.h"

#include "calib/Text.h"

namespace wirecal::calib {

namespace {

using text::fixed;
using text::joinInts;

// The field, or 0 / empty when a message was built without it (the text then shows a 0, never crashes).
int intAt(const Message& m, size_t i) {
  return i < m.ints.size() ? m.ints[i] : 0;
}
double valueAt(const Message& m, size_t i) {
  return i < m.values.size() ? m.values[i] : 0.0;
}
// A cause is composed when it is made (composed(), message(), wrapping() and the like): its text is
// used as it is; a cause built without it is composed here.
std::string causeText(const Message& m) {
  if (m.cause.empty()) return std::string();
  const Message& c = m.cause.front();
  return c.text.empty() ? englishText(c) : c.text;
}
std::string num(int v) {
  return std::to_string(v);
}

// "point 3: " with the robot's name in front when it is set: the start of a point fit's sentence.
std::string pointPrefix(const Message& m, size_t reserve) {
  std::string s;
  s.reserve(m.robot.size() + 16 + reserve);
  if (!m.robot.empty()) s.append(m.robot).append(" ");
  s.append("point ").append(num(m.point)).append(": ");
  return s;
}

// "point 3: " and the point fit's sentence, with the robot's name in front when it is set.
std::string pointText(const Message& m, const std::string& what) {
  return pointPrefix(m, what.size()).append(what);
}

// The most frequent message of a solve (every nearly flat teach layout, every split half): built in
// one string.
std::string coplanar(const Message& m, bool mirror) {
  std::string s = pointPrefix(m, 260);
  s.append("the teach points lie close to one plane (")
      .append(fixed(valueAt(m, 0)))
      .append(" mm thick over ")
      .append(fixed(valueAt(m, 1)))
      .append(" mm): the point's distance along the plane normal is poorly determined (sd ")
      .append(fixed(valueAt(m, 2)))
      .append(" mm)");
  if (mirror) s.append(" and a mirror solution fits the wire lengths as well");
  s.append("; teach poses at different distances from that plane");
  return s;
}

// The advice and the rotation's share, each built in one string (three of them in every solve).
std::string advice(const Message& m, const std::string& where) {
  std::string s;
  s.reserve(where.size() + m.robot.size() + 140);
  s.append("At the calibration tool the pose of ")
      .append(m.robot)
      .append(" is known to ")
      .append(fixed(valueAt(m, 0)))
      .append(" mm (1 sigma, r95 ")
      .append(fixed(valueAt(m, 1)))
      .append(" mm); at ")
      .append(where)
      .append(", ")
      .append(fixed(valueAt(m, 2), 0))
      .append(" mm from the tool, to ")
      .append(fixed(valueAt(m, 3)))
      .append(" mm (r95 ")
      .append(fixed(valueAt(m, 4)))
      .append(" mm).");
  return s;
}

std::string rotationDominates(const Message& m, const std::string& where) {
  std::string s;
  s.reserve(where.size() + 150);
  s.append("The rotation uncertainty (")
      .append(fixed(valueAt(m, 0), 3))
      .append(" deg) times the lever arm of ")
      .append(fixed(valueAt(m, 1), 0))
      .append(" mm from the tool to ")
      .append(where)
      .append(" dominates: the calibration points span only ")
      .append(fixed(valueAt(m, 2), 0))
      .append(" mm.");
  return s;
}

}  // namespace

const char* messageCodeName(MessageCode code) {
  switch (code) {
    case MessageCode::None:
      return "None";
    case MessageCode::PointTooFewSamples:
      return "PointTooFewSamples";
    case MessageCode::PointUndetermined:
      return "PointUndetermined";
    case MessageCode::PointNotConverged:
      return "PointNotConverged";
    case MessageCode::PointCoplanar:
      return "PointCoplanar";
    case MessageCode::PointCoplanarMirror:
      return "PointCoplanarMirror";
    case MessageCode::PointGlobalSearch:
      return "PointGlobalSearch";
    case MessageCode::ToolZAxisUndefined:
      return "ToolZAxisUndefined";
    case MessageCode::ToolXAxisUndefined:
      return "ToolXAxisUndefined";
    case MessageCode::ToolPointsCoincide:
      return "ToolPointsCoincide";
    case MessageCode::PaperDivisionByZero:
      return "PaperDivisionByZero";
    case MessageCode::NoToolFrame:
      return "NoToolFrame";
    case MessageCode::NoToolFrameNeedsPoints:
      return "NoToolFrameNeedsPoints";
    case MessageCode::RegistrationSizeMismatch:
      return "RegistrationSizeMismatch";
    case MessageCode::RegistrationTooFewPoints:
      return "RegistrationTooFewPoints";
    case MessageCode::RegistrationBadWeights:
      return "RegistrationBadWeights";
    case MessageCode::RegistrationCollinear:
      return "RegistrationCollinear";
    case MessageCode::JointInconsistent:
      return "JointInconsistent";
    case MessageCode::JointTooFewLengths:
      return "JointTooFewLengths";
    case MessageCode::JointUndetermined:
      return "JointUndetermined";
    case MessageCode::JointDiverged:
      return "JointDiverged";
    case MessageCode::InvalidOptions:
      return "InvalidOptions";
    case MessageCode::ProblemNoRobots:
      return "ProblemNoRobots";
    case MessageCode::ProblemNoReference:
      return "ProblemNoReference";
    case MessageCode::ProblemDuplicateRobot:
      return "ProblemDuplicateRobot";
    case MessageCode::ProblemRobotNoSamples:
      return "ProblemRobotNoSamples";
    case MessageCode::ProblemNonFinite:
      return "ProblemNonFinite";
    case MessageCode::ProblemTooFewSamples:
      return "ProblemTooFewSamples";
    case MessageCode::Solved:
      return "Solved";
    case MessageCode::CannotRelate:
      return "CannotRelate";
    case MessageCode::MirrorWeakEvidence:
      return "MirrorWeakEvidence";
    case MessageCode::MirrorLayoutPrior:
      return "MirrorLayoutPrior";
    case MessageCode::PaperNotRigid:
      return "PaperNotRigid";
    case MessageCode::AcceptanceFailed:
      return "AcceptanceFailed";
    case MessageCode::RejectedSamples:
      return "RejectedSamples";
    case MessageCode::RobotNoToolFrame:
      return "RobotNoToolFrame";
    case MessageCode::DistanceSpread:
      return "DistanceSpread";
    case MessageCode::OffsetExplainsResiduals:
      return "OffsetExplainsResiduals";
    case MessageCode::AdviceAtBase:
      return "AdviceAtBase";
    case MessageCode::AdviceAtPointOfUse:
      return "AdviceAtPointOfUse";
    case MessageCode::RotationDominatesBase:
      return "RotationDominatesBase";
    case MessageCode::RotationDominatesPointOfUse:
      return "RotationDominatesPointOfUse";
    case MessageCode::AdviceSpread:
      return "AdviceSpread";
    case MessageCode::SplitHalfNeedsPoints:
      return "SplitHalfNeedsPoints";
    case MessageCode::SplitHalfTooFewSamples:
      return "SplitHalfTooFewSamples";
    case MessageCode::SplitHalfFailed:
      return "SplitHalfFailed";
    case MessageCode::SplitHalfWarning:
      return "SplitHalfWarning";
    case MessageCode::SplitHalfSamples:
      return "SplitHalfSamples";
    case MessageCode::ExportNoRobot:
      return "ExportNoRobot";
    case MessageCode::ExportNoPose:
      return "ExportNoPose";
    case MessageCode::ExportNoToolFrame:
      return "ExportNoToolFrame";
    case MessageCode::ExportNeedPoses:
      return "ExportNeedPoses";
    case MessageCode::CompareNotSuccessful:
      return "CompareNotSuccessful";
    case MessageCode::CompareDifferentReference:
      return "CompareDifferentReference";
    case MessageCode::CompareMissingRobots:
      return "CompareMissingRobots";
    case MessageCode::CompareNoCommonRobot:
      return "CompareNoCommonRobot";
    case MessageCode::CompareNotSolved:
      return "CompareNotSolved";
  }
  return "?";
}

std::string englishText(const Message& m) {
  switch (m.code) {
    case MessageCode::None:
      return m.text;
    case MessageCode::PointTooFewSamples:
      if (intAt(m, 1) > 0)  // what took the others matters more than teaching more of the same
        return pointText(
            m, "usable samples " + num(intAt(m, 0)) + ", at least 4 are needed; rejected as stale readings " +
                   num(intAt(m, 1)) +
                   " (check that the sensor's value changes as the wire moves, then teach again)");
      return pointText(m, num(intAt(m, 0)) + " usable samples, at least 4 are needed (teach more poses)");
    case MessageCode::PointUndetermined:
      return pointText(m, "the teach points do not determine the position");
    case MessageCode::PointNotConverged:
      return pointText(m, "the fit did not converge");
    case MessageCode::PointCoplanar:
      return coplanar(m, false);
    case MessageCode::PointCoplanarMirror:
      return coplanar(m, true);
    case MessageCode::PointGlobalSearch:
      return pointText(m, "the local fit failed; the position comes from the bounded global search");

    case MessageCode::ToolZAxisUndefined:
      return "calibration points 1 and 2 coincide: the tool's Z axis is undefined";
    case MessageCode::ToolXAxisUndefined:
      return "calibration point 3 lies on the line through points 1 and 2 (collinear points): the tool's X "
             "axis is undefined; point 3 must be off the Z axis";
    case MessageCode::ToolPointsCoincide:
      return "calibration points coincide";
    case MessageCode::PaperDivisionByZero:
      return "the paper's eq. (9) divides by zero for this layout";
    case MessageCode::NoToolFrame:
      return "no tool frame: " + causeText(m);
    case MessageCode::NoToolFrameNeedsPoints:
      return "no tool frame: it needs calibration points 1, 2 (on the tool's Z axis) and 3 (on its X "
             "axis); " +
             m.robot + " measured point" + (m.ints.size() == 1 ? " " : "s ") + joinInts(m.ints);

    case MessageCode::RegistrationSizeMismatch:
      return "registration: point lists differ in length";
    case MessageCode::RegistrationTooFewPoints:
      return "registration needs at least 3 calibration points measured by both robots";
    case MessageCode::RegistrationBadWeights:
      return "registration: weights must be positive";
    case MessageCode::RegistrationCollinear:
      return "the calibration points are collinear: the rotation about their common line is undetermined; "
             "point 3 must lie off the line through points 1 and 2";

    case MessageCode::JointInconsistent:
      return "joint solve: inconsistent problem sizes";
    case MessageCode::JointTooFewLengths:
      return "joint solve: " + num(intAt(m, 0)) + " wire lengths for " + num(intAt(m, 1)) + " unknowns";
    case MessageCode::JointUndetermined:
      return "joint solve: the data do not determine every unknown (the calibration points may be collinear)";
    case MessageCode::JointDiverged:
      return "joint solve diverged";

    case MessageCode::InvalidOptions:
      return "invalid options: " + causeText(m);
    case MessageCode::ProblemNoRobots:
      return "no samples: the input holds no robot";
    case MessageCode::ProblemNoReference:
      return "the reference robot is not in the input";
    case MessageCode::ProblemDuplicateRobot:
      return "robot '" + m.robot + "' appears twice";
    case MessageCode::ProblemRobotNoSamples:
      return "robot '" + m.robot + "' has no samples";
    case MessageCode::ProblemNonFinite:
      return "robot '" + m.robot + "' point " + num(m.point) + " sample " + num(intAt(m, 0)) +
             ": non-finite value";
    case MessageCode::ProblemTooFewSamples:
      return "robot '" + m.robot + "' point " + num(m.point) + " has " + num(intAt(m, 0)) +
             " enabled samples; at least 4 are needed (10 or more recommended): teach more poses";

    case MessageCode::Solved:
      return "solved " + num(intAt(m, 0)) + " robot" + (intAt(m, 0) == 1 ? "" : "s") + " with frame method " +
             m.other;
    case MessageCode::CannotRelate:
      return "cannot relate " + m.robot + " to " + m.other + ": " + causeText(m);
    case MessageCode::MirrorWeakEvidence:
      return m.robot + " point " + num(m.point) +
             ": the mirror solution could not be ruled out with confidence; teach poses at different "
             "distances from the teach plane";
    case MessageCode::MirrorLayoutPrior:
      return m.robot + " point " + num(m.point) +
             ": mirror solution resolved only by the layout prior; teach poses at different distances from "
             "the teach plane, or give the nominal tool geometry";
    case MessageCode::PaperNotRigid:
      return "frame method 'paper': eqs. (6), (8), (9) as printed; tool_frame and T_reference_robot are NOT "
             "rigid transforms (columns of length about 0.85); use only to compare with the paper's "
             "published numbers";
    case MessageCode::AcceptanceFailed:
      return "acceptance check failed: " + m.robot + " point " + num(m.point) + " validation sample " +
             num(intAt(m, 0)) + " measured " + fixed(valueAt(m, 0)) + " mm, predicted " +
             fixed(valueAt(m, 1)) + " mm (allowed " + fixed(valueAt(m, 2)) +
             " mm): do not export; re-check the tool and re-teach that point";
    case MessageCode::RejectedSamples: {
      std::string w;
      w.reserve(m.robot.size() + 140);
      w.append(m.robot)
          .append(" point ")
          .append(num(m.point))
          .append(": rejected sample")
          .append(m.samples.size() > 1 ? "s " : " ")
          .append(joinInts(m.samples));
      if (!m.stale.empty())
        w.append(" (stale reading, repeats the previous value: ").append(joinInts(m.stale)).append(")");
      return w.append(m.samples.size() > 1 ? "; check them, re-teach or re-enable them if they are right"
                                           : "; check it, re-teach or re-enable it if it is right");
    }
    case MessageCode::RobotNoToolFrame:
      return m.robot + ": " + causeText(m);
    case MessageCode::DistanceSpread: {
      std::string s;
      s.reserve(130);
      return s.append("distance between points ")
          .append(num(intAt(m, 0)))
          .append(" and ")
          .append(num(intAt(m, 1)))
          .append(" differs by ")
          .append(fixed(valueAt(m, 0)))
          .append(" mm between robots: a point is measured badly; check its residuals and re-teach it");
    }
    case MessageCode::OffsetExplainsResiduals: {
      std::string s;
      s.reserve(130);
      return s.append("a wire zero offset of about ")
          .append(fixed(valueAt(m, 0), 1))
          .append(" mm explains the residuals: RMS ")
          .append(fixed(valueAt(m, 1)))
          .append(" -> ")
          .append(fixed(valueAt(m, 2)))
          .append(" mm; solve with the offset estimated");
    }

    case MessageCode::AdviceAtBase:
      return advice(m, m.robot + "'s base origin");
    case MessageCode::AdviceAtPointOfUse:
      return advice(m, "the point of use");
    case MessageCode::RotationDominatesBase:
      return rotationDominates(m, m.robot + "'s base origin");
    case MessageCode::RotationDominatesPointOfUse:
      return rotationDominates(m, "the point of use");
    case MessageCode::AdviceSpread: {
      std::string s;
      s.reserve(130);
      return s.append("Spreading the calibration points twice as far apart (")
          .append(fixed(valueAt(m, 0), 0))
          .append(" mm) would bring it to about ")
          .append(fixed(valueAt(m, 1)))
          .append(" mm; teaching twice as many poses to about ")
          .append(fixed(valueAt(m, 2)))
          .append(" mm.");
    }

    case MessageCode::SplitHalfNeedsPoints:
      return "needs calibration points 1, 2 and 3";
    case MessageCode::SplitHalfTooFewSamples:
      return "point " + num(m.point) + " has " + num(intAt(m, 0)) +
             " usable samples; each half needs at least 4";
    case MessageCode::SplitHalfFailed:
      return "half " + num(intAt(m, 0)) + ": " + causeText(m);
    case MessageCode::SplitHalfWarning: {
      const std::string cause = causeText(m);
      std::string s;
      s.reserve(cause.size() + 16);
      return s.append("split-half ").append(num(intAt(m, 0))).append(", ").append(cause);
    }
    case MessageCode::SplitHalfSamples:
      return "samples " + num(intAt(m, 0)) + "-" + num(intAt(m, 1)) + " vs " + num(intAt(m, 2)) + "-" +
             num(intAt(m, 3));

    case MessageCode::ExportNoRobot:
      return "no robot named '" + m.robot + "' in the result";
    case MessageCode::ExportNoPose:
      return "robot '" + m.robot +
             "' has no pose in the result (it needs at least the three calibration points)";
    case MessageCode::ExportNoToolFrame: {
      const std::string why = causeText(m);
      return "robot '" + m.robot + "' has no calibration tool frame" +
             (why.empty() ? std::string() : ": " + why);
    }
    case MessageCode::ExportNeedPoses:
      return "robots '" + m.robot + "' and '" + m.other + "' both need a pose in the result";
    case MessageCode::CompareNotSuccessful:
      return "only successful calibrations can be compared";
    case MessageCode::CompareDifferentReference:
      return "the two calibrations use different reference robots (" + m.robot + " and " + m.other +
             "): their poses are in different frames";
    case MessageCode::CompareMissingRobots: {
      std::string s = "not in both calibrations:";
      for (const auto& n : m.names)
        s += " " + n;
      return s;
    }
    case MessageCode::CompareNoCommonRobot:
      return "no robot located in both calibrations";
    case MessageCode::CompareNotSolved:
      return "session " + m.other + " has not been solved";
  }
  return m.text;
}

Message composed(Message m) {
  m.text = englishText(m);
  return m;
}

Message message(MessageCode code) {
  Message m;
  m.code = code;
  return composed(std::move(m));
}

Message pointMessage(MessageCode code, int point) {
  Message m;
  m.code = code;
  m.point = point;
  return composed(std::move(m));
}

Message plainMessage(std::string text) {
  Message m;
  m.text = std::move(text);
  return m;
}

Message forRobot(Message m, const std::string& robot) {
  m.robot = robot;
  return composed(std::move(m));
}

Message wrapping(MessageCode code, Message cause) {
  Message m;
  m.code = code;
  m.cause.push_back(std::move(cause));
  return composed(std::move(m));
}

void append(std::vector<std::string>& texts, std::vector<Message>& messages, Message m) {
  appendComposed(texts, messages, composed(std::move(m)));
}

void appendComposed(std::vector<std::string>& texts, std::vector<Message>& messages, Message m) {
  texts.push_back(m.text);
  messages.push_back(std::move(m));
}

}  // namespace wirecal::calib
