#include "support/SyntheticCell.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace wirecal::testing {

namespace {
Iso3 pose(double x, double y, double z, double rz_deg, double ry_deg = 0, double rx_deg = 0) {
  Iso3 T = Iso3::Identity();
  T.linear() = (Eigen::AngleAxisd(geometry::deg2rad(rz_deg), Vec3::UnitZ()) *
                Eigen::AngleAxisd(geometry::deg2rad(ry_deg), Vec3::UnitY()) *
                Eigen::AngleAxisd(geometry::deg2rad(rx_deg), Vec3::UnitX()))
                   .toRotationMatrix();
  T.translation() = Vec3(x, y, z);
  return T;
}
}  // namespace

CellSpec::CellSpec() {
  // The paper's cell: robot 2 about 3.17 m along robot 1's X axis, turned 180 deg about Z, slightly tilted.
  T_ref_robot = {Iso3::Identity(), pose(3170, -180, 145, 178.5, 0.8, -0.6)};
  T_ref_G = pose(1595, -125, 100, 87, 1.2, -0.7);
}

CellSpec CellSpec::threeRobots() {
  CellSpec s;
  s.T_ref_robot.push_back(pose(1500, 2600, -300, -92, 0.5, 1.0));
  return s;
}

Vec3 Cell::pointInRobot(int robot, int point_index) const {
  return T_ref_robot[static_cast<size_t>(robot)].inverse() * points_ref[static_cast<size_t>(point_index)];
}

Cell makeCell(const CellSpec& spec) {
  Cell cell;
  cell.T_ref_robot = spec.T_ref_robot;
  cell.T_ref_G = spec.T_ref_G;
  cell.wire_offset_mm = spec.wire_offset_mm;
  for (const auto& pg : spec.points_G)
    cell.points_ref.push_back(spec.T_ref_G * pg);
  std::mt19937 rng(spec.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto isFault = [](const std::vector<CellSpec::Fault>& v, int r, int k, int j) {
    for (const auto& f : v)
      if (f.robot == r && f.point == k && f.sample == j) return true;
    return false;
  };
  cell.problem.reference = 0;
  for (size_t r = 0; r < spec.T_ref_robot.size(); ++r) {
    calib::RobotData rd;
    rd.name = r < spec.names.size() ? spec.names[r] : "R" + std::to_string(r + 1);
    const Iso3 T_robot_ref = spec.T_ref_robot[r].inverse();
    for (size_t k = 0; k < cell.points_ref.size(); ++k) {
      calib::PointData pd;
      pd.point = static_cast<int>(k) + 1;
      const Vec3 p = T_robot_ref * cell.points_ref[k];
      // Teach directions: a cone around the direction from the point to the robot base (lifted a bit).
      Vec3 axis = (Vec3(0, 0, 400) - p).normalized();
      const Vec3 e1 = axis.unitOrthogonal();
      const Vec3 e2 = axis.cross(e1);
      bool planar = false;
      for (const auto& c : spec.coplanar)
        if (c.first == static_cast<int>(r) && c.second == static_cast<int>(k)) planar = true;
      const double plane_d = 0.5 * (spec.teach_min_mm + spec.teach_max_mm);
      for (int j = 0; j < spec.samples_per_point; ++j) {
        Vec3 t;
        if (planar) {
          t = p + plane_d * axis + (uni(rng) - 0.5) * 700 * e1 + (uni(rng) - 0.5) * 700 * e2;
        } else {
          const double cmax = std::cos(geometry::deg2rad(spec.cone_half_angle_deg));
          const double cz = cmax + (1 - cmax) * uni(rng);
          const double phi = 2 * geometry::kPi * uni(rng);
          const double sz = std::sqrt(std::max(0.0, 1 - cz * cz));
          const Vec3 dir = cz * axis + sz * (std::cos(phi) * e1 + std::sin(phi) * e2);
          t = p + (spec.teach_min_mm + (spec.teach_max_mm - spec.teach_min_mm) * uni(rng)) * dir;
        }
        calib::Observation o;
        o.sample = j + 1;
        o.wire_length_mm = (t - p).norm() - spec.wire_offset_mm + spec.wire_noise_mm * gauss(rng);
        o.tcp_mm = t + spec.robot_noise_mm * Vec3(gauss(rng), gauss(rng), gauss(rng));
        if (isFault(spec.outliers, static_cast<int>(r), static_cast<int>(k), j))
          o.wire_length_mm += (uni(rng) < 0.5 ? -1 : 1) * spec.outlier_mm;
        if (isFault(spec.stale, static_cast<int>(r), static_cast<int>(k), j) && !pd.samples.empty())
          o.wire_length_mm = pd.samples.back().wire_length_mm;
        pd.samples.push_back(o);
      }
      rd.points.push_back(pd);
    }
    cell.problem.robots.push_back(rd);
  }
  return cell;
}

std::string toCsv(const calib::Problem& problem) {
  std::ostringstream o;
  o << "# synthetic cell\nrobot,point,sample,wire_length_mm,x_mm,y_mm,z_mm,enabled,validation\n";
  char buf[256];
  for (const auto& r : problem.robots)
    for (const auto& p : r.points)
      for (const auto& s : p.samples) {
        std::snprintf(buf, sizeof buf, "%s,%d,%d,%.17g,%.17g,%.17g,%.17g,%d,%d\n", r.name.c_str(), p.point,
                      s.sample, s.wire_length_mm, s.tcp_mm.x(), s.tcp_mm.y(), s.tcp_mm.z(), s.enabled ? 1 : 0,
                      s.validation ? 1 : 0);
        o << buf;
      }
  return o.str();
}

double translationError(const Iso3& a, const Iso3& b) {
  return (a.translation() - b.translation()).norm();
}

double rotationErrorDeg(const Iso3& a, const Iso3& b) {
  return geometry::rad2deg(geometry::rotationAngleBetween(a.linear(), b.linear()));
}

}  // namespace wirecal::testing
