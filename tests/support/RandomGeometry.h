#pragma once
// Random rotations and directions for tests, built with Eigen only (independent of the code under
// test), and the largest difference of two matrices.

#include <Eigen/Geometry>
#include <random>

#include "geometry/Transform.h"

namespace wirecal::testing {

// Uniformly distributed random rotation (normalised Gaussian quaternion).
inline geometry::Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

inline geometry::Vec3 randomUnitVector(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  geometry::Vec3 v(n(rng), n(rng), n(rng));
  return v.normalized();
}

inline double maxAbsDiff(const geometry::Mat3& A, const geometry::Mat3& B) {
  return (A - B).cwiseAbs().maxCoeff();
}

}  // namespace wirecal::testing
