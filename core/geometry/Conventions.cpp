#include "geometry/Conventions.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace wirecal::geometry {

namespace {

// Tolerance of the gimbal-lock flag: middle angle within this many radians of +-90 deg.
constexpr double kGimbalLockTolRad = 1e-6;

char lowerAscii(char ch) {
  return (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a') : ch;
}

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                            [](char x, char y) { return lowerAscii(x) == lowerAscii(y); });
}

double atan2Deg(double y, double x) {
  return wrapDeg180(rad2deg(std::atan2(y, x)));
}

bool nearGimbalLock(double middle_rad) {
  return kPi / 2.0 - std::abs(middle_rad) < kGimbalLockTolRad;
}

// R = Rz(z) Ry(y) Rx(x), angles in degrees. Returned as {x, y, z}.
Mat3 rotationZyx(double x_deg, double y_deg, double z_deg) {
  const double cx = std::cos(deg2rad(x_deg));
  const double sx = std::sin(deg2rad(x_deg));
  const double cy = std::cos(deg2rad(y_deg));
  const double sy = std::sin(deg2rad(y_deg));
  const double cz = std::cos(deg2rad(z_deg));
  const double sz = std::sin(deg2rad(z_deg));
  Mat3 R;
  R << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,  //
      sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,   //
      -sy, cy * sx, cy * cx;
  return R;
}

struct Angles3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  bool gimbal_lock = false;
};

// Inverse of rotationZyx: y in [-90, 90], x and z in (-180, 180]; at gimbal lock x = 0.
Angles3 decodeZyx(const Mat3& R) {
  // cos(y) from the four elements that carry it, averaged for robustness.
  const double cy =
      std::sqrt(0.5 * (R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0) + R(2, 1) * R(2, 1) + R(2, 2) * R(2, 2)));
  const double y_rad = std::atan2(-R(2, 0), cy);
  Angles3 out;
  out.y = rad2deg(y_rad);
  if (nearGimbalLock(y_rad)) {
    // With x = 0, R = Rz(z) Ry(y) and its second column is (-sin z, cos z, 0) for any y.
    out.gimbal_lock = true;
    out.x = 0.0;
    out.z = atan2Deg(-R(0, 1), R(1, 1));
  } else {
    out.z = atan2Deg(R(1, 0), R(0, 0));
    out.x = atan2Deg(R(2, 1), R(2, 2));
  }
  return out;
}

}  // namespace

std::optional<Brand> brandFromString(std::string_view name) {
  for (Brand b : {Brand::Kuka, Brand::Abb, Brand::Fanuc, Brand::Ur, Brand::Staubli, Brand::Yaskawa}) {
    if (equalsIgnoreCase(name, brandName(b))) return b;
  }
  return std::nullopt;
}

std::string brandName(Brand brand) {
  switch (brand) {
    case Brand::Kuka:
      return "kuka";
    case Brand::Abb:
      return "abb";
    case Brand::Fanuc:
      return "fanuc";
    case Brand::Ur:
      return "ur";
    case Brand::Staubli:
      return "staubli";
    case Brand::Yaskawa:
      return "yaskawa";
  }
  return "unknown";
}

// KUKA: R = Rz(A) Ry(B) Rx(C).
Mat3 rotationFromKukaAbc(const EulerDeg& abc) {
  return rotationZyx(abc.c, abc.b, abc.a);
}

EulerDeg kukaAbcFromRotation(const Mat3& R) {
  const Angles3 d = decodeZyx(R);
  return EulerDeg{d.z, d.y, d.x, d.gimbal_lock};
}

// FANUC: R = Rz(R) Ry(P) Rx(W), stored as {a = W, b = P, c = R}.
Mat3 rotationFromFanucWpr(const EulerDeg& wpr) {
  return rotationZyx(wpr.a, wpr.b, wpr.c);
}

EulerDeg fanucWprFromRotation(const Mat3& R) {
  const Angles3 d = decodeZyx(R);
  return EulerDeg{d.x, d.y, d.z, d.gimbal_lock};
}

// Yaskawa: R = Rz(Rz) Ry(Ry) Rx(Rx), stored as {a = Rx, b = Ry, c = Rz}; same as FANUC.
Mat3 rotationFromYaskawa(const EulerDeg& rxyz) {
  return rotationFromFanucWpr(rxyz);
}

EulerDeg yaskawaFromRotation(const Mat3& R) {
  return fanucWprFromRotation(R);
}

