#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/Conventions.h"
#include "geometry/Transform.h"
#include "support/RandomGeometry.h"

using namespace wirecal::geometry;
using wirecal::testing::maxAbsDiff;
using wirecal::testing::randomRotation;
using wirecal::testing::randomUnitVector;

namespace {

// Independent elementary rotations, built with Eigen::AngleAxisd (angles in degrees).
Mat3 Rx(double deg) {
  return Eigen::AngleAxisd(deg2rad(deg), Vec3::UnitX()).toRotationMatrix();
}
Mat3 Ry(double deg) {
  return Eigen::AngleAxisd(deg2rad(deg), Vec3::UnitY()).toRotationMatrix();
}
Mat3 Rz(double deg) {
  return Eigen::AngleAxisd(deg2rad(deg), Vec3::UnitZ()).toRotationMatrix();
}

// One Euler convention: encoder, decoder and an independent reference built from AngleAxisd.
struct EulerConvention {
  std::string name;
  std::function<Mat3(const EulerDeg&)> encode;
  std::function<EulerDeg(const Mat3&)> decode;
  std::function<Mat3(const EulerDeg&)> reference;
  // Which field is set to 0 at gimbal lock (0 = a, 2 = c).
  int locked_field;
};

std::vector<EulerConvention> eulerConventions() {
  return {
      {"kuka", rotationFromKukaAbc, kukaAbcFromRotation,
       [](const EulerDeg& e) -> Mat3 { return Rz(e.a) * Ry(e.b) * Rx(e.c); }, 2},
      {"fanuc", rotationFromFanucWpr, fanucWprFromRotation,
       [](const EulerDeg& e) -> Mat3 { return Rz(e.c) * Ry(e.b) * Rx(e.a); }, 0},
      {"yaskawa", rotationFromYaskawa, yaskawaFromRotation,
       [](const EulerDeg& e) -> Mat3 { return Rz(e.c) * Ry(e.b) * Rx(e.a); }, 0},
      {"staubli", rotationFromStaubli, staubliFromRotation,
       [](const EulerDeg& e) -> Mat3 { return Rx(e.a) * Ry(e.b) * Rz(e.c); }, 2},
  };
}

double lockedValue(const EulerDeg& e, int field) {
  return field == 0 ? e.a : e.c;
}

void checkPrincipalRanges(const EulerDeg& e) {
  CHECK(e.a > -180.0);
  CHECK(e.a <= 180.0);
  CHECK(e.b >= -90.0);
  CHECK(e.b <= 90.0);
  CHECK(e.c > -180.0);
  CHECK(e.c <= 180.0);
}

// Quaternion [w x y z] rotated into the canonical sign (w >= 0, else first non-zero > 0).
std::array<double, 4> canonical(const Eigen::Quaterniond& q) {
  std::array<double, 4> a{q.w(), q.x(), q.y(), q.z()};
  for (double e : a) {
    if (e != 0.0) {
      if (e < 0.0) {
        for (double& f : a)
          f = -f;
      }
      break;
    }
  }
  return a;
}

// The interchange.md reference test vector.
const std::array<std::array<double, 3>, 3> kRefRows = {
    {{0.852869, -0.484991, 0.193389}, {0.492404, 0.870297, 0.011015}, {-0.173648, 0.085832, 0.981060}}};
const std::array<double, 4> kRefQuat = {0.96231829, 0.01943667, 0.09535242, 0.25391662};
const Vec3 kRefUr(0.039369, 0.193137, 0.514310);

}  // namespace

TEST_CASE("interchange reference vector: KUKA A 30 B 10 C 5", "[geometry][conventions][reference]") {
  const Mat3 R = rotationFromKukaAbc({30.0, 10.0, 5.0});
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      INFO("row " << i << " col " << j);
      CHECK(std::abs(R(i, j) - kRefRows[i][j]) <= 1e-6);
    }
  }
  CHECK(maxAbsDiff(R, Rz(30.0) * Ry(10.0) * Rx(5.0)) <= 1e-15);

  const EulerDeg abc = kukaAbcFromRotation(R);
  CHECK(std::abs(abc.a - 30.0) <= 1e-9);
  CHECK(std::abs(abc.b - 10.0) <= 1e-9);
  CHECK(std::abs(abc.c - 5.0) <= 1e-9);
  CHECK_FALSE(abc.gimbal_lock);
}

