#include "geometry/Transform.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace wirecal::geometry {

namespace {

// vee of the antisymmetric part: for R = exp([w]x), returns sin(theta) * axis.
Vec3 antisymmetricVee(const Mat3& R) {
  return 0.5 * Vec3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
}

}  // namespace

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return S;
}

Mat3 expSO3(const Vec3& rotation_vector) {
  const double theta2 = rotation_vector.squaredNorm();
  const double theta = std::sqrt(theta2);
  // R = I + a [v]x + b [v]x^2 with a = sin(t)/t, b = (1 - cos(t))/t^2.
  double a = 0.0;
  double b = 0.0;
  if (theta < 1e-4) {
    // Taylor series; the first omitted terms are below 1e-18.
    a = 1.0 - theta2 / 6.0 + theta2 * theta2 / 120.0;
    b = 0.5 - theta2 / 24.0 + theta2 * theta2 / 720.0;
  } else {
    a = std::sin(theta) / theta;
    const double half_sin = std::sin(0.5 * theta);
    b = 2.0 * half_sin * half_sin / theta2;  // 1 - cos(t) without cancellation
  }
  const Mat3 K = skew(rotation_vector);
  return Mat3::Identity() + a * K + b * (K * K);
}

Vec3 logSO3(const Mat3& R) {
  const Vec3 w = antisymmetricVee(R);  // sin(theta) * axis
  const double s = w.norm();
  const double c = std::clamp(0.5 * (R.trace() - 1.0), -1.0, 1.0);  // cos(theta)

  if (c >= 0.0) {
    // theta in [0, pi/2]: the antisymmetric part is well conditioned.
    if (s < 1e-6) {
      // theta / sin(theta) = 1 + s^2/6 + O(s^4).
      return (1.0 + s * s / 6.0) * w;
    }
    const double theta = std::atan2(s, c);
    return (theta / s) * w;
  }

  // theta in (pi/2, pi]: sin(theta) becomes small, so take the axis from the symmetric part,
  //   (R + R^T)/2 - cos(theta) I = (1 - cos(theta)) a a^T,
  // which at theta = pi is (R + I)/2 * 2 = 2 a a^T. The largest diagonal element selects the
  // best-conditioned column; the antisymmetric part only fixes the sign.
  const Mat3 B = 0.5 * (R + R.transpose()) - c * Mat3::Identity();
  Eigen::Index k = 0;
  B.diagonal().maxCoeff(&k);
  Vec3 axis = B.col(k);
  const double n = axis.norm();
  if (!(n > 0.0)) return Vec3::Zero();  // not a rotation matrix; nothing sensible to return
  axis /= n;
  double sin_theta = axis.dot(w);
  if (sin_theta < 0.0) {
    axis = -axis;
    sin_theta = -sin_theta;
  }
  const double theta = std::atan2(sin_theta, c);
  return theta * axis;
}

Iso3 makeTransform(const Mat3& R, const Vec3& t) {
  Iso3 T = Iso3::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

double rotationAngleBetween(const Mat3& Ra, const Mat3& Rb) {
  return logSO3(Ra.transpose() * Rb).norm();
}

Mat3 nearestRotation(const Mat3& M) {
  const Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3& U = svd.matrixU();
  const Mat3& V = svd.matrixV();
  Mat3 D = Mat3::Identity();
  D(2, 2) = (U * V.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return U * D * V.transpose();
}

bool isRigid(const Mat4& M, double tol) {
  if (!M.allFinite()) return false;
  const Mat3 R = M.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() > tol) return false;
  if (std::abs(R.determinant() - 1.0) > tol) return false;
  const Eigen::RowVector4d last = M.row(3);
  return std::abs(last(0)) <= tol && std::abs(last(1)) <= tol && std::abs(last(2)) <= tol &&
         std::abs(last(3) - 1.0) <= tol;
}

double wrapDeg180(double deg) {
  if (!std::isfinite(deg)) return deg;
  double r = std::fmod(deg, 360.0);  // (-360, 360), exact
  if (r > 180.0) {
    r -= 360.0;
  } else if (r <= -180.0) {
    r += 360.0;
  }
  return r == 0.0 ? 0.0 : r;  // no negative zero
}

Iso3 toIsometry(const Mat4& M) {
  Iso3 T = Iso3::Identity();
  T.linear() = M.block<3, 3>(0, 0);
  T.translation() = M.block<3, 1>(0, 3);
  return T;
}

}  // namespace wirecal::geometry
