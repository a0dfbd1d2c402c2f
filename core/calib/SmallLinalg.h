#pragma once
// Small linear algebra for the hot loops of the point fit and the joint solve, written out so that it
// needs no generic machinery. ldltSolve3 does the same operations in the same order as Eigen's LDLT,
// so that its results are identical to the last bit; choleskySolve3 and the Cholesky of a few tens of
// unknowns (SmallCholesky) agree with Eigen's LLT to rounding (tests/core/calib/SmallLinalgTest.cpp
// compares them).

#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>

#include "geometry/Transform.h"

namespace wirecal::calib {

// The six distinct entries of a sum of s d d^T.
struct SymSum3 {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  void add(double s, double dx, double dy, double dz) {
    xx += s * dx * dx;
    xy += s * dx * dy;
    xz += s * dx * dz;
    yy += s * dy * dy;
    yz += s * dy * dz;
    zz += s * dz * dz;
  }
  geometry::Mat3 matrix() const {
    geometry::Mat3 m;
    m << xx, xy, xz, xy, yy, yz, xz, yz, zz;
    return m;
  }
};

// x = A^-1 b by the pivoted LDL^T factorisation of the symmetric A (its lower triangle is read):
// exactly what Eigen::LDLT<Mat3>(A).solve(b) computes (diagonal pivoting on the largest remaining
// diagonal entry, pseudo-inverse of D below the smallest normal number), which keeps the step well
// defined when the teach layout is (nearly) planar.
inline geometry::Vec3 ldltSolve3(const geometry::Mat3& A, const geometry::Vec3& b) {
  double m[3][3];
  for (int j = 0; j < 3; ++j)
    for (int i = j; i < 3; ++i)
      m[i][j] = A(i, j);
  int tr[3] = {0, 1, 2};
  for (int k = 0; k < 3; ++k) {
    // Largest remaining diagonal entry (the first one on ties).
    int big = k;
    double big_abs = std::abs(m[k][k]);
    for (int i = k + 1; i < 3; ++i)
      if (std::abs(m[i][i]) > big_abs) {
        big_abs = std::abs(m[i][i]);
        big = i;
      }
    tr[k] = big;
    if (big != k) {
      for (int j = 0; j < k; ++j)
        std::swap(m[k][j], m[big][j]);
      for (int i = big + 1; i < 3; ++i)
        std::swap(m[i][k], m[i][big]);
      std::swap(m[k][k], m[big][big]);
      for (int i = k + 1; i < big; ++i) {
        const double t = m[i][k];
        m[i][k] = m[big][i];
        m[big][i] = t;
      }
    }
    if (k == 1) {
      const double t0 = m[0][0] * m[1][0];
      m[1][1] -= m[1][0] * t0;
      m[2][1] -= m[2][0] * t0;
    } else if (k == 2) {
      const double t0 = m[0][0] * m[2][0];
      const double t1 = m[1][1] * m[2][1];
      m[2][2] -= m[2][0] * t0 + m[2][1] * t1;
    }
    const double akk = m[k][k];
    const bool valid = std::abs(akk) > 0.0;
    if (k == 0 && !valid) {  // zero diagonal: nothing to factor
      tr[0] = 0;
      tr[1] = 1;
      tr[2] = 2;
      break;
    }
    if (valid)
      for (int i = k + 1; i < 3; ++i)
        m[i][k] /= akk;
  }
  double x[3] = {b(0), b(1), b(2)};
  for (int k = 0; k < 3; ++k)
    std::swap(x[k], x[tr[k]]);
  x[1] -= m[1][0] * x[0];
  x[2] -= m[2][0] * x[0] + m[2][1] * x[1];
  for (int i = 0; i < 3; ++i) {
    if (std::abs(m[i][i]) > std::numeric_limits<double>::min())
      x[i] /= m[i][i];
    else
      x[i] = 0.0;
  }
  x[1] -= m[2][1] * x[2];
  x[0] -= m[1][0] * x[1] + m[2][0] * x[2];
  for (int k = 2; k >= 0; --k)
    std::swap(x[k], x[tr[k]]);
  return geometry::Vec3(x[0], x[1], x[2]);
}

// x = A^-1 b by the Cholesky factorisation of the symmetric A (its lower triangle is read); false
// (x untouched) when A is not positive definite: a pivot is not above 1e-12 of its diagonal entry.
inline bool choleskySolve3(const geometry::Mat3& A, const geometry::Vec3& b, geometry::Vec3& x) {
  const double d0 = A(0, 0);
  if (!(d0 > 0)) return false;
  const double l00 = std::sqrt(d0);
  const double l10 = A(1, 0) / l00, l20 = A(2, 0) / l00;
  const double d1 = A(1, 1) - l10 * l10;
  if (!(d1 > 1e-12 * A(1, 1))) return false;
  const double l11 = std::sqrt(d1);
  const double l21 = (A(2, 1) - l20 * l10) / l11;
  const double d2 = A(2, 2) - l20 * l20 - l21 * l21;
  if (!(d2 > 1e-12 * A(2, 2))) return false;
  const double l22 = std::sqrt(d2);
  const double y0 = b(0) / l00;
  const double y1 = (b(1) - l10 * y0) / l11;
  const double y2 = (b(2) - l20 * y0 - l21 * y1) / l22;
  const double x2 = y2 / l22;
  const double x1 = (y1 - l21 * x2) / l11;
  const double x0 = (y0 - l10 * x1 - l20 * x2) / l00;
  x = geometry::Vec3(x0, x1, x2);
  return x.allFinite();
}

// The Cholesky factorisation A = L L^T of a symmetric matrix of a few tens of rows (its lower triangle
// is read), for the joint solve's normal equations: plain loops, which at these sizes do a fifth of
// the work of Eigen's general LLT. compute() is false when A is not positive definite (a pivot is not
// above zero, or not finite).
class SmallCholesky {
 public:
  bool compute(const Eigen::MatrixXd& A) {
    const Eigen::Index n = A.rows();
    L_.resize(n, n);
    // L is stored by rows: the sums run along two rows of it, contiguous in memory.
    for (Eigen::Index j = 0; j < n; ++j) {
      const double* Lj = L_.data() + j * n;
      double d = A(j, j);
      for (Eigen::Index k = 0; k < j; ++k)
        d -= Lj[k] * Lj[k];
      if (!(d > 0) || !std::isfinite(d)) return ok_ = false;
      d = std::sqrt(d);
      L_(j, j) = d;
      for (Eigen::Index i = j + 1; i < n; ++i) {
        const double* Li = L_.data() + i * n;
        double s = A(i, j);
        for (Eigen::Index k = 0; k < j; ++k)
          s -= Li[k] * Lj[k];
        L_(i, j) = s / d;
      }
    }
    return ok_ = true;
  }

