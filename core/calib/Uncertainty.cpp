#include "calib/Uncertainty.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "calib/Statistics.h"

namespace wirecal::calib {

PointUncertainty uncertaintyAt(const PoseCovariance& cov, const Mat4& T, const Vec3& q) {
  PointUncertainty u;
  const Vec3 lever = q - T.block<3, 1>(0, 3);
  Eigen::Matrix<double, 3, 6> J;
  J.block<3, 3>(0, 0) = Mat3::Identity();
  J.block<3, 3>(0, 3) = -geometry::skew(lever);
  u.covariance_mm2 = J * cov * J.transpose();
  u.sd_mm = std::sqrt(std::max(0.0, u.covariance_mm2.trace()));
  u.r95_mm = sphereRadius(u.covariance_mm2, 0.95);
  u.translation_sd_mm = std::sqrt(std::max(0.0, cov.block<3, 3>(0, 0).trace()));
  const Mat3 rot = J.block<3, 3>(0, 3) * cov.block<3, 3>(3, 3) * J.block<3, 3>(0, 3).transpose();
  u.rotation_sd_mm = std::sqrt(std::max(0.0, rot.trace()));
  u.lever_arm_mm = lever.norm();
  return u;
}

double sdIfSpread(const PoseCovariance& cov, const Mat4& T, const Vec3& tool, const Vec3& q, double k) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Identity();
  A.block<3, 3>(0, 3) = -geometry::skew(tool - Vec3(T.block<3, 1>(0, 3)));
  PoseCovariance c = A * cov * A.transpose();
  c.block<3, 3>(3, 3) /= k * k;
  c.block<3, 3>(0, 3) /= k;
  c.block<3, 3>(3, 0) /= k;
  Eigen::Matrix<double, 3, 6> J;
  J.block<3, 3>(0, 0) = Mat3::Identity();
  J.block<3, 3>(0, 3) = -geometry::skew(q - tool);
  return std::sqrt(std::max(0.0, (J * c * J.transpose()).trace()));
}

namespace {

// 16-point Gauss-Legendre nodes and weights on [0, 1].
constexpr double kNodes[16] = {
    0.0052995325041750, 0.0277124884633837, 0.0671843988060841, 0.1222977958224985,
    0.1910618777986781, 0.2709916111713863, 0.3591982246103705, 0.4524937450811813,
    0.5475062549188188, 0.6408017753896295, 0.7290083888286137, 0.8089381222013219,
    0.8777022041775016, 0.9328156011939159, 0.9722875115366163, 0.9947004674958250};
constexpr double kWeights[16] = {
    0.0135762297058770, 0.0311267619693240, 0.0475792558412464, 0.0623144856277669,
    0.0747979944082884, 0.0845782596975013, 0.0913017075224618, 0.0947253052275342,
    0.0947253052275342, 0.0913017075224618, 0.0845782596975013, 0.0747979944082884,
    0.0623144856277669, 0.0475792558412464, 0.0311267619693240, 0.0135762297058770};

// Eigenvalues of the covariance, largest first, floored away from zero.
Vec3 varianceAxes(const Mat3& cov) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(cov, Eigen::EigenvaluesOnly);
  Vec3 lam = es.eigenvalues().cwiseMax(0.0);
  const double lmax = lam.maxCoeff();
  lam = lam.cwiseMax(1e-14 * std::max(lmax, 1e-300));
  return Vec3(lam(2), lam(1), lam(0));
}

constexpr int kPhi = 8;

// The angles of the quadrature and their sines and cosines, computed once (the same expressions as
// at their use, so the values are the same).
struct Nodes {
  double cos_phi[kPhi], sin_phi[kPhi];
  double sin_tau[16], cos_tau[16];  // tau on the full quarter turn
};
const Nodes& nodes() {
  static const Nodes n = [] {
    Nodes t{};
    for (int i = 0; i < kPhi; ++i) {
      const double phi = geometry::kPi / 2 * (i + 0.5) / kPhi;
      t.cos_phi[i] = std::cos(phi);
      t.sin_phi[i] = std::sin(phi);
    }
    for (int k = 0; k < 16; ++k) {
      const double tau = geometry::kPi / 2 * kNodes[k];
      t.sin_tau[k] = std::sin(tau);
      t.cos_tau[k] = std::cos(tau);
    }
    return t;
  }();
  return n;
}

