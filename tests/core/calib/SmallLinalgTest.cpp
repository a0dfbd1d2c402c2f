#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "calib/SmallLinalg.h"
#include "calib/Statistics.h"

using namespace wirecal;
using geometry::Mat3;
using geometry::Vec3;

namespace {
bool sameBits(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}
}  // namespace

// The point fit's step solve must be the pivoted LDLT, to the last bit: planar layouts depend on it.
TEST_CASE("The 3x3 LDLT solve is bit-identical to Eigen's LDLT", "[linalg]") {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  int differ = 0;
  for (int t = 0; t < 20000; ++t) {
    Mat3 A = Mat3::Zero();
    const int kind = t % 6;
    const int terms = kind == 0 ? 1 : kind == 1 ? 2 : 3 + t % 10;
    for (int k = 0; k < terms; ++k) {
      Vec3 u(g(rng), g(rng), kind == 2 ? 1e-7 * g(rng) : g(rng));  // kind 2: nearly planar
      if (kind == 3) u.z() = 0;                                    // exactly planar
      A += u.normalized() * u.normalized().transpose();
    }
    if (kind == 4) A = -A;
    const double lambda = std::pow(10.0, -12.0 + 12.0 * static_cast<double>(rng() % 1000) / 1000.0);
    A.diagonal() += lambda * (A.diagonal().array() + 1e-9).matrix();
    if (kind == 5 && t % 12 == 5) A.setZero();
    const Vec3 b(g(rng), g(rng), g(rng));
    if (!sameBits(calib::ldltSolve3(A, b), Vec3(A.ldlt().solve(b)))) ++differ;
  }
  CHECK(differ == 0);
}

TEST_CASE("The 3x3 Cholesky solve agrees with Eigen's and refuses matrices that are not positive definite",
          "[linalg]") {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  int solved = 0, refused_spd = 0, accepted_indefinite = 0;
  double worst = 0;
  for (int t = 0; t < 20000; ++t) {
    Mat3 M;
    for (int i = 0; i < 9; ++i)
      M(i / 3, i % 3) = g(rng);
    const Vec3 b(g(rng), g(rng), g(rng));
    Vec3 x = Vec3::Constant(42);
    if (t % 2 == 0) {
      const Mat3 A = M * M.transpose() + 1e-3 * Mat3::Identity();  // positive definite
      if (!calib::choleskySolve3(A, b, x)) {
        ++refused_spd;
        continue;
      }
      ++solved;
      const Vec3 ref = A.llt().solve(b);
      worst = std::max(worst, (x - ref).norm() / std::max(1.0, ref.norm()) / (A.norm() * A.inverse().norm()));
    } else {
      Mat3 A = M + M.transpose();
      A.diagonal() -= Vec3::Constant(std::abs(A.eigenvalues().real().maxCoeff()) + 0.1);  // negative definite
      if (t % 4 == 1) A(2, 2) = 1.0;                                                      // or indefinite
      if (calib::choleskySolve3(A, b, x)) ++accepted_indefinite;
      CHECK(x == Vec3::Constant(42));  // untouched when refused
    }
  }
  CHECK(refused_spd == 0);
  CHECK(solved == 10000);
  CHECK(accepted_indefinite == 0);
  CHECK(worst < 1e-14);  // relative error per unit of condition number: rounding only
}