TEST_CASE("interchange reference vector: ABB quaternion", "[geometry][conventions][reference]") {
  const Mat3 R = rotationFromKukaAbc({30.0, 10.0, 5.0});
  const std::array<double, 4> q = abbQuaternionFromRotation(R);
  for (int k = 0; k < 4; ++k) {
    INFO("q" << (k + 1));
    CHECK(std::abs(q[k] - kRefQuat[k]) <= 1e-8);
  }
  CHECK(maxAbsDiff(rotationFromAbbQuaternion(kRefQuat), R) <= 1e-7);
  // Independently: the quaternion of the AngleAxisd product.
  const Eigen::Quaterniond e(Rz(30.0) * Ry(10.0) * Rx(5.0));
  const std::array<double, 4> ec = canonical(e);
  for (int k = 0; k < 4; ++k)
    CHECK(std::abs(q[k] - ec[k]) <= 1e-12);
}

TEST_CASE("interchange reference vector: FANUC W 5 P 10 R 30", "[geometry][conventions][reference]") {
  const Mat3 R = rotationFromKukaAbc({30.0, 10.0, 5.0});
  const EulerDeg wpr = fanucWprFromRotation(R);
  CHECK(std::abs(wpr.a - 5.0) <= 1e-9);   // W
  CHECK(std::abs(wpr.b - 10.0) <= 1e-9);  // P
  CHECK(std::abs(wpr.c - 30.0) <= 1e-9);  // R
  CHECK(maxAbsDiff(rotationFromFanucWpr({5.0, 10.0, 30.0}), R) <= 1e-15);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j)
      CHECK(std::abs(rotationFromFanucWpr({5.0, 10.0, 30.0})(i, j) - kRefRows[i][j]) <= 1e-6);
  }
}

TEST_CASE("interchange reference vector: UR rotation vector", "[geometry][conventions][reference]") {
  const Mat3 R = rotationFromKukaAbc({30.0, 10.0, 5.0});
  const Vec3 rv = urRotationVectorFromRotation(R);
  for (int k = 0; k < 3; ++k)
    CHECK(std::abs(rv(k) - kRefUr(k)) <= 1e-6);
  // Independent: Eigen's axis-angle of the same matrix.
  const Eigen::AngleAxisd aa(Rz(30.0) * Ry(10.0) * Rx(5.0));
  CHECK((rv - aa.angle() * aa.axis()).norm() <= 1e-12);
  CHECK(maxAbsDiff(rotationFromUrRotationVector(kRefUr), R) <= 1e-6);
}

TEST_CASE("Euler encoders match independent AngleAxisd products", "[geometry][conventions][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> outer(-180.0, 180.0);
  std::uniform_real_distribution<double> middle(-90.0, 90.0);
  for (const EulerConvention& conv : eulerConventions()) {
    for (int i = 0; i < 500; ++i) {
      const EulerDeg e{outer(rng), middle(rng), outer(rng)};
      INFO(conv.name << " " << e.a << " " << e.b << " " << e.c);
      CHECK(maxAbsDiff(conv.encode(e), conv.reference(e)) <= 1e-12);
    }
  }
}

TEST_CASE("Staubli is Rx Ry Rz, intrinsic X Y' Z'", "[geometry][conventions]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  for (int i = 0; i < 500; ++i) {
    const double a = angle(rng);
    const double b = angle(rng);
    const double c = angle(rng);
    const Mat3 R = rotationFromStaubli({a, b, c});
    const Mat3 fixed = Eigen::AngleAxisd(deg2rad(a), Vec3::UnitX()).toRotationMatrix() *
                       Eigen::AngleAxisd(deg2rad(b), Vec3::UnitY()).toRotationMatrix() *
                       Eigen::AngleAxisd(deg2rad(c), Vec3::UnitZ()).toRotationMatrix();
    CHECK(maxAbsDiff(R, fixed) <= 1e-12);
    // Intrinsic reading: rotate about X, then about the new Y', then about the new Z''.
    const Mat3 R1 = Eigen::AngleAxisd(deg2rad(a), Vec3::UnitX()).toRotationMatrix();
    const Mat3 R2 = Eigen::AngleAxisd(deg2rad(b), R1.col(1)).toRotationMatrix() * R1;
    const Mat3 R3 = Eigen::AngleAxisd(deg2rad(c), R2.col(2)).toRotationMatrix() * R2;
    CHECK(maxAbsDiff(R, R3) <= 1e-12);
  }
  // Not the same as the ZYX conventions for generic angles.
  CHECK(maxAbsDiff(rotationFromStaubli({30.0, 10.0, 5.0}), rotationFromYaskawa({30.0, 10.0, 5.0})) > 1e-2);
}

