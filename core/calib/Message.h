#pragma once
// What core tells the operator (warnings, advice, why something failed), in a form any language can
// word: a code, the robot, point and numbers it is about, and core's English sentence in `text`, the
// one the command line, the result JSON and the report print. The wizard words each code in the
// operator's language (ui/wizard/CoreText.h) and shows `text` for a code it does not know.
//
// Every English sentence is composed in one place, englishText(), from the message's own fields: a
// message is built by setting its code and fields and then composed(), so that the text and the fields
// cannot say different things. No Qt.

#include <string>
#include <vector>

namespace wirecal::calib {

// The fields each code uses are listed beside it, in the order the English text shows them; fields not
// listed stay empty. `ints` are counts and numbers, `values` measured quantities (mm, deg).
enum class MessageCode {
  None,  // a text without a code: only `text` is set (the wizard shows it as it is)

  // One calibration point fitted for one robot (PointFit::error and PointFit::warnings): `point`. With
  // `robot` set (in the result's warnings and messages), the text starts with the robot's name.
  PointTooFewSamples,   // ints {usable samples}
  PointUndetermined,    // the teach points do not determine the position
  PointNotConverged,    // the fit did not converge
  PointCoplanar,        // values {thickness mm, extent mm, sd along the plane normal mm}
  PointCoplanarMirror,  // as PointCoplanar, and a mirror solution fits the wire lengths as well
  PointGlobalSearch,    // the local fit failed; the position comes from the global search

  // The tool frame from calibration points 1, 2, 3 (ToolFrameResult::error).
  ToolZAxisUndefined,      // points 1 and 2 coincide
  ToolXAxisUndefined,      // point 3 on the line through points 1 and 2
  ToolPointsCoincide,      // (the paper's construction)
  PaperDivisionByZero,     // the paper's eq. (9) divides by zero
  NoToolFrame,             // cause {the tool frame's error}
  NoToolFrameNeedsPoints,  // robot; ints {the points it measured}

  // Registration of one robot's points onto the reference robot's (RegistrationResult::error).
  RegistrationSizeMismatch,
  RegistrationTooFewPoints,
  RegistrationBadWeights,
  RegistrationCollinear,

  // The joint solve (JointSolution::error).
  JointInconsistent,
  JointTooFewLengths,  // ints {wire lengths, unknowns}
  JointUndetermined,
  JointDiverged,

  // The input (validateProblem) and the options.
  InvalidOptions,         // cause {the options' error, text only}
  ProblemNoRobots,        // no samples: the input holds no robot
  ProblemNoReference,     // the reference robot is not in the input
  ProblemDuplicateRobot,  // robot
  ProblemRobotNoSamples,  // robot
  ProblemNonFinite,       // robot, point; ints {sample}
  ProblemTooFewSamples,   // robot, point; ints {enabled samples}

  // The calibration (CalibrationResult::message and ::warnings).
  Solved,                   // ints {robots}; other = the frame method's name
  CannotRelate,             // robot, other = the reference robot; cause {why}
  MirrorWeakEvidence,       // robot, point
  MirrorLayoutPrior,        // robot, point
  PaperNotRigid,            // frame method 'paper': not rigid transforms
  AcceptanceFailed,         // robot, point; ints {sample}; values {measured mm, predicted mm, allowed mm}
  RejectedSamples,          // robot, point; samples {rejected}; stale {those among them that are stale}
  RobotNoToolFrame,         // robot; cause {RobotResult::tool_frame_message}
  DistanceSpread,           // ints {point a, point b}; values {spread mm}
  OffsetExplainsResiduals,  // values {estimated wire offset mm, joint RMS without, with it (mm)}

  // The uncertainty advice (RobotResult::advice_messages), at this robot's base origin or at the point
  // of use.
  AdviceAtBase,                 // robot; values {tool sd, tool r95, lever arm, sd there, r95 there} (mm)
  AdviceAtPointOfUse,           // as AdviceAtBase
  RotationDominatesBase,        // robot; values {rotation sd deg, lever arm mm, span of the points mm}
  RotationDominatesPointOfUse,  // values as RotationDominatesBase
  AdviceSpread,                 // values {twice the span mm, sd then mm, sd with twice the poses mm}

  // The split-half check (SplitHalf::note, ::halves and ::warnings).
  SplitHalfNeedsPoints,    // needs calibration points 1, 2 and 3
  SplitHalfTooFewSamples,  // point; ints {usable samples}
  SplitHalfFailed,         // ints {half}; cause {the half's fit or tool frame error}
  SplitHalfWarning,        // ints {half}; cause {the half's point fit warning}
  SplitHalfSamples,        // ints {first, last of half 1, first, last of half 2}

  // Layers above calib that describe a result: what to export (exporters::selectTransform) ...
  ExportNoRobot,      // robot
  ExportNoPose,       // robot
  ExportNoToolFrame,  // robot; cause {its tool frame message}, when known
  ExportNeedPoses,    // robot, other
  // ... and comparing two stored results (session::compareResults).
  CompareNotSuccessful,
  CompareDifferentReference,  // robot = a's reference, other = b's
  CompareMissingRobots,       // names {robots in only one of the calibrations}
  CompareNoCommonRobot,
  CompareNotSolved,  // other = the session's id
};

// One past the last code, to go through all of them (tests).
inline constexpr int kMessageCodeCount = static_cast<int>(MessageCode::CompareNotSolved) + 1;
// The code's name as written here ("PointCoplanar"), for logs and tests.
const char* messageCodeName(MessageCode code);

struct Message {
  MessageCode code = MessageCode::None;
  std::string robot;
  std::string other;  // a second robot, the frame method or a session id (see the code)
  int point = 0;
  std::vector<int> ints;
  std::vector<double> values;
  std::vector<int> samples, stale;
  std::vector<std::string> names;
  std::vector<Message> cause;  // at most one: the message this one explains or wraps (its text as composed)
  std::string text;            // English, composed by englishText()

  bool empty() const { return code == MessageCode::None && text.empty(); }
};

// The English sentence of a message from its code and fields (C locale numbers, as printed since the
// first release). For MessageCode::None, `text` as it is.
std::string englishText(const Message& m);

// m with its text composed.
Message composed(Message m);
// A message of that code with no fields, composed.
Message message(MessageCode code);
// A message about a calibration point, composed.
Message pointMessage(MessageCode code, int point);
// A text without a code (for a detail that has none, e.g. an option's error).
Message plainMessage(std::string text);
// A point fit's message as the result lists it: with the robot's name in front.
Message forRobot(Message m, const std::string& robot);
// A message that explains or wraps another one.
Message wrapping(MessageCode code, Message cause);

// Appends the composed message and its text to the two lists that carry them side by side.
void append(std::vector<std::string>& texts, std::vector<Message>& messages, Message m);
// The same for a message just composed (by composed(), forRobot(), wrapping() and the like): its text
// is not composed again.
void appendComposed(std::vector<std::string>& texts, std::vector<Message>& messages, Message m);

}  // namespace wirecal::calib
