#pragma once
// Flange-pose CSV import for TCP calibration (interchange contract, `wirecal-cli tcp --input`).
// The CSV dialect is the one of the measurement CSV (CsvTable.h): header line, '#' comments, blank
// lines, quoted fields, BOM and CRLF tolerated, numbers in the C locale.

#include <istream>
#include <string>
#include <variant>
#include <vector>

#include "geometry/Conventions.h"
#include "session/CsvImport.h"  // ImportError

namespace wirecal::session {

struct FlangePoseRow {
  int pose = 0;                                         // pose number from the file, positive, unique
  geometry::Vec3 position_mm = geometry::Vec3::Zero();  // flange position in the base frame (mm)
  geometry::Mat3 R = geometry::Mat3::Identity();        // flange rotation in the base frame
  int line = 0;                                         // physical line in the file
};

using PoseImportResult = std::variant<std::vector<FlangePoseRow>, ImportError>;

// Columns pose,x_mm,y_mm,z_mm plus the convention's orientation columns (interchange contract);
// the rotation is built with geometry/Conventions.h. All or nothing; errors name line and column.
//   kuka     a_deg,b_deg,c_deg       R = Rz(A) Ry(B) Rx(C)
//   fanuc    w_deg,p_deg,r_deg       R = Rz(R) Ry(P) Rx(W)
//   yaskawa  w_deg,p_deg,r_deg or rx_deg,ry_deg,rz_deg (one set, not both)
//   abb      q1,q2,q3,q4             quaternion [w x y z], normalised on import; zero is an error
//   ur       rx_rad,ry_rad,rz_rad    rotation vector in radians (the position is still in mm)
//   staubli  rx_deg,ry_deg,rz_deg    R = Rx(Rx) Ry(Ry) Rz(Rz)
// Other columns are ignored. Rows keep the file order.
PoseImportResult importFlangePosesCsv(std::istream& in, const std::string& source_name,
                                      geometry::Brand convention);
PoseImportResult importFlangePosesCsvFile(const std::string& path, geometry::Brand convention);

// The orientation columns of a convention, in the order of its angles (for yaskawa the w_deg set;
// rx_deg,ry_deg,rz_deg is accepted as well).
std::vector<std::string> flangePoseOrientationColumns(geometry::Brand convention);
// A complete header for a convention, e.g. "pose,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg" for kuka.
std::string flangePoseHeaderExample(geometry::Brand convention);

}  // namespace wirecal::session
