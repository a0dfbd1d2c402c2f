#include "calib/Guidance.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "calib/Statistics.h"
#include "calib/Text.h"

namespace wirecal::calib {

std::vector<Vec3> shellDirections(const Vec3& axis, double half_angle_deg, int count) {
  std::vector<Vec3> out;
  const double golden = geometry::kPi * (3.0 - std::sqrt(5.0));
  const double cos_max = std::cos(geometry::deg2rad(half_angle_deg));
  const Vec3 a = axis.normalized();
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / count;
    const double r = std::sqrt(std::max(0.0, 1 - z * z));
    const Vec3 d(r * std::cos(golden * i), r * std::sin(golden * i), z);
    if (d.dot(a) >= cos_max) out.push_back(d);
  }
  if (out.empty()) out.push_back(a);
  return out;
}

size_t bestDirection(const Mat3& info, const std::vector<Vec3>& candidates) {
  size_t best = 0;
  double best_trace = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Mat3 N = info + candidates[i] * candidates[i].transpose();
    Eigen::FullPivLU<Mat3> lu(N);
    // Rank-deficient information (fewer than 3 directions): prefer the direction that raises the rank,
    // measured by the determinant; otherwise the smallest trace of the inverse.
    const double t =
        lu.rank() == 3 ? N.inverse().trace() : 1e12 / (1e-12 + std::abs(N.determinant()) + lu.rank());
    if (t < best_trace) {
      best_trace = t;
      best = i;
    }
  }
  return best;
}

namespace {

Mat3 information(const Vec3& p, const std::vector<Vec3>& tcp) {
  Mat3 N = Mat3::Zero();
  for (const auto& t : tcp) {
    const Vec3 u = (p - t).normalized();
    N += u * u.transpose();
  }
  return N;
}

}  // namespace

