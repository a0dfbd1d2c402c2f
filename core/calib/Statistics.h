#pragma once
// Small statistics helpers for the robust fits. Plain C++, no Qt.

#include <cstddef>
#include <vector>

namespace wirecal::calib::stats {

// Median of the values (copy is sorted). NaN for an empty input.
double median(std::vector<double> values);
// The same median of values[0..n), reordering them in place (no allocation).
double medianInPlace(double* values, size_t n);
// The median of n values can be below a bound only when more than half of them are (for an even n,
// both middle values must be). below(i) tells whether value i is, for i = 0, 1, ...; false as soon as
// too few can be: the median is then certain to be >= the bound.
template <class Below>
bool medianMayBeBelow(size_t n, Below&& below) {
  const size_t need = n % 2 == 1 ? n / 2 + 1 : n / 2;
  size_t not_below = 0;
  for (size_t i = 0; i < n; ++i)
    if (!below(i) && ++not_below > n - need) return false;
  return true;
}

// 1.4826 * median(|v|): a robust estimate of the standard deviation of residuals centred on zero.
double madScale(const std::vector<double>& residuals);

// Regularised incomplete beta function I_x(a, b), 0 <= x <= 1, a, b > 0.
double incompleteBeta(double a, double b, double x);

// Cumulative distribution of Student's t with `df` degrees of freedom (df > 0).
double studentTCdf(double t, double df);

// Quantile of Student's t: the t with studentTCdf(t, df) == p, 0 < p < 1.
double studentTQuantile(double p, double df);

// Cumulative distribution and quantile of Fisher's F with (d1, d2) degrees of freedom.
double fCdf(double x, double d1, double d2);
double fQuantile(double p, double d1, double d2);

// Quantile of the standard normal distribution.
double normalQuantile(double p);

}  // namespace wirecal::calib::stats