TEST_CASE("Euler conventions: angles -> matrix -> angles -> matrix", "[geometry][conventions][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> any(-720.0, 720.0);
  for (const EulerConvention& conv : eulerConventions()) {
    for (int i = 0; i < 500; ++i) {
      // Any input angles, including out-of-range ones; the decoder returns the principal solution.
      const EulerDeg e{any(rng), any(rng), any(rng)};
      INFO(conv.name << " " << e.a << " " << e.b << " " << e.c);
      const Mat3 R = conv.encode(e);
      const EulerDeg d = conv.decode(R);
      checkPrincipalRanges(d);
      CHECK(maxAbsDiff(conv.encode(d), R) <= 1e-9);
      CHECK(maxAbsDiff(conv.reference(d), conv.reference(e)) <= 1e-9);
      // Idempotent on its own output.
      const EulerDeg d2 = conv.decode(conv.encode(d));
      CHECK(std::abs(wrapDeg180(d2.a - d.a)) <= 1e-7);
      CHECK(std::abs(d2.b - d.b) <= 1e-7);
      CHECK(std::abs(wrapDeg180(d2.c - d.c)) <= 1e-7);
    }
  }
}

TEST_CASE("Euler conventions: matrix -> angles -> matrix on random rotations",
          "[geometry][conventions][property]") {
  std::mt19937 rng(42);
  for (const EulerConvention& conv : eulerConventions()) {
    for (int i = 0; i < 500; ++i) {
      const Mat3 R = randomRotation(rng);
      const EulerDeg d = conv.decode(R);
      INFO(conv.name << " " << d.a << " " << d.b << " " << d.c);
      checkPrincipalRanges(d);
      CHECK(maxAbsDiff(conv.reference(d), R) <= 1e-9);
      CHECK(maxAbsDiff(conv.encode(d), R) <= 1e-9);
    }
  }
}

TEST_CASE("Euler decoders recover in-range angles exactly", "[geometry][conventions][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> outer(-179.9, 179.9);
  std::uniform_real_distribution<double> middle(-89.9, 89.9);
  for (const EulerConvention& conv : eulerConventions()) {
    for (int i = 0; i < 500; ++i) {
      const EulerDeg e{outer(rng), middle(rng), outer(rng)};
      const EulerDeg d = conv.decode(conv.reference(e));
      INFO(conv.name << " " << e.a << " " << e.b << " " << e.c);
      CHECK(std::abs(d.a - e.a) <= 1e-7);
      CHECK(std::abs(d.b - e.b) <= 1e-7);
      CHECK(std::abs(d.c - e.c) <= 1e-7);
      CHECK_FALSE(d.gimbal_lock);
    }
  }
}

TEST_CASE("Euler decoders return 180, not -180, for outer half turns", "[geometry][conventions]") {
  // Exact half turns, with negative zeros off the diagonal (atan2(-0, -1) = -pi must become 180).
  auto exact = [](double d0, double d1, double d2) {
    Mat3 M = Mat3::Constant(-0.0);
    M.diagonal() << d0, d1, d2;
    return M;
  };
  const Mat3 x180 = exact(1.0, -1.0, -1.0);
  const Mat3 y180 = exact(-1.0, 1.0, -1.0);
  const Mat3 z180 = exact(-1.0, -1.0, 1.0);
  CHECK(maxAbsDiff(x180, Rx(180.0)) <= 1e-15);
  CHECK(maxAbsDiff(z180, Rz(180.0)) <= 1e-15);

  auto same = [](const EulerDeg& d, double a, double b, double c) {
    INFO(d.a << " " << d.b << " " << d.c);
    CHECK(d.a == a);
    CHECK(d.b == b);
    CHECK(d.c == c);
    CHECK_FALSE(d.gimbal_lock);
  };
  same(kukaAbcFromRotation(x180), 0.0, 0.0, 180.0);
  same(kukaAbcFromRotation(z180), 180.0, 0.0, 0.0);
  same(kukaAbcFromRotation(y180), 180.0, 0.0, 180.0);  // Ry(180) = Rz(180) Rx(180)
  same(fanucWprFromRotation(x180), 180.0, 0.0, 0.0);
  same(fanucWprFromRotation(z180), 0.0, 0.0, 180.0);
  same(yaskawaFromRotation(x180), 180.0, 0.0, 0.0);
  same(staubliFromRotation(x180), 180.0, 0.0, 0.0);
  same(staubliFromRotation(z180), 0.0, 0.0, 180.0);
  same(staubliFromRotation(y180), 180.0, 0.0, 180.0);  // Ry(180) = Rx(180) Rz(180)

  // Built from floating-point angles of +-180: within the principal range, equivalent to 180.
  for (const EulerConvention& conv : eulerConventions()) {
    INFO(conv.name);
    for (double half : {180.0, -180.0}) {
      const EulerDeg da = conv.decode(conv.reference({half, 20.0, 0.0}));
      checkPrincipalRanges(da);
      CHECK(std::abs(wrapDeg180(da.a - 180.0)) <= 1e-9);
      CHECK(std::abs(da.b - 20.0) <= 1e-9);
      CHECK(std::abs(da.c) <= 1e-9);
      const EulerDeg dc = conv.decode(conv.reference({0.0, -20.0, half}));
      checkPrincipalRanges(dc);
      CHECK(std::abs(dc.a) <= 1e-9);
      CHECK(std::abs(dc.b + 20.0) <= 1e-9);
      CHECK(std::abs(wrapDeg180(dc.c - 180.0)) <= 1e-9);
    }
  }
}