Plan plan(const Problem& pb, const CalibrationOptions& options, const GuidanceOptions& g) {
  Plan out;
  if (pb.robots.empty() || pb.reference < 0 || pb.reference >= static_cast<int>(pb.robots.size())) {
    out.error = "no robots, or the reference robot is not in the input";
    return out;
  }
  const double mid = 0.5 * (g.shell_min_mm + g.shell_max_mm);
  for (const auto& rd : pb.robots) {
    // First every point's fit: a point not fitted yet borrows its robot's fitted points' place and
    // residual scale.
    std::vector<PointFitCandidates> fits(rd.points.size());
    std::vector<Vec3> fitted_at;
    std::vector<double> fitted_sigma;
    for (size_t k = 0; k < rd.points.size(); ++k) {
      int usable = 0;
      for (const auto& s : rd.points[k].samples)
        usable += s.enabled && !s.validation;
      if (usable < 4) continue;
      fits[k] = fitPoint(rd.points[k], options.point);
      if (fits[k].candidates[0].ok) {
        fitted_at.push_back(fits[k].candidates[0].position_mm);
        fitted_sigma.push_back(fits[k].candidates[0].sigma_mm);
      }
    }
    Vec3 others = Vec3::Zero();
    for (const auto& q : fitted_at)
      others += q;
    if (!fitted_at.empty()) others /= static_cast<double>(fitted_at.size());
    const double others_sigma =
        fitted_sigma.empty() ? options.point.sensor_noise_mm : stats::median(fitted_sigma);
    for (size_t k = 0; k < rd.points.size(); ++k) {
      const auto& pd = rd.points[k];
      PointGuidance pg;
      pg.robot = rd.name;
      pg.point = pd.point;
      const bool tried = !fits[k].candidates.empty();
      const PointFit* f = tried ? &fits[k].candidates[0] : nullptr;
      // The samples a fit uses: after the stale and outlier tests when it ran.
      std::vector<Vec3> tcp;
      for (size_t j = 0; j < pd.samples.size(); ++j) {
        const auto& s = pd.samples[j];
        if (f ? f->samples[j].status == SampleStatus::Used : s.enabled && !s.validation)
          tcp.push_back(s.tcp_mm);
      }
      pg.samples = static_cast<int>(tcp.size());
      Vec3 p = Vec3::Zero();
      if (f && f->ok) {
        pg.fitted = true;
        p = f->position_mm;
        pg.sigma_mm = f->sigma_mm;
        pg.thickness_ratio = f->extent_mm > 0 ? f->thickness_mm / f->extent_mm : 0;
      } else {
        pg.sigma_mm = others_sigma;
        if (f) {
          pg.fit_error = f->error;
          pg.fit_message = f->error_message;
        }
        if (!fitted_at.empty()) {
          p = others;
          pg.position_source = "robot's other points";
        } else {
          for (const auto& t : tcp)
            p += t;
          if (!tcp.empty()) p /= static_cast<double>(tcp.size());
          pg.position_source = "teach points";
        }
      }
      pg.position_mm = p;
      // Reachable directions: around the direction from the point toward the robot base.
      const Vec3 axis = (Vec3(0, 0, 0) - p).norm() > 1 ? Vec3(-p.normalized()) : Vec3::UnitZ();
      const auto dirs = shellDirections(axis, g.cone_half_angle_deg);
      Mat3 N = information(p, tcp);
      Eigen::SelfAdjointEigenSolver<Mat3> es(N);
      const double lmin = std::max(es.eigenvalues()(0), 0.0);
      pg.condition = lmin > 0 ? es.eigenvalues()(2) / lmin : std::numeric_limits<double>::infinity();
      auto sd = [&](const Mat3& M) {
        Eigen::FullPivLU<Mat3> lu(M);
        return lu.rank() == 3 ? pg.sigma_mm * std::sqrt(M.inverse().trace())
                              : std::numeric_limits<double>::infinity();
      };
      pg.predicted_sd_mm = pg.fitted ? sd(N) : std::numeric_limits<double>::infinity();
      const size_t first = bestDirection(N, dirs);
      pg.next_direction = dirs[first];
      pg.next_pose_mm = p + mid * dirs[first];
      pg.sd_after_next_mm = sd(N + dirs[first] * dirs[first].transpose());
      // Greedy guided additions until the target is met.
      Mat3 M = N;
      int extra = 0;
      while (sd(M) > g.target_point_sd_mm && extra < g.max_extra_samples) {
        const size_t d = bestDirection(M, dirs);
        M += dirs[d] * dirs[d].transpose();
        ++extra;
      }
      // A point not fitted needs at least four usable samples, and one more when those it has do not fit.
      if (!pg.fitted) extra = std::max({extra, 4 - pg.samples, 1});
      pg.more_samples_needed = extra;
      pg.target_reachable = sd(M) <= g.target_point_sd_mm;
      out.points.push_back(pg);
    }
  }
  // The session: the pose uncertainty where it matters and what a wider spread would bring.
  CalibrationOptions o = options;
  o.split_half = false;
  const auto res = solveCalibration(pb, o);
  if (res.ok()) {
    for (const auto& rr : res.robots) {
      if (rr.is_reference || !rr.has_uncertainty) continue;
      RobotGuidance rg;
      rg.name = rr.name;
      rg.solved = true;
      rg.sd_tool_mm = rr.at_tool.sd_mm;
      const Vec3 far =
          options.point_of_use_mm ? *options.point_of_use_mm : Vec3(rr.T_reference_robot.block<3, 1>(0, 3));
      rg.target = options.point_of_use_mm ? "point of use" : "base origin";
      rg.sd_target_mm = options.point_of_use_mm ? rr.at_point_of_use->sd_mm : rr.at_origin.sd_mm;
      for (double k : {1.5, 2.0, 3.0})
        rg.what_if.push_back(
            {k, sdIfSpread(rr.covariance, rr.T_reference_robot, res.tool_centre_ref_mm, far, k)});
      out.robots.push_back(rg);
    }
  } else {
    out.advice.push_back("no pose yet: " + res.message);
  }
  for (const auto& pg : out.points) {
    if (!pg.fitted && !pg.fit_error.empty())
      out.advice.push_back(pg.robot + " " + pg.fit_error);
    else if (!pg.fitted)
      out.advice.push_back(pg.robot + " point " + std::to_string(pg.point) + ": " +
                           std::to_string(pg.samples) + " samples; teach at least " +
                           std::to_string(std::max(0, 4 - pg.samples)) +
                           " more, spread over the reachable shell");
    else if (!pg.target_reachable)
      out.advice.push_back(pg.robot + " point " + std::to_string(pg.point) + ": sd " +
                           text::fixed(pg.predicted_sd_mm) + " mm with residuals of " +
                           text::fixed(pg.sigma_mm) + " mm per sample: even " +
                           std::to_string(g.max_extra_samples) + " more poses would not reach " +
                           text::fixed(g.target_point_sd_mm) +
                           " mm; find why the residuals are large (loose tool, TCP error, robot accuracy)");
    else if (pg.more_samples_needed > 0)
      out.advice.push_back(pg.robot + " point " + std::to_string(pg.point) + ": sd " +
                           text::fixed(pg.predicted_sd_mm) + " mm; about " +
                           std::to_string(pg.more_samples_needed) + " more guided sample" +
                           (pg.more_samples_needed == 1 ? "" : "s") + " to reach " +
                           text::fixed(g.target_point_sd_mm) + " mm");
  }
  out.ok = true;
  return out;
}

}  // namespace wirecal::calib
