// exporters::parseFrame on arbitrary text; the first byte picks the format. Frames are pasted from
// pendants and controller files; a failure must be a message, never a crash.

#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzCheck.h"
#include "exporters/Exporters.h"

using namespace wirecal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto formats = exporters::allFormats();
  const exporters::Format f = formats[data[0] % formats.size()];
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  std::string error;
  if (!exporters::parseFrame(text, f, &error))
    WIRECAL_FUZZ_CHECK(!error.empty(), "a rejected frame says why");
  return 0;
}