// P(l1 z1^2 + l2 z2^2 + l3 z3^2 <= x), l1 the largest: polar coordinates in (z2, z3) and
// rho = rho_max sin(tau) make the integrand smooth, erf(sqrt(x / (2 l1)) cos tau). The angle integrand
// is even and pi-periodic, so a midpoint rule on a quarter turn is exponentially accurate. On the
// full quarter turn in tau the erf factors do not depend on the angle phi: computed once.
// With `pdf`, also the density d cdf / dx: differentiating the erf factor under the integral gives
// exp(-a^2 cos^2 tau) / (sqrt(2 pi l1 x) cos tau), and the cos tau cancels against the Jacobian of
// rho, so the density is the same smooth quadrature with exp(-a^2 cos^2 tau) in place of the erf
// factor and cos tau.
double cdf(const Vec3& lam, double x, double* pdf = nullptr) {
  if (pdf) *pdf = 0.0;
  if (!(x > 0)) return 0.0;
  const Nodes& nd = nodes();
  const double a = std::sqrt(x / (2 * lam(0)));
  double erf_full[16], gauss_full[16];
  bool have_full = false;
  double total = 0, density = 0;
  for (int i = 0; i < kPhi; ++i) {
    const double c = lam(1) * nd.cos_phi[i] * nd.cos_phi[i] + lam(2) * nd.sin_phi[i] * nd.sin_phi[i];
    const double rho_max = std::sqrt(x / c);
    // Beyond rho = 12 the Gaussian factor is below 1e-31: stop there when the ellipse is wider.
    double inner = 0, inner_pdf = 0;
    double tau_max = geometry::kPi / 2;
    if (rho_max > 12.0) {
      tau_max = std::asin(12.0 / rho_max);
      for (int k = 0; k < 16; ++k) {
        const double tau = tau_max * kNodes[k];
        const double rho = rho_max * std::sin(tau);
        const double ac = a * std::cos(tau);
        const double g = kWeights[k] * std::exp(-0.5 * rho * rho) * rho;
        inner += g * std::cos(tau) * std::erf(ac);
        if (pdf) inner_pdf += g * std::exp(-ac * ac);
      }
    } else {
      if (!have_full) {
        for (int k = 0; k < 16; ++k) {
          const double ac = a * nd.cos_tau[k];
          erf_full[k] = std::erf(ac);
          if (pdf) gauss_full[k] = std::exp(-ac * ac);
        }
        have_full = true;
      }
      for (int k = 0; k < 16; ++k) {
        const double rho = rho_max * nd.sin_tau[k];
        const double g = kWeights[k] * std::exp(-0.5 * rho * rho) * rho;
        inner += g * nd.cos_tau[k] * erf_full[k];
        if (pdf) inner_pdf += g * gauss_full[k];
      }
    }
    total += inner * tau_max * rho_max;
    density += inner_pdf * tau_max * rho_max;
  }
  if (pdf) *pdf = std::max(0.0, density / (kPhi * std::sqrt(2 * geometry::kPi * lam(0) * x)));
  return std::clamp(total / kPhi, 0.0, 1.0);
}

}  // namespace

double probabilityInSphere(const Mat3& cov, double r) {
  if (!(r > 0)) return 0.0;
  if (!(cov.trace() > 0)) return 1.0;
  return cdf(varianceAxes(cov), r * r);
}

double sphereRadius(const Mat3& cov, double p) {
  if (!(cov.trace() > 0)) return 0.0;
  const Vec3 lam = varianceAxes(cov);
  // Start: a scaled chi-square with matched mean and variance (Patnaik), its quantile by
  // Wilson-Hilferty: good to a few percent unless one axis dominates. Then Newton's method on
  // cdf(x) - p with the density from the same quadrature, inside the bracket [lo, hi] that every
  // evaluation narrows; a step that leaves the bracket bisects it instead (or, with no upper bound
  // yet, doubles x). Past the mode the cdf is concave, so Newton converges from either side.
  const double s1 = lam.sum(), s2 = lam.squaredNorm();
  const double scale = s2 / s1, nu = s1 * s1 / s2;
  const double q = stats::normalQuantile(p);
  const double h = 2.0 / (9.0 * nu);
  double x = scale * nu * std::pow(std::max(1e-3, 1 - h + q * std::sqrt(h)), 3);
  double lo = 0, hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 200; ++i) {
    double density = 0;
    const double f = cdf(lam, x, &density) - p;
    if (std::abs(f) < 1e-10) return std::sqrt(x);
    (f < 0 ? lo : hi) = x;
    if (std::isfinite(hi) && hi - lo <= 1e-9 * hi) break;
    double next = density > 0 ? x - f / density : std::numeric_limits<double>::quiet_NaN();
    // Newton's error after a step is of the order of the step squared: a step below 1e-6 of x lands
    // within about 1e-12 of the root, with no need to evaluate there.
    if (next > lo && next < hi && std::abs(next - x) < 1e-6 * x) return std::sqrt(next);
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2 * x;
    if (!std::isfinite(hi)) next = std::min(next, 4 * x);  // no leap into the far tail
    x = next;
  }
  return std::sqrt(std::isfinite(hi) ? 0.5 * (lo + hi) : x);
}

namespace detail {
void squaredRadiusDistribution(const Mat3& cov, double x, double& cdf_out, double& pdf_out) {
  if (!(cov.trace() > 0)) {
    cdf_out = x >= 0 ? 1.0 : 0.0;
    pdf_out = 0.0;
    return;
  }
  cdf_out = cdf(varianceAxes(cov), x, &pdf_out);
}
}  // namespace detail

}  // namespace wirecal::calib
