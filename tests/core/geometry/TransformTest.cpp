#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "geometry/Transform.h"
#include "support/RandomGeometry.h"

using namespace wirecal::geometry;
using wirecal::testing::maxAbsDiff;
using wirecal::testing::randomRotation;
using wirecal::testing::randomUnitVector;

namespace {

Mat3 angleAxis(double angle_rad, const Vec3& axis) {
  return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

}  // namespace

TEST_CASE("skew matrix reproduces the cross product and is antisymmetric", "[geometry][transform]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int i = 0; i < 200; ++i) {
    const Vec3 v(u(rng), u(rng), u(rng));
    const Vec3 w(u(rng), u(rng), u(rng));
    const Mat3 S = skew(v);
    CHECK((S * w - v.cross(w)).norm() <= 1e-12);
    CHECK(maxAbsDiff(S.transpose(), -S) == 0.0);
  }
}

TEST_CASE("expSO3 matches Eigen::AngleAxisd for random rotation vectors", "[geometry][transform][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < 500; ++i) {
    const Vec3 axis = randomUnitVector(rng);
    const double theta = angle(rng);
    const Mat3 R = expSO3(theta * axis);
    INFO("theta = " << theta);
    CHECK(maxAbsDiff(R, angleAxis(theta, axis)) <= 1e-12);
    CHECK(std::abs(R.determinant() - 1.0) <= 1e-12);
  }
}

TEST_CASE("logSO3 inverts expSO3 for random rotations", "[geometry][transform][property]") {
  std::mt19937 rng(42);
  for (int i = 0; i < 500; ++i) {
    const Mat3 R = randomRotation(rng);
    const Vec3 v = logSO3(R);
    CHECK(v.norm() <= kPi + 1e-12);
    CHECK(maxAbsDiff(expSO3(v), R) <= 1e-9);
    // Independent check: the vector's angle and axis rebuild R through Eigen.
    CHECK(maxAbsDiff(angleAxis(v.norm(), v.normalized()), R) <= 1e-9);
  }
}

TEST_CASE("logSO3 recovers axis and angle built by Eigen::AngleAxisd", "[geometry][transform][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < 500; ++i) {
    const Vec3 axis = randomUnitVector(rng);
    const double theta = angle(rng);
    const Vec3 v = logSO3(angleAxis(theta, axis));
    INFO("theta = " << theta);
    CHECK((v - theta * axis).norm() <= 1e-9);
  }
}

TEST_CASE("expSO3 and logSO3 at small angles", "[geometry][transform]") {
  std::mt19937 rng(42);
  for (double theta : {0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-5, 1e-4, 1.0001e-4, 1e-3}) {
    for (int i = 0; i < 20; ++i) {
      const Vec3 v = theta * randomUnitVector(rng);
      INFO("theta = " << theta);
      const Mat3 R = expSO3(v);
      // First-order expansion (the second-order term is theta^2/2 <= 5e-7).
      CHECK(maxAbsDiff(R, Mat3::Identity() + skew(v)) <= 0.5 * theta * theta + 1e-16);
      CHECK(maxAbsDiff(R, angleAxis(theta, v.norm() > 0.0 ? v.normalized() : Vec3::UnitX())) <= 1e-15);
      const Vec3 back = logSO3(R);
      CHECK((back - v).norm() <= 1e-9 * theta + 1e-300);
    }
  }
  CHECK(logSO3(Mat3::Identity()).norm() == 0.0);
  CHECK(maxAbsDiff(expSO3(Vec3::Zero()), Mat3::Identity()) == 0.0);
}

