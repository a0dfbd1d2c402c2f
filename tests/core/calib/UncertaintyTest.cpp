#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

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

namespace {
// Covariances with random axes and variances spread over `decades` (and the paper's two kinds: at the
// tool, nearly round; at a robot's origin, a needle along the lever arm).
std::vector<Mat3> testCovariances(double decades, int count = 60) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), d(0, decades);
  std::vector<Mat3> out = {Mat3::Identity(), Eigen::Vector3d(1.4e4, 1.78e3, 4.08).asDiagonal(),
                           Eigen::Vector3d(6.12, 1.28, 0.912).asDiagonal()};
  for (int i = 0; i < count; ++i) {
    const Mat3 Q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    const Vec3 lam(std::pow(10.0, d(rng)), std::pow(10.0, d(rng)), std::pow(10.0, d(rng)));
    out.push_back(Q * lam.asDiagonal() * Q.transpose());
  }
  return out;
}

// P(|e|^2 <= x) computed another way: Gauss-Legendre in Cartesian coordinates (z2, z3) of the two
// smaller axes, each over the part of the ellipse where the Gaussian matters, with the erf of the
// largest axis inside; the edge of the ellipse handled by z = m sin(t). Slow, and independent of the
// polar quadrature under test.
double cartesianCdf(const Mat3& cov, double x) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(cov);
  const double l1 = es.eigenvalues()(2), l2 = es.eigenvalues()(1), l3 = es.eigenvalues()(0);
  constexpr int n = 160;
  static const auto nodes = [] {
    // Legendre nodes and weights on [0, 1] by Newton on P_n.
    std::vector<std::pair<double, double>> out;
    for (int i = 1; i <= n; ++i) {
      double t = std::cos(geometry::kPi * (i - 0.25) / (n + 0.5));
      double dp = 0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1, p1 = t;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = n * (t * p1 - p0) / (t * t - 1);
        const double step = p1 / dp;
        t -= step;
        if (std::abs(step) < 1e-16) break;
      }
      out.push_back({0.5 * (t + 1), 1.0 / ((1 - t * t) * dp * dp)});
    }
    return out;
  }();
  const double g = 1.0 / std::sqrt(2 * geometry::kPi);
  // Node s in [0, 1] on [0, m]: z = m sin(pi s / 2), smooth at the ellipse's edge; beyond 10 sd,
  // where the Gaussian no longer matters, z = 10 s.
  const auto place = [](double m, double s, double& z, double& jacobian) {
    if (m > 10) {
      z = 10 * s;
      jacobian = 10;
      return;
    }
    const double t = geometry::kPi / 2 * s;
    z = m * std::sin(t);
    jacobian = geometry::kPi / 2 * m * std::cos(t);
  };
  // Both halves of each axis: 4 times the quarter.
  double total = 0;
  for (const auto& [s3, w3] : nodes) {
    double z3 = 0, j3 = 0;
    place(std::sqrt(x / l3), s3, z3, j3);
    const double rest = x - l3 * z3 * z3;
    if (rest <= 0) continue;
    double inner = 0;
    for (const auto& [s2, w2] : nodes) {
      double z2 = 0, j2 = 0;
      place(std::sqrt(rest / l2), s2, z2, j2);
      const double left = std::max(0.0, rest - l2 * z2 * z2);
      inner += w2 * j2 * g * std::exp(-0.5 * z2 * z2) * std::erf(std::sqrt(left / (2 * l1)));
    }
    total += w3 * j3 * g * std::exp(-0.5 * z3 * z3) * inner;
  }
  return 4 * total;
}
}  // namespace