  // x = A^-1 b (after a successful compute).
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    const Eigen::Index n = L_.rows();
    x = b;
    for (Eigen::Index i = 0; i < n; ++i) {
      double s = x(i);
      for (Eigen::Index k = 0; k < i; ++k)
        s -= L_(i, k) * x(k);
      x(i) = s / L_(i, i);
    }
    for (Eigen::Index i = n - 1; i >= 0; --i) {
      double s = x(i);
      for (Eigen::Index k = i + 1; k < n; ++k)
        s -= L_(k, i) * x(k);
      x(i) = s / L_(i, i);
    }
  }

  // A^-1 = L^-T L^-1 (after a successful compute): the inverse of L, then the product. With `from`,
  // only the block of rows and columns from..n-1: L^-1 is lower triangular, so that block is the
  // product of the same block of L^-1, which is the inverse of the same block of L (the same values,
  // to the last bit, as the block of the full inverse).
  Eigen::MatrixXd inverse(Eigen::Index from = 0) const {
    const Eigen::Index n = L_.rows(), m = n - from;
    Eigen::MatrixXd Li = Eigen::MatrixXd::Zero(m, m);  // lower triangular: (L^-1)(from + i, from + j)
    for (Eigen::Index j = 0; j < m; ++j) {
      Li(j, j) = 1.0 / L_(from + j, from + j);
      for (Eigen::Index i = j + 1; i < m; ++i) {
        double s = 0;
        for (Eigen::Index k = j; k < i; ++k)
          s -= L_(from + i, from + k) * Li(k, j);
        Li(i, j) = s / L_(from + i, from + i);
      }
    }
    Eigen::MatrixXd inv(m, m);
    for (Eigen::Index j = 0; j < m; ++j)
      for (Eigen::Index i = j; i < m; ++i) {
        double s = 0;
        for (Eigen::Index k = i; k < m; ++k)
          s += Li(k, i) * Li(k, j);
        inv(i, j) = inv(j, i) = s;
      }
    return inv;
  }

  bool ok() const { return ok_; }
  // The pivots L_jj^2 (after a successful compute): A's diagonal less what the earlier columns explain,
  // the entries of D in A = L' D L'^T with unit L'.
  Eigen::VectorXd pivots() const { return L_.diagonal().array().square(); }

 private:
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> L_;
  bool ok_ = false;
};

}  // namespace wirecal::calib
