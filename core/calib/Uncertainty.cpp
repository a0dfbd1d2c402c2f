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

// Gauss-Hermite folded onto z >= 0: E[g(z^2)] for z ~ N(0, 1) is about sum_j w[j] g(z2[j]), exact
// for polynomials in z^2 of degree below the number of nodes. With 10 nodes (5 folded) where the
// squared radius is at least 36 times the variance of the axis integrated, with 4 (2 folded) from
// 400 times on: measured in a replica against the 10-node rule, 1.3e-10 at 400 and less beyond.
struct Hermite {
  const double* z2;
  const double* w;
  int n;
};
constexpr double kHermite10Z2[5] = {0.23516264042355625, 2.1491240248738079, 6.1718748874350995,
                                    12.82945946732406, 23.614378979943471};
constexpr double kHermite10W[5] = {0.68928466986403814, 0.27096740596053553, 0.03822316100154062,
                                   0.0015161418686244351, 8.6213052614365975e-06};
constexpr double kHermite4Z2[2] = {0.55051025721682201, 5.4494897427831788};   // 3 -+ sqrt(6)
constexpr double kHermite4W[2] = {0.90824829046386302, 0.091751709536136997};  // (3 +- sqrt(6)) / 6
Hermite hermite(double ratio) {
  return ratio >= 400.0 ? Hermite{kHermite4Z2, kHermite4W, 2} : Hermite{kHermite10Z2, kHermite10W, 5};
}

// P(l1 z1^2 + l2 z2^2 <= y), l1 >= l2, and its density: the expectation over z2 of
// erf(sqrt((y - l2 z2^2) / (2 l1))), whose derivative is exp(-u / (2 l1)) / sqrt(2 pi l1 u) with
// u = y - l2 z2^2. From y = 36 l2 on, u stays above a third of y over the Gauss-Hermite nodes and the
// integrand is analytic there; below, z2 = m sin(tau) with m = sqrt(y / l2) on the Gauss-Legendre nodes
// (u = y cos^2 tau: the edge of the interval becomes smooth). Measured in a replica against SciPy's
// adaptive quadrature: at most 1.5e-9 at the switch, 8e-11 below 25 l2 and 7e-13 above 64 l2.
double cdf2(double l1, double l2, double y, double* pdf) {
  if (pdf) *pdf = 0.0;
  if (!(y > 0)) return 0.0;
  double total = 0, density = 0;
  if (y >= 36.0 * l2) {
    const Hermite h = hermite(y / l2);
    for (int j = 0; j < h.n; ++j) {
      const double u = y - l2 * h.z2[j];
      total += h.w[j] * std::erf(std::sqrt(u / (2 * l1)));
      if (pdf) density += h.w[j] * std::exp(-u / (2 * l1)) / std::sqrt(2 * geometry::kPi * l1 * u);
    }
  } else {
    const Nodes& nd = nodes();
    const double m2 = y / l2, a = std::sqrt(y / (2 * l1));
    for (int k = 0; k < 16; ++k) {
      const double g = kWeights[k] * std::exp(-0.5 * m2 * nd.sin_tau[k] * nd.sin_tau[k]);
      const double ac = a * nd.cos_tau[k];
      total += g * std::erf(ac) * nd.cos_tau[k];
      if (pdf) density += g * std::exp(-ac * ac);
    }
    // sqrt(2 / pi) m times the quarter turn of the tau integral.
    const double f = std::sqrt(2 / geometry::kPi) * std::sqrt(m2) * geometry::kPi / 2;
    total *= f;
    density *= f / std::sqrt(2 * geometry::kPi * l1 * y);
  }
  if (pdf) *pdf = std::max(0.0, density);
  return std::clamp(total, 0.0, 1.0);
}

