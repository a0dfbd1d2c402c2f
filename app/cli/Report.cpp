#include "Report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "geometry/Conventions.h"

namespace wirecal::cli {

namespace {

std::string f(double v, int prec = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", prec, v);
  return buf;
}

void matrix(std::ostringstream& o, const Eigen::Matrix4d& m, const std::string& indent) {
  for (int i = 0; i < 4; ++i) {
    o << indent << "[";
    for (int j = 0; j < 4; ++j) {
      char buf[32];
      std::snprintf(buf, sizeof buf, j == 3 ? "%11.3f" : "%10.6f", m(i, j));
      o << buf << (j < 3 ? " " : "");
    }
    o << " ]\n";
  }
}

}  // namespace

std::string solveReport(const calib::CalibrationResult& res, const calib::Problem& pb,
                        const std::string& source, const calib::MonteCarloResult* mc) {
  std::ostringstream o;
  const std::string ref = pb.robots[static_cast<size_t>(res.reference)].name;
  o << "WireCal " << WIRECAL_VERSION << " - calibration of " << source << "\n";
  o << "Reference robot: " << ref << "    frame method: " << calib::frameMethodName(res.frame_method)
    << "    wire offset: " << f(res.wire_offset_mm) << " mm";
  if (res.wire_offset_sd_mm) o << " (estimated, sd " << f(*res.wire_offset_sd_mm) << " mm)";
  o << "\n";

  for (const auto& rr : res.robots) {
    o << "\n== " << rr.name << (rr.is_reference ? " (reference)" : "") << " ==\n";
    if (!rr.is_reference && rr.has_pose) {
      o << "Base of " << rr.name << " in the " << ref << " frame, T_" << ref << "_" << rr.name << " (x_"
        << ref << " = T * x_" << rr.name << "):\n";
      matrix(o, rr.T_reference_robot, "  ");
      const Eigen::Vector3d t = rr.T_reference_robot.block<3, 1>(0, 3);
      o << "  X " << f(t.x()) << "  Y " << f(t.y()) << "  Z " << f(t.z()) << " mm";
      if (geometry::isRigid(rr.T_reference_robot, 1e-6)) {
        const auto abc = geometry::kukaAbcFromRotation(rr.T_reference_robot.block<3, 3>(0, 0));
        o << "   A " << f(abc.a, 4) << "  B " << f(abc.b, 4) << "  C " << f(abc.c, 4) << " deg (Rz Ry Rx)";
      } else {
        o << "   (not a rigid transform)";
      }
      o << "\n";
      if (rr.has_uncertainty)
        o << "  1-sigma: translation " << f(rr.sd_translation_mm.x()) << ", " << f(rr.sd_translation_mm.y())
          << ", " << f(rr.sd_translation_mm.z()) << " mm; rotation " << f(rr.sd_rotation_deg.x(), 4) << ", "
          << f(rr.sd_rotation_deg.y(), 4) << ", " << f(rr.sd_rotation_deg.z(), 4) << " deg (about X, Y, Z of "
          << ref << ")\n";
    }
    if (rr.has_uncertainty && !rr.is_reference) {
      o << "  Position uncertainty (1 sigma / 95 % sphere): at the tool " << f(rr.at_tool.sd_mm) << " / "
        << f(rr.at_tool.r95_mm) << " mm; at " << rr.name << "'s base origin " << f(rr.at_origin.sd_mm)
        << " / " << f(rr.at_origin.r95_mm) << " mm";
      if (rr.at_point_of_use)
        o << "; at the point of use " << f(rr.at_point_of_use->sd_mm) << " / "
          << f(rr.at_point_of_use->r95_mm) << " mm";
      o << "\n";
      for (const auto& a : rr.uncertainty_advice)
        o << "  " << a << "\n";
    }
    if (rr.has_tool_frame) {
      o << "Calibration tool frame in the " << rr.name << " frame, T_" << rr.name << "_G:\n";
      matrix(o, rr.T_robot_G, "  ");
    } else if (!rr.tool_frame_note.empty()) {
      o << rr.tool_frame_note << "\n";
    }
    o << "Calibration points (in the " << rr.name << " frame):\n";
    for (const auto& p : rr.points) {
      const auto& fit = p.fit;
      const Eigen::Vector3d sd = fit.covariance_mm2.diagonal().cwiseMax(0.0).cwiseSqrt();
      o << "  point " << fit.point << ": " << f(fit.position_mm.x()) << ", " << f(fit.position_mm.y()) << ", "
        << f(fit.position_mm.z()) << " mm   sd " << f(sd.x()) << ", " << f(sd.y()) << ", " << f(sd.z())
        << " mm   rms " << f(fit.rms_mm) << " mm   " << fit.used << " of " << fit.samples.size()
        << " samples used\n";
      const auto rej = fit.rejected();
      if (!rej.empty()) {
        o << "      rejected:";
        for (const auto& s : fit.samples)
          if (s.status == calib::SampleStatus::Outlier || s.status == calib::SampleStatus::Stale)
            o << " " << s.sample << " (" << calib::sampleStatusName(s.status) << ", residual "
              << f(s.residual_mm, 2) << " mm)";
        o << "\n";
      }
      if (p.ambiguous)
        o << "      mirror solution at " << f(p.mirror_mm->x()) << ", " << f(p.mirror_mm->y()) << ", "
          << f(p.mirror_mm->z()) << " mm " << p.resolution << "\n";
    }
  }

  o << "\n== Checks ==\n";
  if (!res.checks.inter_point_distances.empty()) {
    o << "Inter-point distances (the same in every frame when the calibration is good):\n";
    for (const auto& d : res.checks.inter_point_distances) {
      o << "  |p" << d.point_a << " - p" << d.point_b << "|:";
      for (const auto& [name, v] : d.per_robot_mm)
        o << "  " << name << " " << f(v) << " mm";
      if (d.per_robot_mm.size() > 1) o << "   spread " << f(d.spread_mm) << " mm";
      o << "\n";
    }
  }
  if (!res.checks.mapped_residuals.empty()) {
    o << "Mapped residuals T_" << ref << "_robot * p(robot) - p(" << ref << "):\n";
    for (const auto& m : res.checks.mapped_residuals)
      o << "  " << m.robot << " point " << m.point << ": " << f(m.norm_mm) << " mm\n";
  }
  for (const auto& s : res.checks.split_half) {
    if (s.ok)
      o << "Split-half repeatability of " << s.robot << " (" << s.halves << "): tool origin moves "
        << f(s.delta_position_mm) << " mm, Euler angles " << f(s.delta_angle_deg) << " deg (rotation "
        << f(s.rotation_angle_deg) << " deg)\n";
    else
      o << "Split-half repeatability of " << s.robot << ": not computed (" << s.note << ")\n";
  }
  if (!res.checks.validation.samples.empty()) {
    o << "Acceptance check on held-out samples: " << (res.checks.validation.passed ? "PASSED" : "FAILED")
      << "\n";
    for (const auto& v : res.checks.validation.samples)
      o << "  " << v.robot << " point " << v.point << " sample " << v.sample << ": measured "
        << f(v.measured_mm) << " mm, predicted " << f(v.predicted_mm) << " mm, allowed +-"
        << f(v.threshold_mm) << " mm  " << (v.pass ? "pass" : "FAIL") << "\n";
  }
  if (res.frame_method == calib::FrameMethod::Joint)
    o << "Joint solve: " << res.iterations << " iterations, RMS residual " << f(res.rms_mm) << " mm over "
      << (res.dof) << " degrees of freedom\n";

  if (mc) {
    o << "\n== Monte Carlo (" << mc->runs << " re-solved copies";
    if (mc->failures) o << ", " << mc->failures << " failed";
    o << ") ==\n";
    for (const auto& m : mc->robots) {
      const auto* rr = res.findRobot(m.name);
      o << "  " << m.name << ": at the tool " << f(m.sd_tool_mm) << " / " << f(m.r95_tool_mm)
        << " mm (linearised " << f(rr->at_tool.sd_mm) << " / " << f(rr->at_tool.r95_mm)
        << "); at the base origin " << f(m.sd_origin_mm) << " / " << f(m.r95_origin_mm) << " mm (linearised "
        << f(rr->at_origin.sd_mm) << " / " << f(rr->at_origin.r95_mm) << ")   [1 sigma / 95 % sphere]\n";
    }
  }

  o << "\n== Warnings ==\n";
  if (res.warnings.empty()) o << "  none\n";
  for (const auto& w : res.warnings)
    o << "  - " << w << "\n";
  return o.str();
}

std::string planReport(const calib::Plan& p, const calib::GuidanceOptions& g) {
  std::ostringstream o;
  o << "Teaching plan (a point is done with at least " << g.min_usable_samples
    << " samples in use and sd <= " << f(g.target_point_sd_mm, 2) << " mm; teach poses "
    << f(g.shell_min_mm, 0) << "-" << f(g.shell_max_mm, 0) << " mm from the cable exit, toward the robot";
  if (g.min_base_z_mm) o << ", above z = " << f(*g.min_base_z_mm, 0) << " mm of the robot base";
  o << ", at most " << f(g.max_step_mm, 0) << " mm from the last pose)\n";
  for (const auto& q : p.points) {
    o << "  " << q.robot << " point " << q.point << ": " << q.samples << " in use of " << q.taught
      << " taught";
    if (q.fitted)
      o << ", sd " << f(q.predicted_sd_mm, 2) << " mm, layout thickness/extent " << f(q.thickness_ratio, 2);
    switch (q.estimate) {
      case calib::EstimateState::NotFitted:
        o << ", not yet solvable";
        break;
      case calib::EstimateState::TooFewSamples:
        o << ", not reliable yet (too few samples)";
        break;
      case calib::EstimateState::RejectionPending:
        o << ", not reliable yet (a rejection is pending)";
        break;
      case calib::EstimateState::Reliable:
        break;
    }
    if (q.target_reached)
      o << ", target reached";
    else
      o << ", " << q.more_samples_needed << " more needed";
    o << "; next pose near " << f(q.next_pose_mm.x(), 0) << ", " << f(q.next_pose_mm.y(), 0) << ", "
      << f(q.next_pose_mm.z(), 0) << " mm, " << calib::bearingText(q.next_vertical, q.next_lateral);
    if (q.has_last_pose) o << ", " << f(q.next_step_mm, 0) << " mm from the last pose";
    if (q.next_is_waypoint) o << " (a waypoint: the reach shell is farther)";
    if (std::isfinite(q.sd_after_next_mm)) o << " (sd then " << f(q.sd_after_next_mm, 2) << " mm)";
    o << "\n";
  }
  for (const auto& r : p.robots) {
    o << "  " << r.name << ": " << f(r.sd_tool_mm, 2) << " mm at the tool, " << f(r.sd_target_mm, 2)
      << " mm at the " << r.target << "; with the points spread wider:";
    for (const auto& w : r.what_if)
      o << " x" << f(w.spread_factor, 1) << " -> " << f(w.sd_mm, 2) << " mm";
    o << "\n";
  }
  for (const auto& a : p.advice)
    o << "  - " << a << "\n";
  return o.str();
}

std::string tcpReport(const calib::TcpResult& r, const std::vector<calib::FlangePose>& poses) {
  std::ostringstream o;
  o << "Tool offset (flange frame): " << f(r.tool_offset_mm.x()) << ", " << f(r.tool_offset_mm.y()) << ", "
    << f(r.tool_offset_mm.z()) << " mm\n";
  o << "Fixed point (base frame):   " << f(r.fixed_point_mm.x()) << ", " << f(r.fixed_point_mm.y()) << ", "
    << f(r.fixed_point_mm.z()) << " mm\n";
  o << "RMS residual " << f(r.rms_mm) << " mm over " << poses.size()
    << " poses; orientations differ by up to " << f(r.max_angle_deg, 1) << " deg\n";
  for (size_t j = 0; j < poses.size(); ++j)
    o << "  pose " << poses[j].pose << ": " << f(r.residuals_mm[j]) << " mm\n";
  o << "Warnings:\n";
  if (r.warnings.empty()) o << "  none\n";
  for (const auto& w : r.warnings)
    o << "  - " << w << "\n";
  return o.str();
}

}  // namespace wirecal::cli
