#pragma once
// Position uncertainty of a robot pose applied at a point (method.md section 4, interchange
// `uncertainty`): sd_mm = sqrt(trace of the 3x3 covariance), r95_mm = radius of the sphere that holds
// the error with 95 % probability under the Gaussian model (not the 1-D 1.96 sigma).

#include "geometry/Transform.h"

#include <Eigen/Core>

namespace wirecal::calib {

using geometry::Mat3;
using geometry::Mat4;
using geometry::Vec3;

using PoseCovariance = Eigen::Matrix<double, 6, 6>;  // [translation mm; rotation rad], reference frame

struct PointUncertainty {
  double sd_mm = 0;
  double r95_mm = 0;
  Mat3 covariance_mm2 = Mat3::Zero();
  double translation_sd_mm = 0;  // the part from the translation uncertainty alone
  double rotation_sd_mm = 0;     // the part from the rotation uncertainty times the lever arm
  double lever_arm_mm = 0;       // distance from the pose's origin to the point
};

// Error of x_ref = T_ref_robot * x_robot at the reference-frame point q_ref: with a perturbation
// dt (translation) and dtheta (rotation about the reference axes), dx = dt + dtheta x (q - t).
PointUncertainty uncertaintyAt(const PoseCovariance& cov, const Mat4& T_ref_robot, const Vec3& q_ref_mm);

// 1-sigma (sqrt trace) at q_ref if the calibration points were spread k times wider: the covariance is
// re-centred at the tool (error at the tool; rotation) and its rotation part divided by k, since the
// rotation is known in proportion to 1 / (spread of the points). An estimate for "what if" advice.
double sdIfSpread(const PoseCovariance& cov, const Mat4& T_ref_robot, const Vec3& tool_ref_mm,
                  const Vec3& q_ref_mm, double k);

// P(|e| <= r) for e ~ N(0, cov) in 3-D by quadrature. Measured against an independent quadrature
// (UncertaintyTest) over axis ratios up to 1e4: within 2e-9 where r^2 is at least 36 times the smallest
// variance or the axes are within a factor 3 of each other, within 3e-7 elsewhere where r^2 is at least
// twice the largest variance (so for every 95 % radius), and within 4e-4 for r^2 below the largest
// variance with axis ratios of hundreds.
double probabilityInSphere(const Mat3& cov, double r);

// The radius r with probabilityInSphere(cov, r) == p.
double sphereRadius(const Mat3& cov, double p);

namespace detail {
// The distribution of |e|^2 at x: its cumulative probability and its density (d cdf / dx), by the
// quadrature of probabilityInSphere. Exposed for tests.
void squaredRadiusDistribution(const Mat3& cov, double x, double& cdf, double& pdf);
}  // namespace detail

}  // namespace wirecal::calib
