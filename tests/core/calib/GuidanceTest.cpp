#include <catch2/catch.hpp>

#include <random>

#include "calib/Guidance.h"
#include "support/SyntheticCell.h"

using namespace wirecal;
using namespace wirecal::calib;

TEST_CASE("The A-optimal direction fills the weakest direction of the information", "[guidance]") {
  // Information only about X and Y: the best next sample looks along Z.
  const Mat3 info = Eigen::Vector3d(5, 5, 0.01).asDiagonal();
  const std::vector<Vec3> candidates = {Vec3::UnitX(), Vec3::UnitY(), Vec3(1, 1, 1).normalized(),
                                        Vec3::UnitZ()};
  CHECK(bestDirection(info, candidates) == 3);
  // Every shell direction lies in the cone.
  for (const auto& d : shellDirections(Vec3(1, 0, 0), 30))
    CHECK(d.x() >= std::cos(geometry::deg2rad(30)) - 1e-12);
}

TEST_CASE("Guided next poses reduce a point's uncertainty more than random ones in the shell", "[guidance]") {
  testing::CellSpec spec;
  spec.seed = 91;
  spec.samples_per_point = 6;
  const auto cell = testing::makeCell(spec);
  CalibrationOptions o;
  const auto p = plan(cell.problem, o);
  REQUIRE(p.ok);
  REQUIRE(p.points.size() == 6);
  std::mt19937 rng(4);
  for (const auto& g : p.points) {
    REQUIRE(g.fitted);
    CHECK(g.sd_after_next_mm < g.predicted_sd_mm);
    // The suggested pose is in the shell: mid distance from the point.
    CHECK((g.next_pose_mm - g.position_mm).norm() == Approx(625.0));
    // Compare with random directions of the same shell, using the same prediction.
    const auto& rd = cell.problem.robots[g.robot == "R1" ? 0 : 1];
    const auto* pd = rd.findPoint(g.point);
    Mat3 N = Mat3::Zero();
    for (const auto& s : pd->samples) {
      const Vec3 u = (g.position_mm - s.tcp_mm).normalized();
      N += u * u.transpose();
    }
    const auto dirs = shellDirections(-g.position_mm, 60);
    std::uniform_int_distribution<size_t> pick(0, dirs.size() - 1);
    double random_sum = 0;
    for (int i = 0; i < 50; ++i) {
      const Vec3 d = dirs[pick(rng)];
      random_sum += g.sigma_mm * std::sqrt((N + d * d.transpose()).inverse().trace());
    }
    CHECK(g.sd_after_next_mm <= random_sum / 50);
  }
  REQUIRE(p.robots.size() == 1);
  CHECK(p.robots[0].what_if.size() == 3);
  CHECK(p.robots[0].what_if[1].sd_mm < p.robots[0].sd_target_mm);  // spreading the points helps
}

TEST_CASE("Fewer than four samples still get a direction and say how many are missing", "[guidance]") {
  testing::CellSpec spec;
  spec.samples_per_point = 10;
  auto cell = testing::makeCell(spec);
  cell.problem.robots[1].points[0].samples.resize(2);
  const auto p = plan(cell.problem, CalibrationOptions{});
  REQUIRE(p.ok);
  bool found = false;
  std::vector<double> others_sigma;
  for (const auto& g : p.points)
    if (g.robot == "R2" && g.point != 1) others_sigma.push_back(g.sigma_mm);
  REQUIRE(others_sigma.size() == 2);
  for (const auto& g : p.points)
    if (g.robot == "R2" && g.point == 1) {
      found = true;
      CHECK_FALSE(g.fitted);
      CHECK(g.samples == 2);
      CHECK(g.more_samples_needed >= 2);
      CHECK(g.next_direction.norm() == Approx(1.0));
      // Placed at the robot's fitted points (the exits lie within the tool's 190 mm of each other),
      // with their residual scale: not at the teach points, some 600 mm away.
      CHECK(g.position_source == "robot's other points");
      const Vec3 truth = cell.T_ref_robot[1].inverse() * cell.points_ref[0];
      CHECK((g.position_mm - truth).norm() < 200);
      CHECK(g.sigma_mm == Approx(0.5 * (others_sigma[0] + others_sigma[1])));
    }
  CHECK(found);
  bool advised = false;
  for (const auto& a : p.advice)
    advised |= a.find("teach at least 2 more") != std::string::npos;
  CHECK(advised);
}

TEST_CASE("A point whose samples are stale needs more than it seems, and the advice says why", "[guidance]") {
  testing::CellSpec spec;
  spec.samples_per_point = 10;
  auto cell = testing::makeCell(spec);
  // A sensor stuck on one value from the fourth sample of R1 point 2 on: seven stale readings.
  auto& samples = cell.problem.robots[0].points[1].samples;
  for (size_t j = 3; j < samples.size(); ++j)
    samples[j].wire_length_mm = samples[2].wire_length_mm;
  const auto p = plan(cell.problem, CalibrationOptions{});
  REQUIRE(p.ok);
  const PointGuidance* g = nullptr;
  for (const auto& q : p.points)
    if (q.robot == "R1" && q.point == 2) g = &q;
  REQUIRE(g);
  CHECK_FALSE(g->fitted);
  CHECK(g->samples == 3);  // the usable ones, not the ten taught
  CHECK(g->more_samples_needed >= 1);
  CHECK_THAT(g->fit_error, Catch::Contains("rejected as stale readings 7"));
  bool advised = false;
  for (const auto& a : p.advice)
    advised |= a.find("R1 point 2: usable samples 3") != std::string::npos;
  CHECK(advised);
}