TEST_CASE("Euler decoders at gimbal lock (middle angle +-90)", "[geometry][conventions]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> outer(-180.0, 180.0);
  for (const EulerConvention& conv : eulerConventions()) {
    for (double middle : {90.0, -90.0}) {
      for (int i = 0; i < 200; ++i) {
        const EulerDeg e{outer(rng), middle, outer(rng)};
        const Mat3 R = conv.reference(e);
        const EulerDeg d = conv.decode(R);
        INFO(conv.name << " " << e.a << " " << e.b << " " << e.c << " -> " << d.a << " " << d.b << " "
                       << d.c);
        CHECK(d.gimbal_lock);
        CHECK(lockedValue(d, conv.locked_field) == 0.0);
        CHECK(std::abs(d.b - middle) <= 1e-6);
        checkPrincipalRanges(d);
        CHECK(maxAbsDiff(conv.reference(d), R) <= 1e-9);
        CHECK(maxAbsDiff(conv.encode(d), R) <= 1e-9);
        CHECK((std::isfinite(d.a) && std::isfinite(d.b) && std::isfinite(d.c)));
      }
    }
  }

  // KUKA explicitly: at B = +90 only A - C is determined, at B = -90 only A + C.
  const EulerDeg p = kukaAbcFromRotation(Rz(50.0) * Ry(90.0) * Rx(20.0));
  CHECK(p.gimbal_lock);
  CHECK(p.c == 0.0);
  CHECK(std::abs(p.a - 30.0) <= 1e-9);
  const EulerDeg m = kukaAbcFromRotation(Rz(50.0) * Ry(-90.0) * Rx(20.0));
  CHECK(m.gimbal_lock);
  CHECK(m.c == 0.0);
  CHECK(std::abs(m.a - 70.0) <= 1e-9);
}

TEST_CASE("Euler decoders near gimbal lock", "[geometry][conventions]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> outer(-180.0, 180.0);
  for (const EulerConvention& conv : eulerConventions()) {
    for (double sign : {1.0, -1.0}) {
      for (int i = 0; i < 100; ++i) {
        INFO(conv.name);
        // Within the 1e-6 rad band: flagged, and the matrix is still reproduced to the band's size.
        const EulerDeg inside{outer(rng), sign * (90.0 - rad2deg(5e-7)), outer(rng)};
        const EulerDeg di = conv.decode(conv.reference(inside));
        CHECK(di.gimbal_lock);
        CHECK(lockedValue(di, conv.locked_field) == 0.0);
        CHECK(maxAbsDiff(conv.reference(di), conv.reference(inside)) <= 2e-6);

        // Outside the band: not flagged, and exact.
        const EulerDeg outside{outer(rng), sign * (90.0 - rad2deg(1e-5)), outer(rng)};
        const EulerDeg dout = conv.decode(conv.reference(outside));
        CHECK_FALSE(dout.gimbal_lock);
        CHECK(maxAbsDiff(conv.reference(dout), conv.reference(outside)) <= 1e-9);
      }
    }
  }
}

