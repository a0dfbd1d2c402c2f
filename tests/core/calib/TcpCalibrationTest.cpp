#include <catch2/catch.hpp>

#include <random>

#include "calib/TcpCalibration.h"

using namespace wirecal;
using namespace wirecal::calib;

namespace {
// Poses touching w with tool offset u from random orientations within max_deg of a base orientation.
std::vector<FlangePose> makePoses(const Vec3& u, const Vec3& w, int n, double max_deg, double noise_mm,
                                  unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1, 1);
  std::normal_distribution<double> g;
  const Mat3 base = Eigen::AngleAxisd(geometry::kPi, Vec3::UnitY()).toRotationMatrix();  // tool pointing down
  std::vector<FlangePose> out;
  for (int j = 0; j < n; ++j) {
    const Vec3 axis = Vec3(uni(rng), uni(rng), uni(rng)).normalized();
    FlangePose p;
    p.pose = j + 1;
    p.R = Eigen::AngleAxisd(geometry::deg2rad(max_deg) * std::abs(uni(rng)), axis).toRotationMatrix() * base;
    p.f_mm = w - p.R * u + noise_mm * Vec3(g(rng), g(rng), g(rng));
    out.push_back(p);
  }
  return out;
}
}  // namespace

TEST_CASE("TCP: exact poses give the exact offset and point", "[tcp]") {
  const Vec3 u(12.5, -3.0, 185.0), w(900, -150, 320);
  const auto r = calibrateTcp(makePoses(u, w, 6, 40, 0.0, 1));
  REQUIRE(r.ok);
  CHECK((r.tool_offset_mm - u).norm() < 1e-9);
  CHECK((r.fixed_point_mm - w).norm() < 1e-9);
  CHECK(r.rms_mm < 1e-9);
  CHECK(r.residuals_mm.size() == 6);
  CHECK(r.warnings.empty());
}

TEST_CASE("TCP: with noise the offset error matches the reported amplification", "[tcp]") {
  // 0.05 mm per coordinate on 8 poses: the offset error over 200 trials has RMS about
  // amplification * 0.05 mm. Checked within 30 % (200 trials: the RMS is known to about 5 %).
  const Vec3 u(0, 0, 150), w(1000, 0, 200);
  double ss = 0, amp = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const auto r = calibrateTcp(makePoses(u, w, 8, 45, 0.05, 100 + static_cast<unsigned>(t)));
    REQUIRE(r.ok);
    ss += (r.tool_offset_mm - u).squaredNorm();
    amp += r.amplification;
  }
  const double rms = std::sqrt(ss / trials);
  CHECK(rms == Approx(amp / trials * 0.05).epsilon(0.3));
  CHECK(rms < 0.2);
}

TEST_CASE("TCP: similar orientations are warned about, identical ones refused", "[tcp]") {
  const Vec3 u(0, 0, 150), w(1000, 0, 200);
  const auto similar = calibrateTcp(makePoses(u, w, 6, 5, 0.0, 3));
  REQUIRE(similar.ok);
  REQUIRE_FALSE(similar.warnings.empty());
  CHECK_THAT(similar.warnings[0], Catch::Contains("too similar"));
  auto same = makePoses(u, w, 5, 0, 0.0, 4);
  const auto r = calibrateTcp(same);
  CHECK_FALSE(r.ok);
  CHECK_THAT(r.error, Catch::Contains("undetermined"));
  CHECK_FALSE(calibrateTcp(makePoses(u, w, 3, 40, 0, 5)).ok);
}

TEST_CASE("TCP: a bad touch stands out in its residual", "[tcp]") {
  const Vec3 u(0, 0, 150), w(1000, 0, 200);
  auto poses = makePoses(u, w, 8, 45, 0.02, 6);
  poses[4].f_mm += Vec3(3, 0, 0);
  const auto r = calibrateTcp(poses);
  REQUIRE(r.ok);
  const auto worst = std::max_element(r.residuals_mm.begin(), r.residuals_mm.end()) - r.residuals_mm.begin();
  CHECK(worst == 4);
  bool named = false;
  for (const auto& w2 : r.warnings)
    named |= w2.find("pose 5") != std::string::npos;
  CHECK(named);
}

TEST_CASE("TCP: poses that touch no common point are called out", "[tcp]") {
  auto poses = makePoses(Vec3(0, 0, 150), Vec3(1000, 0, 200), 6, 45, 0.0, 8);
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0, 15);
  for (auto& p : poses)
    p.f_mm += Vec3(g(rng), g(rng), g(rng));
  const auto r = calibrateTcp(poses);
  REQUIRE(r.ok);
  CHECK(r.rms_mm > 1.0);
  bool said = false;
  for (const auto& w : r.warnings)
    said |= w.find("do not touch one common point") != std::string::npos;
  CHECK(said);
}