TEST_CASE("The sphere probability agrees with an independent quadrature", "[uncertainty]") {
  // Axis ratios up to 1e4, r^2 from 0.05 to 6 times the trace. Measured worst errors: 1.3e-9 where
  // r^2 >= 36 times the smallest variance (Gauss-Hermite over that axis) or the axes are within a
  // factor 3, 2.1e-7 elsewhere with r^2 >= twice the largest variance (95 % radii lie there), 3.7e-4
  // for r^2 of 0.05 times the trace with axis ratios of hundreds (the polar rule's angle integrand is
  // sharp there), 5e-5 from 0.3 times on.
  int far = 0, round = 0, wide = 0;
  auto check = [&](const Mat3& cov) {
    const Vec3 lam = Eigen::SelfAdjointEigenSolver<Mat3>(cov).eigenvalues();
    const double t = cov.trace();
    for (double f : {0.05, 0.3, 1.0, 2.5, 6.0}) {
      const double x = f * t;
      const double ref = cartesianCdf(cov, x);
      const double p = probabilityInSphere(cov, std::sqrt(x));
      if (x >= 36 * lam(0) || lam(2) <= 3 * lam(0)) {
        CHECK(p == Approx(ref).margin(5e-9));
        ++(x >= 36 * lam(0) ? far : round);
      } else if (x >= 2 * lam(2)) {
        CHECK(p == Approx(ref).margin(1e-6));
        ++wide;
      } else {
        CHECK(p == Approx(ref).margin(f >= 0.3 ? 5e-5 : 1e-3));
      }
    }
  };
  for (const Mat3& cov : testCovariances(4.0, 25))
    check(cov);
  for (const Mat3& cov : testCovariances(1.5, 25))
    check(cov);
  for (const Mat3& cov : testCovariances(0.5, 10))
    check(cov);
  // Every regime was exercised.
  CHECK(far > 20);
  CHECK(round > 10);
  CHECK(wide > 5);
}

TEST_CASE("The density of the squared radius is the derivative of its distribution", "[uncertainty]") {
  // Where the quadrature is accurate (axes within a factor 3), against central differences.
  for (const Mat3& cov : testCovariances(0.5)) {
    const Vec3 lam = Eigen::SelfAdjointEigenSolver<Mat3>(cov).eigenvalues();
    if (lam(2) > 3 * lam(0)) continue;
    const double t = cov.trace();
    for (double x : {0.05 * t, 0.3 * t, t, 2.5 * t, 6 * t}) {
      double c = 0, pdf = 0, c_hi = 0, c_lo = 0, unused = 0;
      detail::squaredRadiusDistribution(cov, x, c, pdf);
      const double h = 1e-3 * x;
      detail::squaredRadiusDistribution(cov, x + h, c_hi, unused);
      detail::squaredRadiusDistribution(cov, x - h, c_lo, unused);
      const double numeric = (c_hi - c_lo) / (2 * h);
      // The central difference is off by its truncation, (h / x)^2 relative (1e-6), and by the cdf's
      // quadrature error (about 1e-9 absolute here) over 2h: 1e-6 / x absolute.
      CHECK(pdf == Approx(numeric).epsilon(1e-5).margin(2e-6 / x));
      CHECK(c == Approx(probabilityInSphere(cov, std::sqrt(x))).margin(1e-15));
    }
  }
}

TEST_CASE("The density of the squared radius of an isotropic error is the chi-square density",
          "[uncertainty]") {
  // |e|^2 / s2 ~ chi-square(3): density sqrt(y) exp(-y / 2) / sqrt(2 pi), y = x / s2.
  for (double s2 : {1e-4, 1.0, 250.0})
    for (double y : {0.1, 1.0, 3.0, 7.8, 15.0}) {
      double c = 0, pdf = 0;
      detail::squaredRadiusDistribution(s2 * Mat3::Identity(), y * s2, c, pdf);
      const double exact = std::sqrt(y) * std::exp(-y / 2) / std::sqrt(2 * geometry::kPi) / s2;
      CHECK(pdf == Approx(exact).epsilon(1e-8));
    }
}

TEST_CASE("The sphere radius hits its probability on round, needle-like and flat covariances",
          "[uncertainty]") {
  for (const Mat3& cov : testCovariances(8.0))
    for (double p : {0.5, 0.6827, 0.95, 0.99}) {
      const double r = sphereRadius(cov, p);
      REQUIRE(std::isfinite(r));
      // The root search stops at |cdf - p| < 1e-10 or a bracket of 1e-9 relative width.
      CHECK(probabilityInSphere(cov, r) == Approx(p).margin(1e-8));
      CHECK(r * r <= 1.0001 * cov.trace() / (1 - p));  // Markov's inequality
    }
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
