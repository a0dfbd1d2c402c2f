// parseTcpText on arbitrary text: operators paste whatever their pendant or spreadsheet shows.

#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzCheck.h"
#include "session/TcpText.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (const auto v = wirecal::session::parseTcpText(text))
    WIRECAL_FUZZ_CHECK(v->allFinite(), "a finite position");
  return 0;
}