// Staubli: R = Rx(Rx) Ry(Ry) Rz(Rz), stored as {a = Rx, b = Ry, c = Rz}.
Mat3 rotationFromStaubli(const EulerDeg& rxyz) {
  const double ca = std::cos(deg2rad(rxyz.a));
  const double sa = std::sin(deg2rad(rxyz.a));
  const double cb = std::cos(deg2rad(rxyz.b));
  const double sb = std::sin(deg2rad(rxyz.b));
  const double cc = std::cos(deg2rad(rxyz.c));
  const double sc = std::sin(deg2rad(rxyz.c));
  Mat3 R;
  R << cb * cc, -cb * sc, sb,                                     //
      sa * sb * cc + ca * sc, -sa * sb * sc + ca * cc, -sa * cb,  //
      -ca * sb * cc + sa * sc, ca * sb * sc + sa * cc, ca * cb;
  return R;
}

EulerDeg staubliFromRotation(const Mat3& R) {
  const double cb =
      std::sqrt(0.5 * (R(0, 0) * R(0, 0) + R(0, 1) * R(0, 1) + R(1, 2) * R(1, 2) + R(2, 2) * R(2, 2)));
  const double b_rad = std::atan2(R(0, 2), cb);
  EulerDeg out;
  out.b = rad2deg(b_rad);
  if (nearGimbalLock(b_rad)) {
    // With Rz = 0, R = Rx(a) Ry(b) and its second column is (0, cos a, sin a) for any b.
    out.gimbal_lock = true;
    out.c = 0.0;
    out.a = atan2Deg(R(2, 1), R(1, 1));
  } else {
    out.a = atan2Deg(-R(1, 2), R(2, 2));
    out.c = atan2Deg(-R(0, 1), R(0, 0));
  }
  return out;
}

Mat3 rotationFromAbbQuaternion(const std::array<double, 4>& q) {
  const Eigen::Vector4d v(q[0], q[1], q[2], q[3]);
  const double n = v.norm();
  if (!std::isfinite(n) || !(n > 0.0)) {
    throw std::invalid_argument("ABB quaternion must be finite and non-zero");
  }
  const Eigen::Quaterniond quat(q[0] / n, q[1] / n, q[2] / n, q[3] / n);
  return quat.toRotationMatrix();
}

std::array<double, 4> abbQuaternionFromRotation(const Mat3& R) {
  // Shepperd's method: start from the largest of 4w^2, 4x^2, 4y^2, 4z^2 (all >= 1 for the largest).
  const double t = R.trace();
  const double r00 = R(0, 0);
  const double r11 = R(1, 1);
  const double r22 = R(2, 2);
  double w = 0.0;
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  if (t >= r00 && t >= r11 && t >= r22) {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + t));  // 4w
    w = 0.25 * s;
    x = (R(2, 1) - R(1, 2)) / s;
    y = (R(0, 2) - R(2, 0)) / s;
    z = (R(1, 0) - R(0, 1)) / s;
  } else if (r00 >= r11 && r00 >= r22) {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + r00 - r11 - r22));  // 4x
    x = 0.25 * s;
    w = (R(2, 1) - R(1, 2)) / s;
    y = (R(0, 1) + R(1, 0)) / s;
    z = (R(0, 2) + R(2, 0)) / s;
  } else if (r11 >= r22) {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 - r00 + r11 - r22));  // 4y
    y = 0.25 * s;
    w = (R(0, 2) - R(2, 0)) / s;
    x = (R(0, 1) + R(1, 0)) / s;
    z = (R(1, 2) + R(2, 1)) / s;
  } else {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 - r00 - r11 + r22));  // 4z
    z = 0.25 * s;
    w = (R(1, 0) - R(0, 1)) / s;
    x = (R(0, 2) + R(2, 0)) / s;
    y = (R(1, 2) + R(2, 1)) / s;
  }
  std::array<double, 4> q{w, x, y, z};
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (n > 0.0) {
    for (double& e : q)
      e /= n;
  }
  // Sign: q1 >= 0; when q1 == 0, the first non-zero component positive.
  bool flip = false;
  for (double e : q) {
    if (e != 0.0) {
      flip = e < 0.0;
      break;
    }
  }
  for (double& e : q) {
    if (flip) e = -e;
    if (e == 0.0) e = 0.0;  // no negative zero
  }
  return q;
}

Mat3 rotationFromUrRotationVector(const Vec3& rv_rad) {
  return expSO3(rv_rad);
}

Vec3 urRotationVectorFromRotation(const Mat3& R) {
  return logSO3(R);
}

}  // namespace wirecal::geometry