TEST_CASE("logSO3 and expSO3 at and near 180 degree rotations", "[geometry][transform]") {
  std::mt19937 rng(42);
  std::vector<Vec3> axes = {Vec3::UnitX(),
                            Vec3::UnitY(),
                            Vec3::UnitZ(),
                            -Vec3::UnitX(),
                            Vec3(1.0, 1.0, 0.0).normalized(),
                            Vec3(1.0, -2.0, 3.0).normalized()};
  for (int i = 0; i < 50; ++i)
    axes.push_back(randomUnitVector(rng));

  for (const Vec3& axis : axes) {
    for (double theta : {kPi, kPi - 1e-12, kPi - 1e-9, kPi - 1e-6, kPi - 1e-3, 3.0, 2.0}) {
      INFO("axis = " << axis.transpose() << ", theta = " << theta);
      const Mat3 R = angleAxis(theta, axis);
      const Vec3 v = logSO3(R);
      CHECK(std::abs(v.norm() - theta) <= 1e-9);
      CHECK(maxAbsDiff(expSO3(v), R) <= 1e-9);
      // The axis is +-axis; at exactly pi either sign is valid, below pi the sign must match.
      const Vec3 n = v.normalized();
      CHECK(std::abs(std::abs(n.dot(axis)) - 1.0) <= 1e-9);
      if (theta < kPi - 1e-6) CHECK(n.dot(axis) > 0.0);
    }
  }

  // Exact 180 degree matrices about the coordinate axes.
  const Mat3 Rx180 = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  const Vec3 vx = logSO3(Rx180);
  CHECK(std::abs(std::abs(vx.x()) - kPi) <= 1e-15);
  CHECK(std::abs(vx.y()) == 0.0);
  CHECK(std::abs(vx.z()) == 0.0);
  const Mat3 Rz180 = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  const Vec3 vz = logSO3(Rz180);
  CHECK(std::abs(std::abs(vz.z()) - kPi) <= 1e-15);
  CHECK(maxAbsDiff(expSO3(vz), Rz180) <= 1e-15);
}

TEST_CASE("makeTransform maps points as x_A = R x_B + t", "[geometry][transform]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1000.0, 1000.0);
  for (int i = 0; i < 100; ++i) {
    const Mat3 R = randomRotation(rng);
    const Vec3 t(u(rng), u(rng), u(rng));
    const Vec3 p(u(rng), u(rng), u(rng));
    const Iso3 T = makeTransform(R, t);
    CHECK((T * p - (R * p + t)).norm() <= 1e-9);
    const Mat4 M = T.matrix();
    CHECK(maxAbsDiff(M.topLeftCorner<3, 3>(), R) == 0.0);
    CHECK((M.topRightCorner<3, 1>() - t).norm() == 0.0);
    CHECK(M.row(3) == Eigen::RowVector4d(0.0, 0.0, 0.0, 1.0));
    CHECK(((T.inverse() * T).matrix() - Mat4::Identity()).cwiseAbs().maxCoeff() <= 1e-9);
  }
}

TEST_CASE("rotationAngleBetween returns the relative rotation angle", "[geometry][transform][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < 300; ++i) {
    const Mat3 Ra = randomRotation(rng);
    const double theta = angle(rng);
    const Mat3 Rb = Ra * angleAxis(theta, randomUnitVector(rng));
    CHECK(std::abs(rotationAngleBetween(Ra, Rb) - theta) <= 1e-9);
    CHECK(std::abs(rotationAngleBetween(Rb, Ra) - theta) <= 1e-9);
    CHECK(rotationAngleBetween(Ra, Ra) <= 1e-12);
  }
  CHECK(std::abs(rotationAngleBetween(Mat3::Identity(), angleAxis(kPi, Vec3::UnitY())) - kPi) <= 1e-12);
  CHECK(std::abs(rotationAngleBetween(Mat3::Identity(), angleAxis(deg2rad(10.0), Vec3::UnitZ())) -
                 deg2rad(10.0)) <= 1e-12);
}

TEST_CASE("nearestRotation projects onto SO(3)", "[geometry][transform][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Mat3 R = randomRotation(rng);

    // A rotation is its own nearest rotation; a scaled rotation projects back to it.
    CHECK(maxAbsDiff(nearestRotation(R), R) <= 1e-12);
    CHECK(maxAbsDiff(nearestRotation(0.85 * R), R) <= 1e-12);

    // A slightly perturbed rotation stays close.
    Mat3 P = R;
    for (int k = 0; k < 9; ++k)
      P(k / 3, k % 3) += noise(rng);
    const Mat3 Q = nearestRotation(P);
    CHECK(maxAbsDiff(Q.transpose() * Q, Mat3::Identity()) <= 1e-12);
    CHECK(std::abs(Q.determinant() - 1.0) <= 1e-12);
    CHECK(maxAbsDiff(Q, R) <= 1e-2);

    // Any matrix, even one with det < 0: the result is a rotation and beats other rotations.
    Mat3 M;
    for (int k = 0; k < 9; ++k)
      M(k / 3, k % 3) = u(rng);
    const Mat3 N = nearestRotation(M);
    CHECK(maxAbsDiff(N.transpose() * N, Mat3::Identity()) <= 1e-12);
    CHECK(std::abs(N.determinant() - 1.0) <= 1e-12);
    const double best = (N - M).norm();
    for (int k = 0; k < 20; ++k) {
      CHECK(best <= (randomRotation(rng) - M).norm() + 1e-12);
      CHECK(best <= (N * expSO3(1e-3 * randomUnitVector(rng)) - M).norm() + 1e-12);
    }
  }
  // A reflection maps to a proper rotation.
  const Mat3 F = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
  CHECK(std::abs(nearestRotation(F).determinant() - 1.0) <= 1e-12);
}

