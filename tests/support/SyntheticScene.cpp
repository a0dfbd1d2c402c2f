#include "support/SyntheticScene.h"

#include "calib/Calibration.h"

namespace wirecal::testing {

session::Session sessionFromCell(const Cell& cell, const CellSpec& spec,
                                 const std::vector<std::string>& brands) {
  session::Session s;
  s.name = "synthetic";
  for (size_t r = 0; r < cell.problem.robots.size(); ++r)
    s.robots.push_back({cell.problem.robots[r].name, r < brands.size() ? brands[r] : std::string()});
  for (size_t k = 0; k < spec.points_G.size(); ++k)
    s.points.push_back({static_cast<int>(k) + 1, spec.points_G[k], ""});
  for (const auto& rd : cell.problem.robots)
    for (const auto& pd : rd.points)
      for (const auto& o : pd.samples) {
        session::Sample smp;
        smp.robot = rd.name;
        smp.point = pd.point;
        smp.sample = o.sample;
        smp.wire_length_mm = o.wire_length_mm;
        smp.tcp_mm = o.tcp_mm;
        smp.enabled = o.enabled;
        smp.validation = o.validation;
        s.samples.push_back(smp);
      }
  return s;
}

session::SceneData paperScene(unsigned seed, bool solved) {
  CellSpec spec;
  spec.seed = seed;
  spec.names = {"ABB", "KUKA"};
  const Cell cell = makeCell(spec);
  const session::Session s = sessionFromCell(cell, spec, {"abb", "kuka"});
  if (!solved) return session::buildScene(s, "", nullptr);
  const auto problem = s.toProblem("");
  const calib::CalibrationResult result = solveCalibration(*problem, calib::CalibrationOptions{});
  return session::buildScene(s, "", &result);
}

}  // namespace wirecal::testing
