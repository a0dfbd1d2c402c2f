#include <catch2/catch.hpp>

#include <random>

#include "calib/Calibration.h"
#include "calib/MonteCarlo.h"
#include "calib/Uncertainty.h"
#include "support/SyntheticCell.h"

using namespace wirecal;
using namespace wirecal::calib;

TEST_CASE("The 95 % sphere matches chi-square quantiles in the limiting cases", "[uncertainty]") {
  // Isotropic: r95^2 / sigma^2 = chi2_3(0.95) = 7.814728; one axis only: 1.959964^2.
  CHECK(sphereRadius(4.0 * Mat3::Identity(), 0.95) == Approx(2.0 * std::sqrt(7.814728)).epsilon(1e-5));
  CHECK(sphereRadius(Eigen::Vector3d(9, 0, 0).asDiagonal(), 0.95) == Approx(3.0 * 1.959964).epsilon(1e-4));
  CHECK(probabilityInSphere(Mat3::Identity(), std::sqrt(2.365974)) == Approx(0.5).epsilon(1e-5));
}

TEST_CASE("The 95 % sphere of an anisotropic covariance agrees with sampling", "[uncertainty]") {
  Mat3 L;
  L << 3, 0, 0, 1.5, 1, 0, -0.5, 0.3, 0.4;
  const Mat3 cov = L * L.transpose();
  const double r = sphereRadius(cov, 0.95);
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  int inside = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i)
    inside += (L * Vec3(g(rng), g(rng), g(rng))).norm() <= r;
  // Binomial sd at 0.95 over 200000 draws: 0.0005; 4 sigma.
  CHECK(static_cast<double>(inside) / n == Approx(0.95).margin(0.002));
}

TEST_CASE("Uncertainty at a point grows with the lever arm of the rotation", "[uncertainty]") {
  PoseCovariance c = PoseCovariance::Zero();
  c.block<3, 3>(0, 0) = Mat3::Identity();         // 1 mm per axis
  c(5, 5) = std::pow(geometry::deg2rad(0.1), 2);  // 0.1 deg about Z
  const Mat4 T = Mat4::Identity();
  const auto near = uncertaintyAt(c, T, Vec3::Zero());
  const auto far = uncertaintyAt(c, T, Vec3(3000, 0, 0));
  CHECK(near.sd_mm == Approx(std::sqrt(3.0)));
  // 3000 mm * 0.1 deg = 5.236 mm along Y on top of the translation.
  CHECK(far.sd_mm == Approx(std::sqrt(3.0 + std::pow(3000 * geometry::deg2rad(0.1), 2))).epsilon(1e-9));
  CHECK(far.rotation_sd_mm == Approx(3000 * geometry::deg2rad(0.1)));
}

TEST_CASE("Reported uncertainty is honest: Monte Carlo over synthetic cells", "[uncertainty][montecarlo]") {
  // 300 seeded paper-like cells; the true error of T_ref_robot at the tool and at the far base must
  // fall inside r95 in 95 % +- 3 % of the trials, and inside +-1 sd per axis at the Gaussian 68.3 %.
  const int trials = 300;
  int in95_tool = 0, in95_origin = 0, in1 = 0, axes = 0;
  for (int t = 0; t < trials; ++t) {
    testing::CellSpec spec;
    spec.seed = 20000 + static_cast<unsigned>(t);
    const auto cell = testing::makeCell(spec);
    CalibrationOptions o;
    o.split_half = false;
    const auto res = solveCalibration(cell.problem, o);
    REQUIRE(res.ok());
    const auto& rr = res.robots[1];
    const Vec3 tool = res.tool_centre_ref_mm;
    auto errorAt = [&](const Vec3& q_ref) {
      const Vec3 q = cell.T_ref_robot[1].inverse() * q_ref;  // the same physical point in robot 1's frame
      return Vec3((rr.T_reference_robot * q.homogeneous()).head<3>() - q_ref);
    };
    const Vec3 e_tool = errorAt(tool);
    in95_tool += e_tool.norm() <= rr.at_tool.r95_mm;
    in95_origin += errorAt(cell.T_ref_robot[1].translation()).norm() <= rr.at_origin.r95_mm;
    for (int k = 0; k < 3; ++k, ++axes)
      in1 += std::abs(e_tool[k]) <= std::sqrt(rr.at_tool.covariance_mm2(k, k));
  }
  INFO("r95 coverage at the tool " << in95_tool << "/" << trials << ", at the origin " << in95_origin << "/"
                                   << trials << ", 1-sigma " << in1 << "/" << axes);
  CHECK(static_cast<double>(in95_tool) / trials == Approx(0.95).margin(0.03));
  CHECK(static_cast<double>(in95_origin) / trials == Approx(0.95).margin(0.03));
  CHECK(static_cast<double>(in1) / axes == Approx(0.683).margin(0.04));
}

TEST_CASE("Monte Carlo spread agrees with the linearised figures and can be cancelled",
          "[uncertainty][montecarlo]") {
  testing::CellSpec spec;
  spec.seed = 77;
  const auto cell = testing::makeCell(spec);
  CalibrationOptions o;
  const auto base = solveCalibration(cell.problem, o);
  REQUIRE(base.ok());
  const auto mc = monteCarlo(cell.problem, o, base, 60, 5);
  REQUIRE(mc.ok);
  CHECK(mc.runs == 60);
  REQUIRE(mc.robots.size() == 1);
  // 60 runs estimate an RMS to about 10 %; the linearisation is good here: agree within 35 %.
  CHECK(mc.robots[0].sd_tool_mm == Approx(base.robots[1].at_tool.sd_mm).epsilon(0.35));
  CHECK(mc.robots[0].sd_origin_mm == Approx(base.robots[1].at_origin.sd_mm).epsilon(0.35));
  int calls = 0;
  const auto cut = monteCarlo(cell.problem, o, base, 50, 5, [&](int done, int total) {
    ++calls;
    CHECK(total == 50);
    return done < 3;
  });
  CHECK(cut.cancelled);
  CHECK(cut.runs == 3);
  CHECK(calls == 3);
}
