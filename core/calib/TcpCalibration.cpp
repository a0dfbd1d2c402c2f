#include "calib/TcpCalibration.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "calib/Text.h"

namespace wirecal::calib {

TcpResult calibrateTcp(const std::vector<FlangePose>& poses, const TcpOptions& options) {
  TcpResult res;
  const auto n = static_cast<Eigen::Index>(poses.size());
  if (poses.size() < kMinTcpPoses) {
    res.error = std::to_string(n) + " flange poses; at least " + std::to_string(kMinTcpPoses) +
                " with clearly different orientations are needed";
    return res;
  }
  Eigen::MatrixXd A(3 * n, 6);
  Eigen::VectorXd b(3 * n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto& p = poses[static_cast<size_t>(j)];
    A.block<3, 3>(3 * j, 0) = p.R;
    A.block<3, 3>(3 * j, 3) = -Mat3::Identity();
    b.segment<3>(3 * j) = -p.f_mm;
  }
  for (size_t i = 0; i < poses.size(); ++i)
    for (size_t k = i + 1; k < poses.size(); ++k)
      res.max_angle_deg = std::max(res.max_angle_deg,
                                   geometry::rad2deg(geometry::rotationAngleBetween(poses[i].R, poses[k].R)));
  const Eigen::Matrix<double, 6, 6> N = A.transpose() * A;
  Eigen::FullPivLU<Eigen::Matrix<double, 6, 6>> lu(N);
  lu.setThreshold(1e-10);
  if (!lu.isInvertible()) {
    res.error =
        "the flange orientations are (nearly) all the same (largest difference " +
        text::fixed(res.max_angle_deg, 1) +
        " deg): the tool offset is undetermined; touch the point from orientations that differ by 30 deg "
        "or more about at least two axes";
    return res;
  }
  const Eigen::Matrix<double, 6, 1> x = lu.solve(A.transpose() * b);
  res.tool_offset_mm = x.head<3>();
  res.fixed_point_mm = x.tail<3>();
  double ss = 0;
  for (const auto& p : poses) {
    const double r = (p.R * res.tool_offset_mm + p.f_mm - res.fixed_point_mm).norm();
    res.residuals_mm.push_back(r);
    ss += r * r;
  }
  res.rms_mm = std::sqrt(ss / static_cast<double>(n));
  const Eigen::Matrix<double, 6, 6> Ninv = lu.inverse();
  res.amplification = std::sqrt(std::max(0.0, Ninv.block<3, 3>(0, 0).trace()));
  if (res.max_angle_deg < options.min_spread_deg || res.amplification > options.max_amplification)
    res.warnings.push_back(
        "the orientations are too similar to determine the offset well (largest difference " +
        text::fixed(res.max_angle_deg, 1) + " deg; 1 mm of pose noise becomes " +
        text::fixed(res.amplification, 1) +
        " mm of offset error): touch the point from orientations that differ by 30 deg or more "
        "about at least two axes");
  if (res.rms_mm > options.max_rms_mm)
    res.warnings.push_back(
        "the poses do not touch one common point (RMS residual " + text::fixed(res.rms_mm) +
        " mm): check that the poses are flange poses in the chosen convention and that the "
        "tool touched the same point every time");
  if (n >= 5) {
    // A pose whose residual stands far out of the rest is probably a bad touch: compared with the
    // median residual, which one bad pose cannot inflate.
    std::vector<double> sorted = res.residuals_mm;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double med = sorted[static_cast<size_t>(n / 2)];
    for (size_t j = 0; j < poses.size(); ++j)
      if (res.residuals_mm[j] > 4.0 * med && res.residuals_mm[j] > 0.5)
        res.warnings.push_back("pose " + std::to_string(poses[j].pose) + " misses the common point by " +
                               text::fixed(res.residuals_mm[j]) + " mm: re-teach it");
  }
  res.ok = true;
  return res;
}

}  // namespace wirecal::calib
