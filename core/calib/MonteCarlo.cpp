#include "calib/MonteCarlo.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace wirecal::calib {

MonteCarloResult monteCarlo(const Problem& pb, const CalibrationOptions& options,
                            const CalibrationResult& base, int runs, unsigned seed,
                            const std::function<bool(int, int)>& progress) {
  MonteCarloResult mc;
  if (!base.ok()) {
    mc.error = "Monte Carlo needs a successful solve first";
    return mc;
  }
  if (runs < 2) {
    mc.error = "Monte Carlo needs at least 2 runs";
    return mc;
  }
  CalibrationOptions o = options;
  o.split_half = false;
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss;
  const Vec3 tool = base.tool_centre_ref_mm;
  struct Acc {
    std::vector<Eigen::Matrix<double, 6, 1>> pose;
    std::vector<double> tool, origin;
  };
  std::vector<Acc> acc(base.robots.size());
  for (int run = 0; run < runs; ++run) {
    Problem copy = pb;
    for (size_t r = 0; r < copy.robots.size(); ++r)
      for (size_t k = 0; k < copy.robots[r].points.size(); ++k) {
        const PointFit& f = base.robots[r].points[k].fit;
        for (size_t j = 0; j < copy.robots[r].points[k].samples.size(); ++j) {
          auto& s = copy.robots[r].points[k].samples[j];
          const SampleStatus st = f.samples[j].status;
          if (st == SampleStatus::Outlier || st == SampleStatus::Stale) s.enabled = false;
          if (st != SampleStatus::Used) continue;
          s.wire_length_mm =
              (s.tcp_mm - f.position_mm).norm() - base.wire_offset_mm + f.sigma_mm * gauss(rng);
          s.raw.clear();
        }
      }
    const auto res = solveCalibration(copy, o);
    if (!res.ok()) {
      ++mc.failures;
    } else {
      ++mc.runs;
      for (size_t r = 0; r < res.robots.size(); ++r) {
        const auto& rr = res.robots[r];
        const auto& b = base.robots[r];
        if (rr.is_reference || !rr.has_pose || !b.has_pose) continue;
        Eigen::Matrix<double, 6, 1> d;
        d.head<3>() = rr.T_reference_robot.block<3, 1>(0, 3) - b.T_reference_robot.block<3, 1>(0, 3);
        d.tail<3>() = geometry::logSO3(geometry::nearestRotation(
            rr.T_reference_robot.block<3, 3>(0, 0) * b.T_reference_robot.block<3, 3>(0, 0).transpose()));
        acc[r].pose.push_back(d);
        // The same physical points, mapped by the re-solved and by the base pose.
        const Eigen::Vector4d q_tool = b.T_reference_robot.inverse() * tool.homogeneous();
        const Eigen::Vector4d q_origin(0, 0, 0, 1);
        acc[r].tool.push_back((rr.T_reference_robot * q_tool - b.T_reference_robot * q_tool).norm());
        acc[r].origin.push_back((rr.T_reference_robot * q_origin - b.T_reference_robot * q_origin).norm());
      }
    }
    if (progress && !progress(run + 1, runs)) {
      mc.cancelled = true;
      break;
    }
  }
  auto rms = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v)
      s += x * x;
    return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
  };
  auto q95 = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1,
                      static_cast<size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1)];
  };
  for (size_t r = 0; r < acc.size(); ++r) {
    if (acc[r].pose.size() < 2) continue;
    MonteCarloRobot m;
    m.name = base.robots[r].name;
    Eigen::Matrix<double, 6, 1> mean = Eigen::Matrix<double, 6, 1>::Zero();
    for (const auto& d : acc[r].pose)
      mean += d;
    mean /= static_cast<double>(acc[r].pose.size());
    Eigen::Matrix<double, 6, 1> var = Eigen::Matrix<double, 6, 1>::Zero();
    for (const auto& d : acc[r].pose)
      var += (d - mean).cwiseAbs2();
    var /= static_cast<double>(acc[r].pose.size() - 1);
    for (int i = 0; i < 3; ++i) {
      m.sd_translation_mm[i] = std::sqrt(var(i));
      m.sd_rotation_deg[i] = geometry::rad2deg(std::sqrt(var(3 + i)));
    }
    m.sd_tool_mm = rms(acc[r].tool);
    m.r95_tool_mm = q95(acc[r].tool);
    m.sd_origin_mm = rms(acc[r].origin);
    m.r95_origin_mm = q95(acc[r].origin);
    mc.robots.push_back(m);
  }
  mc.ok = mc.runs >= 2;
  if (!mc.ok && mc.error.empty()) mc.error = "too few Monte Carlo copies solved";
  return mc;
}

}  // namespace wirecal::calib