// P(l1 z1^2 + l2 z2^2 + l3 z3^2 <= x), l1 the largest, l3 the smallest, and with `pdf` its density.
// From x = 36 l3 on (the 95 % radius of a pose's error at a far point, whose axis along the lever arm
// is short, and of every covariance whose axes differ by more than a factor 10), the smallest axis by
// Gauss-Hermite over cdf2 above: l3 z3^2 stays below two thirds of x over the nodes.
// Below, the ellipse x = l2 z2^2 + l3 z3^2 reaches less than 6 standard deviations out: polar
// coordinates in (z2, z3) and rho = rho_max sin(tau) make the integrand smooth,
// erf(sqrt(x / (2 l1)) cos tau); the angle integrand is even and pi-periodic, so a midpoint rule on a
// quarter turn is exponentially accurate, and the erf factors do not depend on the angle phi: computed
// once. The density differentiates the erf factor under the integral:
// exp(-a^2 cos^2 tau) / (sqrt(2 pi l1 x) cos tau), and the cos tau cancels against the Jacobian of
// rho, so it is the same smooth quadrature with exp(-a^2 cos^2 tau) in place of the erf factor and
// cos tau.
double cdf(const Vec3& lam, double x, double* pdf = nullptr) {
  if (pdf) *pdf = 0.0;
  if (!(x > 0)) return 0.0;
  if (x >= 36.0 * lam(2)) {
    const Hermite h = hermite(x / lam(2));
    double total = 0, density = 0;
    for (int j = 0; j < h.n; ++j) {
      double d = 0;
      total += h.w[j] * cdf2(lam(0), lam(1), x - lam(2) * h.z2[j], pdf ? &d : nullptr);
      density += h.w[j] * d;
    }
    if (pdf) *pdf = density;
    return std::clamp(total, 0.0, 1.0);
  }
  const Nodes& nd = nodes();
  const double a = std::sqrt(x / (2 * lam(0)));
  double erf_full[16], gauss_full[16];
  for (int k = 0; k < 16; ++k) {
    const double ac = a * nd.cos_tau[k];
    erf_full[k] = std::erf(ac);
    gauss_full[k] = pdf ? std::exp(-ac * ac) : 0.0;
  }
  double total = 0, density = 0;
  for (int i = 0; i < kPhi; ++i) {
    const double c = lam(1) * nd.cos_phi[i] * nd.cos_phi[i] + lam(2) * nd.sin_phi[i] * nd.sin_phi[i];
    const double rho_max = std::sqrt(x / c);  // below 6: c >= l3
    double inner = 0, inner_pdf = 0;
    for (int k = 0; k < 16; ++k) {
      const double rho = rho_max * nd.sin_tau[k];
      const double g = kWeights[k] * std::exp(-0.5 * rho * rho) * rho;
      inner += g * nd.cos_tau[k] * erf_full[k];
      inner_pdf += g * gauss_full[k];
    }
    total += inner * rho_max;
    density += inner_pdf * rho_max;
  }
  total *= geometry::kPi / 2;
  density *= geometry::kPi / 2;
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
  double prev_x = std::numeric_limits<double>::quiet_NaN(), prev_density = 0;
  for (int i = 0; i < 200; ++i) {
    double density = 0;
    const double f = cdf(lam, x, &density) - p;
    if (std::abs(f) < 1e-10) return std::sqrt(x);
    (f < 0 ? lo : hi) = x;
    if (std::isfinite(hi) && hi - lo <= 1e-9 * hi) break;
    double next = density > 0 ? x - f / density : std::numeric_limits<double>::quiet_NaN();
    // Newton's error after a step is of the order of the step squared: a step below 1e-4 of x lands
    // within about 1e-8 of the root, with no need to evaluate there (measured on random covariances
    // with axis ratios up to 1e4 and p from 0.5 to 0.99: r within 1.2e-8 of the fully converged root,
    // its probability within 3e-9 of p, as close as the quadrature itself; 2.5 evaluations on average
    // instead of 3.1 with 1e-6).
    if (next > lo && next < hi && std::abs(next - x) < 1e-4 * x) return std::sqrt(next);
    // A step below 5e-4 of x after an evaluation within 3 % of x: Halley's step, with the density's
    // slope from the two evaluations, removes Newton's step-squared term; what remains is of the order
    // of the step cubed and of the step squared times the distance between the evaluations (measured
    // on 24 000 random covariances, axis ratios up to 1e4, p from 0.5 to 0.99: the same largest
    // errors as above, 2.39 evaluations on average instead of 2.72; with 1e-3 and 5 %, 2.17 but r
    // within 5.6e-8).
    if (next > lo && next < hi && std::abs(next - x) < 5e-4 * x && std::abs(x - prev_x) < 0.03 * x) {
      const double slope = (density - prev_density) / (x - prev_x);
      const double halley = x - (f / density) / (1 - f * slope / (2 * density * density));
      if (halley > lo && halley < hi) return std::sqrt(halley);
    }
    prev_x = x;
    prev_density = density;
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
