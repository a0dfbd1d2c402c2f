#pragma once
// Rotation conventions of the robot controller brands (see docs: interchange contract).
// All functions take and return angles in DEGREES and positions in MILLIMETRES unless the name says
// otherwise (UR uses metres and radians natively; its helpers say so).
//
//   KUKA  A, B, C        R = Rz(A) Ry(B) Rx(C)                       B in [-90, 90]
//   FANUC W, P, R        R = Rz(R) Ry(P) Rx(W)   (fixed axes X, Y, Z)
//   Yaskawa Rx, Ry, Rz   R = Rz(Rz) Ry(Ry) Rx(Rx)                    (same as FANUC)
//   Staubli Rx, Ry, Rz   R = Rx(Rx) Ry(Ry) Rz(Rz) (intrinsic X Y' Z')
//   ABB quaternion       [q1, q2, q3, q4] = [w, x, y, z], normalised, q1 >= 0
//   UR rotation vector   axis * angle (rad), angle in [0, pi]
//
// Decoding (matrix -> angles) picks the principal solution. At gimbal lock (middle angle +-90 deg)
// only the sum or difference of the outer angles is determined: the third angle (C for KUKA, W for
// FANUC/Yaskawa, Rz for Staubli) is set to 0 and `gimbal_lock` reports it.

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "geometry/Transform.h"

namespace wirecal::geometry {

enum class Brand { Kuka, Abb, Fanuc, Ur, Staubli, Yaskawa };

// Parses "kuka", "abb", "fanuc", "ur", "staubli", "yaskawa" (case-insensitive).
std::optional<Brand> brandFromString(std::string_view name);
// The lower-case name that brandFromString accepts (and the CLI's --convention uses), e.g. "kuka".
std::string brandName(Brand brand);

// Three Euler angles in degrees, in the order the brand names them
// (KUKA: A B C; FANUC: W P R; Yaskawa/Staubli: Rx Ry Rz).
struct EulerDeg {
  double a = 0.0;
  double b = 0.0;
  double c = 0.0;
  bool gimbal_lock = false;  // set by decoders when the middle angle is within 1e-6 rad of +-90 deg
};

Mat3 rotationFromKukaAbc(const EulerDeg& abc);
EulerDeg kukaAbcFromRotation(const Mat3& R);

Mat3 rotationFromFanucWpr(const EulerDeg& wpr);
EulerDeg fanucWprFromRotation(const Mat3& R);

Mat3 rotationFromYaskawa(const EulerDeg& rxyz);
EulerDeg yaskawaFromRotation(const Mat3& R);

Mat3 rotationFromStaubli(const EulerDeg& rxyz);
EulerDeg staubliFromRotation(const Mat3& R);

// ABB quaternion [q1 q2 q3 q4] = [w x y z]. The input need not be normalised (it is normalised);
// the output is normalised with q1 >= 0 (and, when q1 == 0, the first non-zero component > 0).
// rotationFromAbbQuaternion throws std::invalid_argument for a zero or non-finite quaternion.
Mat3 rotationFromAbbQuaternion(const std::array<double, 4>& q);
std::array<double, 4> abbQuaternionFromRotation(const Mat3& R);

// UR rotation vector in radians.
Mat3 rotationFromUrRotationVector(const Vec3& rv_rad);
Vec3 urRotationVectorFromRotation(const Mat3& R);

}  // namespace wirecal::geometry
