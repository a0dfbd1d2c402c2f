// parseTcp on arbitrary text: operators paste whatever their pendant or spreadsheet shows. A position
// is finite and carries no reason; a refusal always carries one, worded, naming the accepted formats.

#include <cstddef>
#include <cstdint>
#include <string>

#include "FuzzCheck.h"
#include "session/TcpText.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace wirecal::session;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const TcpParse p = parseTcp(text);
  if (p.value) {
    WIRECAL_FUZZ_CHECK(p.value->allFinite(), "a finite position");
    WIRECAL_FUZZ_CHECK(p.error == TcpTextError::None && p.message.empty(), "a position has no reason");
  } else {
    WIRECAL_FUZZ_CHECK(p.error != TcpTextError::None, "a refusal has a reason");
    WIRECAL_FUZZ_CHECK(p.message == tcpTextErrorMessage(p.error), "a refusal is worded");
  }
  WIRECAL_FUZZ_CHECK(parseTcpText(text) == p.value, "the old entry point agrees");
  return 0;
}
