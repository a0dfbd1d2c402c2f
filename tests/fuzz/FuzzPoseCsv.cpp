// The flange-pose CSV import (wirecal-cli tcp --input) on arbitrary bytes; the first byte picks the
// convention. Accepted poses must be usable by the TCP solver: positive unique pose numbers, finite
// positions and proper rotation matrices.

#include <cstddef>
#include <cstdint>
#include <set>
#include <sstream>
#include <string>
#include <variant>

#include "FuzzCheck.h"
#include "session/PoseCsvImport.h"

using namespace wirecal;
using namespace wirecal::session;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr geometry::Brand kBrands[] = {geometry::Brand::Kuka,    geometry::Brand::Abb,
                                         geometry::Brand::Fanuc,   geometry::Brand::Ur,
                                         geometry::Brand::Staubli, geometry::Brand::Yaskawa};
  const geometry::Brand brand = kBrands[data[0] % 6];
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  const auto result = importFlangePosesCsv(in, "fuzz.csv", brand);
  if (const auto* e = std::get_if<ImportError>(&result)) {
    WIRECAL_FUZZ_CHECK(e->line >= 0 && !e->message.empty(), "an error names its line and says what is wrong");
    return 0;
  }
  const auto& poses = std::get<std::vector<FlangePoseRow>>(result);
  WIRECAL_FUZZ_CHECK(!poses.empty(), "at least one pose");
  std::set<int> numbers;
  for (const auto& p : poses) {
    WIRECAL_FUZZ_CHECK(p.pose >= 1 && numbers.insert(p.pose).second, "positive, unique pose numbers");
    WIRECAL_FUZZ_CHECK(p.position_mm.allFinite(), "a finite position");
    WIRECAL_FUZZ_CHECK(p.R.allFinite(), "a finite rotation");
    const double orthogonality = (p.R.transpose() * p.R - geometry::Mat3::Identity()).cwiseAbs().maxCoeff();
    WIRECAL_FUZZ_CHECK(orthogonality < 1e-9 && p.R.determinant() > 0, "a proper rotation");
  }
  return 0;
}
