#pragma once
// Rigid transforms in the notation of the method document: T_A_B is the pose of frame B in frame A,
// x_A = T_A_B * x_B, rotation columns are B's axes expressed in A. Units: millimetres, radians.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wirecal::geometry {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Iso3 = Eigen::Isometry3d;

// Skew-symmetric matrix [v]x with [v]x * w == v.cross(w).
Mat3 skew(const Vec3& v);

// SO(3) exponential of a rotation vector (axis * angle, rad). Exact for all angles.
Mat3 expSO3(const Vec3& rotation_vector);

// SO(3) logarithm: the rotation vector with angle in [0, pi]. At exactly pi the sign is one of the
// two valid choices. R must be a rotation matrix (orthonormal, det +1).
Vec3 logSO3(const Mat3& R);

// Builds a rigid transform from rotation and translation.
Iso3 makeTransform(const Mat3& R, const Vec3& t);

// The rigid transform held in a 4x4 matrix (its last row is ignored).
Iso3 toIsometry(const Mat4& M);

// Angle (rad, in [0, pi]) of the relative rotation between two rotations: |log(Ra^T Rb)|.
double rotationAngleBetween(const Mat3& Ra, const Mat3& Rb);

// Nearest rotation matrix (Frobenius) to M, via SVD; det +1.
Mat3 nearestRotation(const Mat3& M);

// True when the 3x3 part of M is orthonormal with det +1 within tol and the last row is 0 0 0 1.
bool isRigid(const Mat4& M, double tol = 1e-6);

// Degrees / radians.
constexpr double kPi = 3.14159265358979323846;
constexpr double deg2rad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double rad2deg(double rad) {
  return rad * 180.0 / kPi;
}

// Wraps an angle in degrees into (-180, 180].
double wrapDeg180(double deg);

}  // namespace wirecal::geometry