TEST_CASE("isRigid accepts rigid transforms and rejects others", "[geometry][transform]") {
  std::mt19937 rng(42);
  for (int i = 0; i < 100; ++i) {
    const Mat3 R = randomRotation(rng);
    const Vec3 t(100.0 * i, -3.0, 2500.0);
    const Mat4 M = makeTransform(R, t).matrix();
    CHECK(isRigid(M));

    Mat4 scaled = M;
    scaled.topLeftCorner<3, 3>() = 0.85 * R;  // the paper's non-rigid matrices (columns of length 0.85)
    CHECK_FALSE(isRigid(scaled));

    Mat4 reflected = M;
    reflected.col(2).head<3>() *= -1.0;  // orthonormal, det -1
    CHECK_FALSE(isRigid(reflected));

    Mat4 sheared = M;
    sheared(0, 1) += 1e-4;
    CHECK_FALSE(isRigid(sheared));
    CHECK(isRigid(sheared, 1e-3));

    Mat4 bad_row = M;
    bad_row(3, 0) = 0.5;
    CHECK_FALSE(isRigid(bad_row));
    Mat4 bad_scale = M;
    bad_scale(3, 3) = 2.0;
    CHECK_FALSE(isRigid(bad_scale));
  }
  Mat4 nan = Mat4::Identity();
  nan(1, 1) = std::nan("");
  CHECK_FALSE(isRigid(nan));
  CHECK(isRigid(Mat4::Identity()));
  CHECK(isRigid(Mat4::Identity(), 0.0));
}

TEST_CASE("deg2rad and rad2deg", "[geometry][transform]") {
  static_assert(deg2rad(180.0) == kPi);
  static_assert(rad2deg(kPi) == 180.0);
  CHECK(deg2rad(90.0) == Approx(std::acos(0.0)).epsilon(1e-15));
  CHECK(rad2deg(deg2rad(37.25)) == Approx(37.25).epsilon(1e-15));
}

TEST_CASE("wrapDeg180 wraps into the half-open range from -180 to 180", "[geometry][transform]") {
  CHECK(wrapDeg180(0.0) == 0.0);
  CHECK(wrapDeg180(180.0) == 180.0);
  CHECK(wrapDeg180(-180.0) == 180.0);
  CHECK(wrapDeg180(540.0) == 180.0);
  CHECK(wrapDeg180(-540.0) == 180.0);
  CHECK(wrapDeg180(360.0) == 0.0);
  CHECK(wrapDeg180(-360.0) == 0.0);
  CHECK(wrapDeg180(190.0) == -170.0);
  CHECK(wrapDeg180(-190.0) == 170.0);
  CHECK(wrapDeg180(179.5) == 179.5);
  CHECK(wrapDeg180(-179.5) == -179.5);
  CHECK(wrapDeg180(720.5) == 0.5);
  CHECK(wrapDeg180(-359.0) == 1.0);
  CHECK_FALSE(std::signbit(wrapDeg180(-0.0)));
  CHECK_FALSE(std::signbit(wrapDeg180(-720.0)));

  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1e4, 1e4);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng);
    const double w = wrapDeg180(x);
    CHECK(w > -180.0);
    CHECK(w <= 180.0);
    const double turns = (x - w) / 360.0;
    CHECK(std::abs(turns - std::round(turns)) <= 1e-9);
    CHECK(wrapDeg180(w) == w);  // idempotent
  }
}
