#include <catch2/catch.hpp>

#include "calib/Statistics.h"

using namespace wirecal::calib::stats;

// Reference values from standard statistical tables.
TEST_CASE("Student t quantiles match the tables", "[stats]") {
  CHECK(studentTQuantile(0.975, 10) == Approx(2.228139).epsilon(1e-6));
  CHECK(studentTQuantile(0.995, 3) == Approx(5.840909).epsilon(1e-6));
  CHECK(studentTQuantile(0.95, 1) == Approx(6.313752).epsilon(1e-6));
  CHECK(studentTQuantile(0.025, 10) == Approx(-2.228139).epsilon(1e-6));
  CHECK(studentTCdf(0.0, 5) == Approx(0.5));
}

TEST_CASE("Normal and F quantiles match the tables", "[stats]") {
  CHECK(normalQuantile(0.975) == Approx(1.959964).epsilon(1e-6));
  CHECK(normalQuantile(0.5) == 0.0);
  CHECK(fQuantile(0.95, 5, 10) == Approx(3.325835).epsilon(1e-5));
  CHECK(fQuantile(0.99, 4, 2) == Approx(99.24937).epsilon(1e-5));
}

TEST_CASE("Median and MAD scale", "[stats]") {
  CHECK(median({3, 1, 2}) == 2.0);
  CHECK(median({4, 1, 3, 2}) == 2.5);
  CHECK(madScale({-1, 1, -1, 1, 100}) == Approx(1.482602218505602));
}