TEST_CASE("FANUC and Yaskawa are the same convention", "[geometry][conventions][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  for (int i = 0; i < 300; ++i) {
    const EulerDeg e{angle(rng), angle(rng), angle(rng)};
    CHECK(maxAbsDiff(rotationFromFanucWpr(e), rotationFromYaskawa(e)) == 0.0);
    const Mat3 R = randomRotation(rng);
    const EulerDeg f = fanucWprFromRotation(R);
    const EulerDeg y = yaskawaFromRotation(R);
    CHECK(f.a == y.a);
    CHECK(f.b == y.b);
    CHECK(f.c == y.c);
    CHECK(f.gimbal_lock == y.gimbal_lock);
    // And FANUC W P R is KUKA C B A.
    const EulerDeg k = kukaAbcFromRotation(R);
    CHECK(std::abs(k.a - f.c) <= 1e-12);
    CHECK(std::abs(k.b - f.b) <= 1e-12);
    CHECK(std::abs(k.c - f.a) <= 1e-12);
  }
}

TEST_CASE("ABB quaternion round trip and sign convention", "[geometry][conventions][property]") {
  std::mt19937 rng(42);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    const Mat3 R = randomRotation(rng);
    const std::array<double, 4> q = abbQuaternionFromRotation(R);
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    CHECK(std::abs(norm - 1.0) <= 1e-15 * 4);
    CHECK(q[0] >= 0.0);
    CHECK(maxAbsDiff(rotationFromAbbQuaternion(q), R) <= 1e-9);
    // Independent: Eigen's quaternion of R, sign-canonicalised.
    const std::array<double, 4> e = canonical(Eigen::Quaterniond(R).normalized());
    for (int k = 0; k < 4; ++k)
      CHECK(std::abs(q[k] - e[k]) <= 1e-12);
  }
  for (int i = 0; i < 200; ++i) {
    // Unnormalised and negated inputs give the same rotation as Eigen's normalised quaternion.
    const std::array<double, 4> raw{n(rng), n(rng), n(rng), n(rng)};
    const Mat3 expect = Eigen::Quaterniond(raw[0], raw[1], raw[2], raw[3]).normalized().toRotationMatrix();
    CHECK(maxAbsDiff(rotationFromAbbQuaternion(raw), expect) <= 1e-12);
    const std::array<double, 4> neg{-3.0 * raw[0], -3.0 * raw[1], -3.0 * raw[2], -3.0 * raw[3]};
    CHECK(maxAbsDiff(rotationFromAbbQuaternion(neg), expect) <= 1e-12);
  }
  CHECK_THROWS_AS(rotationFromAbbQuaternion({0.0, 0.0, 0.0, 0.0}), std::invalid_argument);
  CHECK_THROWS_AS(rotationFromAbbQuaternion({std::nan(""), 0.0, 0.0, 1.0}), std::invalid_argument);
  const std::array<double, 4> id = abbQuaternionFromRotation(Mat3::Identity());
  CHECK(id == std::array<double, 4>{1.0, 0.0, 0.0, 0.0});
}

