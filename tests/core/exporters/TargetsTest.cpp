// What to export for a robot: when there is nothing, the reason names the robot, as core's English text
// and as a message the wizard words in the operator's language.

#include <catch2/catch.hpp>

#include "exporters/Targets.h"

using namespace wirecal::exporters;

TEST_CASE("Nothing to export: the reason names the robot, as text and as a message", "[exporters]") {
  using wirecal::calib::MessageCode;
  wirecal::calib::CalibrationResult res;
  res.status = wirecal::calib::Status::Success;
  wirecal::calib::RobotResult ref, one;
  ref.name = "ABB";
  ref.is_reference = ref.has_pose = ref.has_tool_frame = true;
  one.name = "IRB120";
  one.tool_frame_message = wirecal::calib::message(MessageCode::ToolZAxisUndefined);
  one.tool_frame_note = one.tool_frame_message.text;
  res.robots = {ref, one};
  struct Case {
    std::string robot, what;
    MessageCode code;
  };
  for (const Case& c :
       {Case{"KUKA", "pose", MessageCode::ExportNoRobot}, Case{"IRB120", "pose", MessageCode::ExportNoPose},
        Case{"IRB120", "tool-frame", MessageCode::ExportNoToolFrame},
        Case{"ABB", "robot:KUKA", MessageCode::ExportNoRobot},
        Case{"ABB", "robot:IRB120", MessageCode::ExportNeedPoses}}) {
    const auto s = selectTransform(res, c.robot, *targetFromString(c.what), Format::Kuka);
    INFO(c.robot << " " << c.what << ": " << s.error);
    CHECK_FALSE(s.ok);
    CHECK(s.error_message.code == c.code);
    CHECK(s.error == s.error_message.text);
    CHECK(s.error == wirecal::calib::englishText(s.error_message));
    CHECK(s.error.find(s.error_message.robot) != std::string::npos);
  }
  const auto tf = selectTransform(res, "IRB120", *targetFromString("tool-frame"), Format::Kuka);
  REQUIRE(tf.error_message.cause.size() == 1);
  CHECK(tf.error_message.cause[0].code == MessageCode::ToolZAxisUndefined);
  CHECK(tf.error == "robot 'IRB120' has no calibration tool frame: " + one.tool_frame_note);
}
