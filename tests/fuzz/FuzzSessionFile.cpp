// The session file reader (wirecal.session/1) on arbitrary bytes: files come from other PCs and from
// the autosave of a wizard that may have died mid-write. The file is lossless, so whatever the reader
// accepts must come back identical through the writer, and the writer's text must be a fixed point.

#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzCheck.h"
#include "session/CsvExport.h"
#include "session/SessionFile.h"

using namespace wirecal;
using namespace wirecal::session;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string json(reinterpret_cast<const char*>(data), size);
  std::string error;
  const auto s = sessionFromJson(json, &error);
  if (!s) {
    WIRECAL_FUZZ_CHECK(!error.empty(), "a rejected file says why");
    return 0;
  }
  for (const auto& x : s->samples) {
    WIRECAL_FUZZ_CHECK(s->findRobot(x.robot) != nullptr, "the sample's robot is in the session");
    WIRECAL_FUZZ_CHECK(x.point >= 1 && x.sample >= 1, "point and sample numbers are positive");
  }

  const std::string written = sessionToJson(*s);
  std::string error2;
  const auto back = sessionFromJson(written, &error2);
  WIRECAL_FUZZ_CHECK(back.has_value(), "what the writer writes, the reader reads");
  WIRECAL_FUZZ_CHECK(fuzz::sameSession(*s, *back), "a session survives its file without loss");
  WIRECAL_FUZZ_CHECK(sessionToJson(*back) == written, "the written file is a fixed point");

  // What the wizard and the command line do next with a loaded session.
  if (const auto problem = s->toProblem(s->reference)) (void)inputHash(*problem);
  (void)sessionToCsv(*s);
  return 0;
}