TEST_CASE(
    "The small Cholesky agrees with Eigen's LLT, inverts, gives the pivots, and refuses matrices that are "
    "not positive definite",
    "[linalg]") {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g(0, 1);
  double worst_solve = 0, worst_inverse = 0, worst_pivot = 0;
  int refused_spd = 0, accepted_indefinite = 0;
  for (int t = 0; t < 600; ++t) {
    const int n = 1 + t % 30;
    const Eigen::MatrixXd M = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return g(rng); });
    calib::SmallCholesky chol;
    if (t % 3 != 2) {
      const Eigen::MatrixXd A = M * M.transpose() + 1e-3 * Eigen::MatrixXd::Identity(n, n);
      if (!chol.compute(A)) {
        ++refused_spd;
        continue;
      }
      Eigen::VectorXd x;
      chol.solve(b, x);
      const Eigen::VectorXd ref = A.llt().solve(b);
      const double cond = A.norm() * A.inverse().norm();
      worst_solve = std::max(worst_solve, (x - ref).norm() / std::max(1.0, ref.norm()) / cond);
      const Eigen::MatrixXd inv = chol.inverse();
      worst_inverse = std::max(worst_inverse, (A * inv - Eigen::MatrixXd::Identity(n, n)).norm() / cond);
      CHECK(inv == inv.transpose());
      // A trailing block alone: the full inverse's, to the last bit.
      const int from = t % n;
      CHECK(chol.inverse(from) == inv.bottomRightCorner(n - from, n - from));
      // The pivots are D of A = L D L^T: each the ratio of consecutive leading principal minors.
      const Eigen::VectorXd D = chol.pivots();
      double minor = 1;
      for (int j = 0; j < n; ++j) {
        const double next = A.topLeftCorner(j + 1, j + 1).determinant();
        worst_pivot = std::max(worst_pivot, std::abs(D(j) - next / minor) / std::abs(next / minor) / cond);
        minor = next;
      }
    } else {
      Eigen::MatrixXd A = M + M.transpose();
      A(n / 2, n / 2) = -std::abs(A(n / 2, n / 2)) - 1.0;  // a negative diagonal entry: indefinite
      if (chol.compute(A)) ++accepted_indefinite;
      CHECK_FALSE(chol.ok());
    }
  }
  CHECK(refused_spd == 0);
  CHECK(accepted_indefinite == 0);
  // Relative error per unit of condition number: rounding only.
  CHECK(worst_solve < 1e-13);
  CHECK(worst_inverse < 1e-13);
  CHECK(worst_pivot < 1e-12);
  calib::SmallCholesky nan;
  Eigen::MatrixXd A = Eigen::MatrixXd::Identity(3, 3);
  A(1, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(nan.compute(A));
}

TEST_CASE("The in-place median is the middle of the sorted values, by insertion and by selection",
          "[stats]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  // Sizes on both sides of the switch from insertion sort to selection (16), with ties.
  for (int n = 1; n < 40; ++n)
    for (int ties = 0; ties < 2; ++ties) {
      std::vector<double> v(static_cast<size_t>(n));
      for (auto& x : v)
        x = ties ? std::round(u(rng)) : u(rng);
      std::vector<double> sorted = v;
      std::sort(sorted.begin(), sorted.end());
      const size_t m = sorted.size() / 2;
      const double expected = n % 2 == 1 ? sorted[m] : 0.5 * (sorted[m - 1] + sorted[m]);
      CHECK(calib::stats::medianInPlace(v.data(), v.size()) == expected);
      CHECK(calib::stats::median(v) == expected);
    }
}

// The least-median search skips the selection when the count says the median cannot be below the best.
TEST_CASE("The median pre-check never rejects a median below the bound", "[stats]") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int wrong = 0, skipped = 0, early = 0;
  for (int t = 0; t < 20000; ++t) {
    const size_t n = 1 + static_cast<size_t>(t % 15);
    std::vector<double> v(n);
    for (auto& x : v)
      x = t % 3 == 0 ? std::floor(4 * u(rng)) : u(rng);  // ties too
    const double bound = t % 3 == 0 ? std::floor(5 * u(rng)) : u(rng);
    size_t asked = 0, next = 0;
    const bool may = calib::stats::medianMayBeBelow(n, [&](size_t i) {
      if (i != next++) ++wrong;  // in order, each once
      ++asked;
      return v[i] < bound;
    });
    const double med = calib::stats::median(v);
    if (med < bound && !may) ++wrong;
    if (may && asked != n) ++wrong;  // every value asked when it may be below
    if (!may) ++skipped;
    if (!may && asked < n) ++early;
  }
  CHECK(wrong == 0);
  CHECK(skipped > 1000);
  CHECK(early > 500);  // it decides before the last value when it can
}
