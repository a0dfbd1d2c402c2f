#include "calib/Statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <math.h>  // lgamma_r

namespace wirecal::calib::stats {

double median(std::vector<double> values) {
  return medianInPlace(values.data(), values.size());
}

double medianInPlace(double* values, size_t n) {
  if (n == 0) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = n / 2;
  // A point's samples, a dozen or so: sorted by insertion, about half the work of the selection
  // (the same two middle values either way).
  if (n <= 16) {
    for (size_t i = 1; i < n; ++i) {
      const double v = values[i];
      size_t j = i;
      for (; j > 0 && v < values[j - 1]; --j)
        values[j] = values[j - 1];
      values[j] = v;
    }
    return n % 2 == 1 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
  }
  std::nth_element(values, values + mid, values + n);
  const double upper = values[mid];
  if (n % 2 == 1) return upper;
  const double lower = *std::max_element(values, values + mid);
  return 0.5 * (lower + upper);
}

double madScale(const std::vector<double>& residuals) {
  std::vector<double> a;
  a.reserve(residuals.size());
  for (double r : residuals)
    a.push_back(std::abs(r));
  return 1.482602218505602 * median(std::move(a));
}

namespace {
// Continued fraction for the incomplete beta function (modified Lentz).
double betaContinuedFraction(double a, double b, double x) {
  constexpr int kMaxIter = 300;
  constexpr double kEps = 1e-15;
  constexpr double kTiny = 1e-300;
  const double qab = a + b;
  const double qap = a + 1.0;
  const double qam = a - 1.0;
  double c = 1.0;
  double d = 1.0 - qab * x / qap;
  if (std::abs(d) < kTiny) d = kTiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= kMaxIter; ++m) {
    const double m2 = 2.0 * m;
    double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    h *= d * c;
    aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
    d = 1.0 + aa * d;
    if (std::abs(d) < kTiny) d = kTiny;
    c = 1.0 + aa / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) break;
  }
  return h;
}
}  // namespace

namespace {
// log Gamma(x). glibc's lgamma also writes the global signgam: a data race when solves run on several
// threads (ThreadSanitizer reports it); its reentrant lgamma_r returns the sign instead.
double logGamma(double x) {
#if defined(__GLIBC__)
  int sign = 0;
  return ::lgamma_r(x, &sign);
#else
  return std::lgamma(x);
#endif
}
}  // namespace

double incompleteBeta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front = logGamma(a + b) - logGamma(a) - logGamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * betaContinuedFraction(a, b, x) / a;
  return 1.0 - front * betaContinuedFraction(b, a, 1.0 - x) / b;
}

double studentTCdf(double t, double df) {
  const double x = df / (df + t * t);
  const double tail = 0.5 * incompleteBeta(0.5 * df, 0.5, x);
  return t >= 0 ? 1.0 - tail : tail;
}

namespace {
// The x >= 0 where a decreasing tail probability tail(x) falls to target: bracket by doubling from 1,
// then bisect to a relative 1e-12. Working on the tail keeps tiny probabilities accurate.
template <typename Tail>
double invertTail(Tail tail, double target, double limit) {
  double lo = 0.0;
  double hi = 1.0;
  while (tail(hi) > target && hi < limit)
    hi *= 2.0;
  for (int i = 0; i < 200 && (hi - lo) > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (tail(mid) > target)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

double studentTQuantile(double p, double df) {
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -studentTQuantile(1.0 - p, df);
  return invertTail([df](double t) { return 0.5 * incompleteBeta(0.5 * df, 0.5, df / (df + t * t)); },
                    1.0 - p, 1e12);
}

double fCdf(double x, double d1, double d2) {
  if (x <= 0) return 0.0;
  return incompleteBeta(0.5 * d1, 0.5 * d2, d1 * x / (d1 * x + d2));
}

double fQuantile(double p, double d1, double d2) {
  return invertTail([d1, d2](double x) { return 1.0 - fCdf(x, d1, d2); }, 1.0 - p, 1e15);
}

double normalQuantile(double p) {
  if (p == 0.5) return 0.0;
  if (p < 0.5) return -normalQuantile(1.0 - p);
  return invertTail([](double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }, 1.0 - p, 64.0);
}

}  // namespace wirecal::calib::stats
