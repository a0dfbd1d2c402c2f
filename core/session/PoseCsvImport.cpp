#include "session/PoseCsvImport.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "session/CsvTable.h"

namespace wirecal::session {

using geometry::Brand;

namespace {

const std::vector<std::string> kBaseColumns = {"pose", "x_mm", "y_mm", "z_mm"};
const std::vector<std::string> kYaskawaRxyz = {"rx_deg", "ry_deg", "rz_deg"};
constexpr std::array<Brand, 6> kBrands = {Brand::Kuka, Brand::Abb,     Brand::Fanuc,
                                          Brand::Ur,   Brand::Staubli, Brand::Yaskawa};

// The column sets a convention accepts for the orientation; the first is the preferred one.
std::vector<std::vector<std::string>> orientationSets(Brand brand) {
  std::vector<std::vector<std::string>> sets = {flangePoseOrientationColumns(brand)};
  if (brand == Brand::Yaskawa) sets.push_back(kYaskawaRxyz);
  return sets;
}

std::string joined(const std::vector<std::string>& names, std::string_view separator = ",") {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i ? std::string(separator) : std::string()) + names[i];
  return out;
}

std::vector<std::string> concatenated(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

CsvNumberHint orientationHint(Brand brand) {
  switch (brand) {
    case Brand::Abb:
      return CsvNumberHint{"a quaternion component", "0.7071"};
    case Brand::Ur:
      return CsvNumberHint{"an angle in radians", "1.5708"};
    case Brand::Kuka:
    case Brand::Fanuc:
    case Brand::Staubli:
    case Brand::Yaskawa:
      break;
  }
  return CsvNumberHint{"an angle in degrees", "-90.5"};
}

CsvFormat poseFormat(Brand brand) {
  return CsvFormat{"flange pose CSV", flangePoseHeaderExample(brand),
                   "add at least one flange pose, one line per pose"};
}

enum class Kind { kPose, kX, kY, kZ, kOrientation, kIgnored };

class PoseImporter {
 public:
  PoseImporter(std::string source, Brand brand) : source_(std::move(source)), brand_(brand) {}

  PoseImportResult run(std::string_view content) {
    const auto check_header = [this](const CsvHeader& header) { return readHeader(header); };
    const auto on_row = [this](const CsvRow& row) { return readRow(row); };
    if (auto e = readCsv(content, poseFormat(brand_), check_header, on_row))
      return ImportError{source_, e->line, std::move(e->column), std::move(e->message)};
    return std::move(poses_);
  }

 private:
  std::optional<CsvError> readHeader(const CsvHeader& header) {
    const auto sets = orientationSets(brand_);
    const auto present = [&](const std::vector<std::string>& set) {
      std::size_t n = 0;
      for (const auto& c : set)
        if (header.find(c)) ++n;
      return n;
    };

    // The orientation set: the complete one, else the one with most columns present (first on a tie).
    std::size_t chosen = 0;
    std::vector<std::size_t> complete;
    for (std::size_t i = 0; i < sets.size(); ++i) {
      if (present(sets[i]) == sets[i].size()) complete.push_back(i);
      if (present(sets[i]) > present(sets[chosen])) chosen = i;
    }
    if (complete.size() > 1)
      return CsvError{header.line, sets[complete[1]].front(),
                      "the header has both orientation column sets " + joined(sets[complete[0]]) + " and " +
                          joined(sets[complete[1]]) + " of the " + geometry::brandName(brand_) +
                          " convention; keep one set and remove or rename the other"};
    if (complete.size() == 1) chosen = complete.front();

    const std::vector<std::string>& orientation = sets[chosen];
    std::string note;
    if (present(orientation) < orientation.size()) {
      std::vector<std::string> alternatives;
      for (const auto& s : sets)
        alternatives.push_back(joined(s));
      note = "; the " + geometry::brandName(brand_) +
             " convention gives the flange orientation in the columns " + joined(alternatives, " or ") +
             otherConventionsHint(header);
    }
    if (auto e = checkRequiredColumns(header, concatenated(kBaseColumns, orientation),
                                      joined(concatenated(kBaseColumns, orientation)), note))
      return e;

    kinds_.assign(header.names.size(), Kind::kIgnored);
    orientation_index_.assign(header.names.size(), 0);
    const std::array<Kind, 4> base_kinds = {Kind::kPose, Kind::kX, Kind::kY, Kind::kZ};
    for (std::size_t i = 0; i < kBaseColumns.size(); ++i)
      kinds_[*header.find(kBaseColumns[i])] = base_kinds[i];
    for (std::size_t k = 0; k < orientation.size(); ++k) {
      const std::size_t c = *header.find(orientation[k]);
      kinds_[c] = Kind::kOrientation;
      orientation_index_[c] = k;
    }
    names_ = header.names;
    return std::nullopt;
  }

  // Names the other conventions whose orientation columns are all in the header.
  std::string otherConventionsHint(const CsvHeader& header) const {
    std::vector<std::string> others;
    for (Brand b : kBrands) {
      if (b == brand_) continue;
      for (const auto& set : orientationSets(b)) {
        bool all = true;
        for (const auto& c : set)
          all = all && header.find(c).has_value();
        if (all) {
          others.push_back(geometry::brandName(b));
          break;
        }
      }
    }
    if (others.empty()) return {};
    return " (the header has the orientation columns of the " + joined(others, " or ") +
           " convention: if the file was written in that convention, import it with that one)";
  }

  std::optional<CsvError> readRow(const CsvRow& row) {
    FlangePoseRow pose;
    pose.line = row.line;
    std::array<double, 4> o = {0, 0, 0, 0};
    const CsvNumberHint hint = orientationHint(brand_);
    for (std::size_t c = 0; c < row.fields.size(); ++c) {
      if (kinds_[c] == Kind::kIgnored) continue;
      const std::string& v = row.fields[c];
      std::optional<std::string> msg = csvUtf8Error(v);
      if (!msg) {
        switch (kinds_[c]) {
          case Kind::kPose:
            msg = parseCsvPositiveInt(v, pose.pose);
            break;
          case Kind::kX:
            msg = parseCsvDouble(v, pose.position_mm.x());
            break;
          case Kind::kY:
            msg = parseCsvDouble(v, pose.position_mm.y());
            break;
          case Kind::kZ:
            msg = parseCsvDouble(v, pose.position_mm.z());
            break;
          case Kind::kOrientation:
            msg = parseCsvDouble(v, o[orientation_index_[c]], hint);
            break;
          case Kind::kIgnored:
            break;
        }
      }
      if (msg) return CsvError{row.line, names_[c], *msg};
    }

    if (auto e = rotation(o, row.line, pose.R)) return e;

    const auto [it, inserted] = seen_.emplace(pose.pose, row.line);
    if (!inserted)
      return CsvError{row.line, "pose",
                      "pose " + std::to_string(pose.pose) + " is on line " + std::to_string(it->second) +
                          " and again on line " + std::to_string(row.line) +
                          "; renumber or remove one of them"};
    poses_.push_back(std::move(pose));
    return std::nullopt;
  }

  std::optional<CsvError> rotation(const std::array<double, 4>& o, int line, geometry::Mat3& R) const {
    geometry::EulerDeg e;
    e.a = o[0];
    e.b = o[1];
    e.c = o[2];
    switch (brand_) {
      case Brand::Kuka:
        R = geometry::rotationFromKukaAbc(e);
        return std::nullopt;
      case Brand::Fanuc:
        R = geometry::rotationFromFanucWpr(e);
        return std::nullopt;
      case Brand::Yaskawa:
        R = geometry::rotationFromYaskawa(e);
        return std::nullopt;
      case Brand::Staubli:
        R = geometry::rotationFromStaubli(e);
        return std::nullopt;
      case Brand::Ur: {
        const geometry::Vec3 v(o[0], o[1], o[2]);
        // Its length is the rotation angle: one too long to compute (1e200 rad) is no orientation.
        if (!std::isfinite(v.norm()))
          return CsvError{
              line, "rx_rad",
              "the rotation vector rx,ry,rz is too long to compute; its length is the rotation angle "
              "in radians, e.g. 0,0,1.5708 for 90 degrees about z"};
        R = geometry::rotationFromUrRotationVector(v);
        return std::nullopt;
      }
      case Brand::Abb:
        break;
    }
    try {
      R = geometry::rotationFromAbbQuaternion(o);
      return std::nullopt;
    } catch (const std::invalid_argument&) {
      const bool zero = o[0] == 0 && o[1] == 0 && o[2] == 0 && o[3] == 0;
      return CsvError{line, "q1",
                      std::string(zero ? "the quaternion q1,q2,q3,q4 is zero"
                                       : "the quaternion q1,q2,q3,q4 cannot be normalised (its length is "
                                         "too large or too small to compute)") +
                          "; give the orientation as a unit quaternion [w, x, y, z] with q1 = w, e.g. "
                          "1,0,0,0 for no rotation"};
    }
  }

  std::string source_;
  Brand brand_;
  std::vector<std::string> names_;
  std::vector<Kind> kinds_;
  std::vector<std::size_t> orientation_index_;  // per column: which orientation value it holds
  std::vector<FlangePoseRow> poses_;
  std::map<int, int> seen_;  // pose number -> line
};

}  // namespace

std::vector<std::string> flangePoseOrientationColumns(Brand convention) {
  switch (convention) {
    case Brand::Kuka:
      return {"a_deg", "b_deg", "c_deg"};
    case Brand::Abb:
      return {"q1", "q2", "q3", "q4"};
    case Brand::Ur:
      return {"rx_rad", "ry_rad", "rz_rad"};
    case Brand::Staubli:
      return {"rx_deg", "ry_deg", "rz_deg"};
    case Brand::Fanuc:
    case Brand::Yaskawa:
      break;
  }
  return {"w_deg", "p_deg", "r_deg"};
}

std::string flangePoseHeaderExample(Brand convention) {
  return joined(concatenated(kBaseColumns, flangePoseOrientationColumns(convention)));
}

PoseImportResult importFlangePosesCsv(std::istream& in, const std::string& source_name, Brand convention) {
  const std::string source = source_name.empty() ? std::string("<input>") : source_name;
  std::string content;
  if (auto e = readCsvContent(in, content)) return ImportError{source, e->line, e->column, e->message};
  return PoseImporter(source, convention).run(content);
}

PoseImportResult importFlangePosesCsvFile(const std::string& path, Brand convention) {
  const std::string source = csvSourceName(path);
  std::ifstream in;
  if (auto e = openCsvFile(path, "flange pose CSV", in))
    return ImportError{source, e->line, e->column, e->message};
  return importFlangePosesCsv(in, source, convention);
}

}  // namespace wirecal::session