TEST_CASE("180 degree rotations: log, quaternion and UR vector", "[geometry][conventions]") {
  std::mt19937 rng(42);
  std::vector<Vec3> axes = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ(), Vec3(1.0, 1.0, 1.0).normalized()};
  for (int i = 0; i < 100; ++i)
    axes.push_back(randomUnitVector(rng));
  for (const Vec3& axis : axes) {
    INFO("axis " << axis.transpose());
    const Mat3 R = Eigen::AngleAxisd(kPi, axis).toRotationMatrix();

    const Vec3 v = logSO3(R);
    CHECK(std::abs(v.norm() - kPi) <= 1e-12);
    CHECK(std::abs(std::abs(v.normalized().dot(axis)) - 1.0) <= 1e-12);
    CHECK(maxAbsDiff(expSO3(v), R) <= 1e-12);

    const Vec3 rv = urRotationVectorFromRotation(R);
    CHECK(std::abs(rv.norm() - kPi) <= 1e-12);
    CHECK(maxAbsDiff(rotationFromUrRotationVector(rv), R) <= 1e-12);
    CHECK(maxAbsDiff(Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix(), R) <= 1e-12);

    const std::array<double, 4> q = abbQuaternionFromRotation(R);
    CHECK(std::abs(q[0]) <= 1e-12);  // w = cos(90 deg)
    CHECK(q[0] >= 0.0);
    const Vec3 qv(q[1], q[2], q[3]);
    CHECK(std::abs(std::abs(qv.dot(axis)) - 1.0) <= 1e-12);
    CHECK(maxAbsDiff(rotationFromAbbQuaternion(q), R) <= 1e-12);
  }

  // Exact half turns about the coordinate axes: q1 == 0 and the first non-zero component is positive.
  const std::array<Mat3, 3> exact = {Mat3(Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal()),
                                     Mat3(Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal()),
                                     Mat3(Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal())};
  for (int k = 0; k < 3; ++k) {
    const std::array<double, 4> q = abbQuaternionFromRotation(exact[k]);
    std::array<double, 4> expect{0.0, 0.0, 0.0, 0.0};
    expect[k + 1] = 1.0;
    CHECK(q == expect);
    CHECK_FALSE(std::signbit(q[0]));
    CHECK(std::abs(urRotationVectorFromRotation(exact[k]).norm() - kPi) <= 1e-15);
  }
  // An exact half turn about (0, -1, 1)/sqrt(2), R = 2 a a^T - I: q = (0, 0, +s, -s).
  Mat3 Rm;
  Rm << -1.0, 0.0, 0.0,  //
      0.0, 0.0, -1.0,    //
      0.0, -1.0, 0.0;
  CHECK(maxAbsDiff(Rm, Eigen::AngleAxisd(kPi, Vec3(0.0, -1.0, 1.0).normalized()).toRotationMatrix()) <=
        1e-15);
  const std::array<double, 4> qm = abbQuaternionFromRotation(Rm);
  CHECK(qm[0] == 0.0);
  CHECK(qm[1] == 0.0);
  CHECK(qm[2] > 0.0);
  CHECK(qm[3] < 0.0);
}

TEST_CASE("UR rotation vector matches Eigen::AngleAxisd", "[geometry][conventions][property]") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int i = 0; i < 500; ++i) {
    const Vec3 axis = randomUnitVector(rng);
    const double theta = angle(rng);
    const Mat3 R = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
    CHECK(maxAbsDiff(rotationFromUrRotationVector(theta * axis), R) <= 1e-12);
    const Vec3 rv = urRotationVectorFromRotation(R);
    CHECK((rv - theta * axis).norm() <= 1e-9);
    CHECK(rv.norm() <= kPi);
  }
  CHECK(urRotationVectorFromRotation(Mat3::Identity()).norm() == 0.0);
  const Vec3 tiny(1e-10, -2e-10, 0.5e-10);
  CHECK((urRotationVectorFromRotation(rotationFromUrRotationVector(tiny)) - tiny).norm() <= 1e-20);
}

TEST_CASE("brandFromString is case-insensitive and rejects unknown names", "[geometry][conventions]") {
  CHECK(brandFromString("kuka") == Brand::Kuka);
  CHECK(brandFromString("KUKA") == Brand::Kuka);
  CHECK(brandFromString("KuKa") == Brand::Kuka);
  CHECK(brandFromString("abb") == Brand::Abb);
  CHECK(brandFromString("ABB") == Brand::Abb);
  CHECK(brandFromString("Fanuc") == Brand::Fanuc);
  CHECK(brandFromString("UR") == Brand::Ur);
  CHECK(brandFromString("ur") == Brand::Ur);
  CHECK(brandFromString("Staubli") == Brand::Staubli);
  CHECK(brandFromString("STAUBLI") == Brand::Staubli);
  CHECK(brandFromString("yaskawa") == Brand::Yaskawa);
  CHECK(brandFromString("YASKAWA") == Brand::Yaskawa);

  for (std::string_view bad :
       {"", "k", "kuk", "kukaa", "kuka ", " kuka", "motoman", "universal", "u r", "abb\n"}) {
    INFO("'" << std::string(bad) << "'");
    CHECK_FALSE(brandFromString(bad).has_value());
  }

  for (Brand b : {Brand::Kuka, Brand::Abb, Brand::Fanuc, Brand::Ur, Brand::Staubli, Brand::Yaskawa}) {
    const std::string name = brandName(b);
    CHECK_FALSE(name.empty());
    CHECK(brandFromString(name) == b);
  }
  CHECK(brandName(Brand::Kuka) == "kuka");
  CHECK(brandName(Brand::Staubli) == "staubli");
}
