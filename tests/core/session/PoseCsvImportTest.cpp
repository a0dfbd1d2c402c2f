#include <catch2/catch.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <variant>
#include <vector>

#include "session/PoseCsvImport.h"
#include "support/TempDir.h"

using wirecal::geometry::Brand;
using wirecal::geometry::brandName;
using wirecal::geometry::Mat3;
using wirecal::geometry::Vec3;
using wirecal::session::flangePoseHeaderExample;
using wirecal::session::flangePoseOrientationColumns;
using wirecal::session::FlangePoseRow;
using wirecal::session::ImportError;
using wirecal::session::importFlangePosesCsv;
using wirecal::session::importFlangePosesCsvFile;
using wirecal::session::PoseImportResult;
using wirecal::testing::TempFile;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::array<Brand, 6> kAllBrands = {Brand::Kuka, Brand::Abb,     Brand::Fanuc,
                                             Brand::Ur,   Brand::Staubli, Brand::Yaskawa};

double rad(double deg) {
  return deg * kPi / 180.0;
}

Mat3 aa(double angle_rad, const Vec3& axis) {
  return Eigen::AngleAxisd(angle_rad, axis.normalized()).toRotationMatrix();
}

// Shortest text that reads back to the same double, independent of the locale.
std::string num(double v) {
  std::array<char, 64> buf{};
  const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  REQUIRE(ec == std::errc());
  return std::string(buf.data(), ptr);
}

// One flange pose with its rotation built independently of geometry/Conventions.h, and the values of
// the orientation columns that describe it in one convention.
struct Case {
  int pose = 0;
  Vec3 position_mm = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  std::vector<std::string> orientation;  // the values, in the order of flangePoseOrientationColumns
};

// Euler-angle triples in degrees (first, second, third angle of the brand's naming).
const std::vector<std::array<double, 3>> kAngles = {{0, 0, 0},          {30, 0, 0},
                                                    {0, 45, 0},         {0, 0, -60},
                                                    {10, 20, 30},       {-170.5, 35.25, 120},
                                                    {179, -89.5, -179}, {45, 90, 10},
                                                    {-90, -90, 90},     {12.5, -33.75, 177.125}};

// Builds the cases for one convention from the angle triples (or axis-angle pairs for ABB and UR).
std::vector<Case> casesFor(Brand brand) {
  std::vector<Case> cases;
  int number = 0;
  for (const auto& t : kAngles) {
    Case c;
    c.pose = ++number;
    c.position_mm = Vec3(1000.0 + 10.5 * number, -250.25 * number, 500.0 - 3.125 * number);
    const Vec3 X = Vec3::UnitX(), Y = Vec3::UnitY(), Z = Vec3::UnitZ();
    switch (brand) {
      case Brand::Kuka:  // A about Z, then B about Y, then C about X: Rz(A) Ry(B) Rx(C)
        c.R = aa(rad(t[0]), Z) * aa(rad(t[1]), Y) * aa(rad(t[2]), X);
        c.orientation = {num(t[0]), num(t[1]), num(t[2])};
        break;
      case Brand::Fanuc:  // W about X, P about Y, R about Z, fixed axes: Rz(R) Ry(P) Rx(W)
      case Brand::Yaskawa:
        c.R = aa(rad(t[2]), Z) * aa(rad(t[1]), Y) * aa(rad(t[0]), X);
        c.orientation = {num(t[0]), num(t[1]), num(t[2])};
        break;
      case Brand::Staubli:  // intrinsic X Y' Z': Rx(Rx) Ry(Ry) Rz(Rz)
        c.R = aa(rad(t[0]), X) * aa(rad(t[1]), Y) * aa(rad(t[2]), Z);
        c.orientation = {num(t[0]), num(t[1]), num(t[2])};
        break;
      case Brand::Abb:
      case Brand::Ur: {
        // The triple as an axis (not normalised) and an angle from it.
        Vec3 axis(t[0], t[1], t[2]);
        if (axis.norm() == 0) axis = Vec3(0.3, -0.4, 0.5);
        const double angle = rad(std::fmod(std::abs(t[0]) + std::abs(t[1]) + std::abs(t[2]) + 7.0, 360.0));
        const Eigen::AngleAxisd rotation(angle, axis.normalized());
        c.R = rotation.toRotationMatrix();
        if (brand == Brand::Abb) {
          const Eigen::Quaterniond q(rotation);
          c.orientation = {num(q.w()), num(q.x()), num(q.y()), num(q.z())};
        } else {
          // UR: axis * angle; the angle may exceed pi (still the same rotation).
          const Vec3 rv = rotation.axis() * rotation.angle();
          c.orientation = {num(rv.x()), num(rv.y()), num(rv.z())};
        }
        break;
      }
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<std::string> headerFor(Brand brand) {
  std::vector<std::string> h = {"pose", "x_mm", "y_mm", "z_mm"};
  for (const auto& c : flangePoseOrientationColumns(brand))
    h.push_back(c);
  return h;
}

std::vector<std::string> valuesOf(const Case& c) {
  std::vector<std::string> v = {std::to_string(c.pose), num(c.position_mm.x()), num(c.position_mm.y()),
                                num(c.position_mm.z())};
  for (const auto& o : c.orientation)
    v.push_back(o);
  return v;
}

std::string joinComma(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i)
    out += (i ? "," : "") + fields[i];
  return out;
}

// The CSV of the cases, columns in the order `perm` (perm[i]: index into the default header).
std::string csvFor(const std::vector<std::string>& header, const std::vector<Case>& cases,
                   const std::vector<std::size_t>& perm = {}) {
  const auto order = [&](const std::vector<std::string>& fields) {
    if (perm.empty()) return fields;
    std::vector<std::string> out;
    for (std::size_t i : perm)
      out.push_back(fields.at(i));
    return out;
  };
  std::string text = joinComma(order(header)) + "\n";
  for (const auto& c : cases)
    text += joinComma(order(valuesOf(c))) + "\n";
  return text;
}

PoseImportResult parse(const std::string& text, Brand brand, const std::string& source = "poses.csv") {
  std::istringstream in(text);
  return importFlangePosesCsv(in, source, brand);
}

std::vector<FlangePoseRow> expectPoses(const PoseImportResult& r) {
  if (const auto* e = std::get_if<ImportError>(&r)) FAIL("unexpected import error: " << e->toString());
  return std::get<std::vector<FlangePoseRow>>(r);
}

std::vector<FlangePoseRow> expectPoses(const std::string& text, Brand brand) {
  return expectPoses(parse(text, brand));
}

ImportError expectError(const std::string& text, Brand brand) {
  const PoseImportResult r = parse(text, brand);
  if (std::holds_alternative<std::vector<FlangePoseRow>>(r))
    FAIL("accepted, but should be rejected (" << brandName(brand) << "):\n" << text);
  return std::get<ImportError>(r);
}

// The error is on `line`, about `column`, and its message contains every fragment.
void checkError(const ImportError& e, int line, const std::string& column,
                const std::vector<std::string>& fragments = {}) {
  INFO("error: " << e.toString());
  CHECK(e.source == "poses.csv");
  CHECK(e.line == line);
  CHECK(e.column == column);
  CHECK_FALSE(e.message.empty());
  for (const auto& f : fragments)
    CHECK_THAT(e.message, Catch::Contains(f));
}

void checkPoses(const std::vector<FlangePoseRow>& rows, const std::vector<Case>& cases, int first_line) {
  REQUIRE(rows.size() == cases.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO("pose " << cases[i].pose);
    CHECK(rows[i].pose == cases[i].pose);
    CHECK(rows[i].line == first_line + static_cast<int>(i));
    CHECK(rows[i].position_mm == cases[i].position_mm);
    CHECK((rows[i].R - cases[i].R).cwiseAbs().maxCoeff() < 1e-9);
  }
}

const std::string kKukaHeader = "pose,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg\n";

}  // namespace

// ---- conventions --------------------------------------------------------------------------------------

TEST_CASE("flange poses of every convention import to the rotations they describe", "[posecsv]") {
  for (Brand brand : kAllBrands) {
    INFO("convention " << brandName(brand));
    const auto cases = casesFor(brand);
    checkPoses(expectPoses(csvFor(headerFor(brand), cases), brand), cases, 2);
  }
}

TEST_CASE("the orientation columns and header of each convention follow the contract", "[posecsv]") {
  using V = std::vector<std::string>;
  CHECK(flangePoseOrientationColumns(Brand::Kuka) == V{"a_deg", "b_deg", "c_deg"});
  CHECK(flangePoseOrientationColumns(Brand::Fanuc) == V{"w_deg", "p_deg", "r_deg"});
  CHECK(flangePoseOrientationColumns(Brand::Yaskawa) == V{"w_deg", "p_deg", "r_deg"});
  CHECK(flangePoseOrientationColumns(Brand::Abb) == V{"q1", "q2", "q3", "q4"});
  CHECK(flangePoseOrientationColumns(Brand::Ur) == V{"rx_rad", "ry_rad", "rz_rad"});
  CHECK(flangePoseOrientationColumns(Brand::Staubli) == V{"rx_deg", "ry_deg", "rz_deg"});
  CHECK(flangePoseHeaderExample(Brand::Kuka) == "pose,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg");
  CHECK(flangePoseHeaderExample(Brand::Abb) == "pose,x_mm,y_mm,z_mm,q1,q2,q3,q4");
}

TEST_CASE("known single rotations per convention", "[posecsv]") {
  const auto R = [](const std::string& text, Brand brand) {
    const auto rows = expectPoses(text, brand);
    REQUIRE(rows.size() == 1);
    return rows[0].R;
  };
  const auto near = [](const Mat3& a, const Mat3& b) { return (a - b).cwiseAbs().maxCoeff() < 1e-12; };
  const Mat3 rz90 = aa(kPi / 2, Vec3::UnitZ());
  const Mat3 rx90 = aa(kPi / 2, Vec3::UnitX());
  // KUKA A is about Z, C about X.
  CHECK(near(R(kKukaHeader + "1,0,0,0,90,0,0\n", Brand::Kuka), rz90));
  CHECK(near(R(kKukaHeader + "1,0,0,0,0,0,90\n", Brand::Kuka), rx90));
  // FANUC W is about X, R about Z.
  CHECK(near(R("pose,x_mm,y_mm,z_mm,w_deg,p_deg,r_deg\n1,0,0,0,90,0,0\n", Brand::Fanuc), rx90));
  CHECK(near(R("pose,x_mm,y_mm,z_mm,w_deg,p_deg,r_deg\n1,0,0,0,0,0,90\n", Brand::Fanuc), rz90));
  // ABB q1 is w.
  const double h = std::sqrt(0.5);
  CHECK(near(R("pose,x_mm,y_mm,z_mm,q1,q2,q3,q4\n1,0,0,0," + num(h) + ",0,0," + num(h) + "\n", Brand::Abb),
             rz90));
  CHECK(near(R("pose,x_mm,y_mm,z_mm,q1,q2,q3,q4\n1,0,0,0,1,0,0,0\n", Brand::Abb), Mat3::Identity()));
  // UR: radians.
  CHECK(near(R("pose,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad\n1,0,0,0,0,0," + num(kPi / 2) + "\n", Brand::Ur),
             rz90));
  // Staubli Rx about X.
  CHECK(near(R("pose,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg\n1,0,0,0,90,0,0\n", Brand::Staubli), rx90));
}

TEST_CASE("UR positions are millimetres, only the rotation vector is in radians", "[posecsv]") {
  const auto rows = expectPoses(
      "pose,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad\n"
      "1,1234.5,-456.25,789,0,0,0\n"
      "2,0.5,0,-0.001,3.14159,0,0\n",
      Brand::Ur);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].position_mm == Vec3(1234.5, -456.25, 789));
  CHECK(rows[1].position_mm == Vec3(0.5, 0, -0.001));
  CHECK((rows[1].R - aa(3.14159, Vec3::UnitX())).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("ABB quaternions need not be normalised and either sign is the same rotation", "[posecsv]") {
  const auto cases = casesFor(Brand::Abb);
  std::string scaled = "pose,x_mm,y_mm,z_mm,q1,q2,q3,q4\n";
  std::string negated = scaled;
  for (const auto& c : cases) {
    std::vector<std::string> s = {std::to_string(c.pose), num(c.position_mm.x()), num(c.position_mm.y()),
                                  num(c.position_mm.z())};
    std::vector<std::string> n = s;
    for (const auto& o : c.orientation) {
      double v = 0;
      REQUIRE(std::from_chars(o.data(), o.data() + o.size(), v).ec == std::errc());
      s.push_back(num(2.5 * v));
      n.push_back(num(-v));
    }
    scaled += joinComma(s) + "\n";
    negated += joinComma(n) + "\n";
  }
  checkPoses(expectPoses(scaled, Brand::Abb), cases, 2);
  checkPoses(expectPoses(negated, Brand::Abb), cases, 2);
}

// ---- format tolerance ---------------------------------------------------------------------------------

TEST_CASE("pose column order does not matter and unknown columns are ignored", "[posecsv]") {
  for (Brand brand : kAllBrands) {
    INFO("convention " << brandName(brand));
    const auto cases = casesFor(brand);
    const auto header = headerFor(brand);
    const std::vector<std::vector<std::size_t>> perms =
        header.size() == 7
            ? std::vector<std::vector<std::size_t>>{{6, 5, 4, 3, 2, 1, 0},
                                                    {4, 0, 5, 1, 6, 2, 3},
                                                    {1, 2, 3, 4, 5, 6, 0}}
            : std::vector<std::vector<std::size_t>>{
                  {7, 6, 5, 4, 3, 2, 1, 0}, {4, 0, 5, 1, 6, 2, 7, 3}, {1, 2, 3, 7, 4, 5, 6, 0}};
    for (const auto& perm : perms) {
      const std::string text = csvFor(header, cases, perm);
      INFO("header: " << text.substr(0, text.find('\n')));
      checkPoses(expectPoses(text, brand), cases, 2);
    }
  }

  SECTION("unknown columns, even with values that are not numbers or not UTF-8") {
    const auto rows = expectPoses(
        "note,pose,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,joint1_deg,w_deg,q1\n"
        "first,1,1,2,3,90,0,0,-12.5,x,\n"
        "S\xFC"
        "d,2,4,5,6,0,0,90,,\"a, b\",oops\n",
        Brand::Kuka);
    REQUIRE(rows.size() == 2);
    CHECK(rows[0].position_mm == Vec3(1, 2, 3));
    CHECK((rows[0].R - aa(kPi / 2, Vec3::UnitZ())).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(rows[1].pose == 2);
    CHECK((rows[1].R - aa(kPi / 2, Vec3::UnitX())).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("yaskawa accepts w_deg,p_deg,r_deg and rx_deg,ry_deg,rz_deg", "[posecsv]") {
  const auto cases = casesFor(Brand::Yaskawa);
  const std::vector<std::string> wpr = {"pose", "x_mm", "y_mm", "z_mm", "w_deg", "p_deg", "r_deg"};
  const std::vector<std::string> rxyz = {"pose", "x_mm", "y_mm", "z_mm", "rx_deg", "ry_deg", "rz_deg"};
  checkPoses(expectPoses(csvFor(wpr, cases), Brand::Yaskawa), cases, 2);
  checkPoses(expectPoses(csvFor(rxyz, cases), Brand::Yaskawa), cases, 2);
  checkPoses(expectPoses(csvFor(rxyz, cases, {6, 5, 4, 3, 2, 1, 0}), Brand::Yaskawa), cases, 2);

  SECTION("an incomplete second set is ignored") {
    const auto rows =
        expectPoses("pose,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,w_deg\n1,0,0,0,90,0,0,0\n", Brand::Yaskawa);
    REQUIRE(rows.size() == 1);
    CHECK((rows[0].R - aa(kPi / 2, Vec3::UnitX())).cwiseAbs().maxCoeff() < 1e-12);
  }
  SECTION("both complete sets: ambiguous, an error") {
    const ImportError e = expectError(
        "pose,x_mm,y_mm,z_mm,w_deg,p_deg,r_deg,rx_deg,ry_deg,rz_deg\n1,0,0,0,1,2,3,1,2,3\n", Brand::Yaskawa);
    checkError(e, 1, "rx_deg", {"both", "w_deg,p_deg,r_deg", "rx_deg,ry_deg,rz_deg", "yaskawa"});
  }
  SECTION("neither set complete: the error names both and the fuller set's missing columns") {
    checkError(expectError("pose,x_mm,y_mm,z_mm,w_deg,p_deg\n1,0,0,0,1,2\n", Brand::Yaskawa), 1, "r_deg",
               {"'r_deg'", "yaskawa", "w_deg,p_deg,r_deg or rx_deg,ry_deg,rz_deg"});
    checkError(expectError("pose,x_mm,y_mm,z_mm,rx_deg,rz_deg,w_deg\n1,0,0,0,1,2,3\n", Brand::Yaskawa), 1,
               "ry_deg", {"'ry_deg'", "yaskawa"});
    checkError(expectError("pose,x_mm,y_mm,z_mm\n1,0,0,0\n", Brand::Yaskawa), 1, "w_deg",
               {"'w_deg', 'p_deg', 'r_deg'", "yaskawa", "w_deg,p_deg,r_deg or rx_deg,ry_deg,rz_deg"});
  }
  SECTION("fanuc does not take the rx_deg spelling") {
    checkError(expectError(csvFor(rxyz, cases), Brand::Fanuc), 1, "w_deg",
               {"'w_deg', 'p_deg', 'r_deg'", "fanuc", "staubli or yaskawa"});
  }
}

TEST_CASE("pose files: comments, blank lines, CRLF, BOM, quotes and spaces", "[posecsv]") {
  const auto rows = expectPoses(
      "\xEF\xBB\xBF# flange poses, KUKA\r\n"
      "\r\n"
      " pose , x_mm,y_mm ,z_mm,a_deg,b_deg,c_deg\r\n"
      "# first\r\n"
      "  7 , 1.5 ,\"2\",3,90,0,0\r\n"
      "\r\n"
      "+3,-1e3,.5,0,0,0,90",
      Brand::Kuka);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].pose == 7);
  CHECK(rows[0].line == 5);
  CHECK(rows[0].position_mm == Vec3(1.5, 2, 3));
  CHECK(rows[1].pose == 3);
  CHECK(rows[1].line == 7);
  CHECK(rows[1].position_mm == Vec3(-1000, 0.5, 0));
}

// ---- errors -------------------------------------------------------------------------------------------

TEST_CASE("pose error: orientation columns of the convention missing", "[posecsv][error]") {
  for (Brand brand : kAllBrands) {
    const auto columns = flangePoseOrientationColumns(brand);
    INFO("convention " << brandName(brand));
    SECTION("all of them, " + brandName(brand)) {
      const ImportError e = expectError("# c\npose,x_mm,y_mm,z_mm,other\n1,0,0,0,0\n", brand);
      std::string listed;
      for (std::size_t i = 0; i < columns.size(); ++i)
        listed += (i ? "', '" : "'") + columns[i];
      listed += "'";
      checkError(e, 2, columns.front(), {listed, "the " + brandName(brand) + " convention"});
    }
    SECTION("the last one, " + brandName(brand)) {
      std::string header = "pose,x_mm,y_mm,z_mm";
      std::string row = "1,0,0,0";
      for (std::size_t i = 0; i + 1 < columns.size(); ++i) {
        header += "," + columns[i];
        row += ",0";
      }
      const ImportError e = expectError(header + "\n" + row + "\n", brand);
      checkError(e, 1, columns.back(),
                 {"no required column '" + columns.back() + "'", "the " + brandName(brand) + " convention",
                  flangePoseHeaderExample(brand)});
    }
  }
}

TEST_CASE("pose error: a file written in another convention says so", "[posecsv][error]") {
  const auto cases = casesFor(Brand::Kuka);
  const ImportError e = expectError(csvFor(headerFor(Brand::Kuka), cases), Brand::Abb);
  checkError(e, 1, "q1", {"'q1', 'q2', 'q3', 'q4'", "abb convention", "kuka convention"});
}

TEST_CASE("pose error: base columns missing or named with another case", "[posecsv][error]") {
  checkError(expectError("x_mm,y_mm,z_mm,a_deg,b_deg,c_deg\n0,0,0,0,0,0\n", Brand::Kuka), 1, "pose",
             {"'pose'", "pose,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg"});
  checkError(expectError("pose,X_mm,y_mm,z_mm,a_deg,b_deg,c_deg\n1,0,0,0,0,0,0\n", Brand::Kuka), 1, "x_mm",
             {"'X_mm'", "case-sensitive"});
  checkError(expectError("pose,x_mm,y_mm,z_mm,A_deg,b_deg,c_deg\n1,0,0,0,0,0,0\n", Brand::Kuka), 1, "a_deg",
             {"'A_deg'", "case-sensitive", "kuka"});
  // Positions in metres are not millimetres.
  checkError(expectError("pose,x_m,y_m,z_m,rx_rad,ry_rad,rz_rad\n1,0,0,0,0,0,0\n", Brand::Ur), 1, "x_mm",
             {"'x_mm', 'y_mm', 'z_mm'"});
}

TEST_CASE("pose error: header problems of the CSV dialect", "[posecsv][error]") {
  checkError(expectError("pose,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,x_mm\n1,0,0,0,0,0,0,0\n", Brand::Kuka), 1,
             "x_mm", {"twice", "columns 2 and 8"});
  checkError(expectError("pose,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,\n1,0,0,0,0,0,0,\n", Brand::Kuka), 1, "",
             {"column 8", "no name"});
}

TEST_CASE("pose error: every numeric column names itself", "[posecsv][error]") {
  for (Brand brand : kAllBrands) {
    const auto header = headerFor(brand);
    for (std::size_t c = 0; c < header.size(); ++c) {
      std::vector<std::string> row(header.size(), "0");
      row[0] = "2";
      if (brand == Brand::Abb) row[4] = "1";
      row[c] = "12abc";
      INFO("convention " << brandName(brand) << ", column " << header[c]);
      const std::string good = brand == Brand::Abb ? "1,0,0,0,1,0,0,0" : "1,0,0,0,0,0,0";
      const ImportError e =
          expectError("# c\n" + joinComma(header) + "\n" + good + "\n\n" + joinComma(row) + "\n", brand);
      checkError(e, 5, header[c], {"\"12abc\""});
    }
  }
}

TEST_CASE("pose error: values", "[posecsv][error]") {
  const auto row = [](const std::string& fields) { return kKukaHeader + "1,0,0,0,0,0,0\n" + fields + "\n"; };
  SECTION("the pose number is a positive whole number") {
    checkError(expectError(row("0,0,0,0,0,0,0"), Brand::Kuka), 3, "pose", {"not positive"});
    checkError(expectError(row("-2,0,0,0,0,0,0"), Brand::Kuka), 3, "pose", {"not positive"});
    checkError(expectError(row("2.5,0,0,0,0,0,0"), Brand::Kuka), 3, "pose", {"not a whole number"});
    checkError(expectError(row(",0,0,0,0,0,0"), Brand::Kuka), 3, "pose", {"empty"});
    checkError(expectError(row("P2,0,0,0,0,0,0"), Brand::Kuka), 3, "pose", {"\"P2\" is not a number"});
  }
  SECTION("positions and angles are finite numbers") {
    checkError(expectError(row("2,nan,0,0,0,0,0"), Brand::Kuka), 3, "x_mm", {"\"nan\""});
    checkError(expectError(row("2,0,0,1e999,0,0,0"), Brand::Kuka), 3, "z_mm", {"out of range"});
    checkError(expectError(row("2,0,0,0,inf,0,0"), Brand::Kuka), 3, "a_deg", {"\"inf\""});
    checkError(expectError(row("2,0,0,0,0,,0"), Brand::Kuka), 3, "b_deg", {"empty", "degrees"});
    checkError(expectError(row("2,0,0,0,0,0,\"1,5\""), Brand::Kuka), 3, "c_deg", {"\"1,5\" is not a number"});
    checkError(expectError("pose,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad\n1,0,0,0,,0,0\n", Brand::Ur), 2,
               "rx_rad", {"empty", "radians"});
    checkError(expectError("pose,x_mm,y_mm,z_mm,q1,q2,q3,q4\n1,0,0,0,1,0,0,\n", Brand::Abb), 2, "q4",
               {"empty", "quaternion"});
    // A rotation vector whose length overflows gave a rotation of NaNs (found by fuzzing).
    checkError(expectError("pose,x_mm,y_mm,z_mm,rx_rad,ry_rad,rz_rad\n1,1500,-250,100,0.04,0.19,0.1e308\n",
                           Brand::Ur),
               2, "rx_rad", {"too long", "radians"});
  }
  SECTION("the first bad column of a line is reported") {
    checkError(expectError(row("2,0,abc,0,0,xyz,0"), Brand::Kuka), 3, "y_mm", {"\"abc\""});
  }
  SECTION("values that are not UTF-8") {
    checkError(expectError(row("2,0,0,0,0,0,9\xB0"), Brand::Kuka), 3, "c_deg", {"UTF-8"});
  }
}

TEST_CASE("pose error: the wrong number of fields and broken quotes", "[posecsv][error]") {
  checkError(expectError(kKukaHeader + "1,0,0,0,0,0,0\n2,0,0,0,0,0\n", Brand::Kuka), 3, "c_deg",
             {"6 fields", "7 columns"});
  checkError(expectError(kKukaHeader + "1,0,0,0,0,0,0,0\n", Brand::Kuka), 2, "", {"8 fields"});
  checkError(expectError(kKukaHeader + "1,0,0,0,\"0,0,0\n", Brand::Kuka), 2, "a_deg", {"closing quote"});
}

TEST_CASE("pose error: a duplicate pose number names both lines", "[posecsv][error]") {
  const ImportError e = expectError("# c\n" + kKukaHeader +
                                        "1,0,0,0,0,0,0\n"
                                        "2,0,0,0,0,0,0\n"
                                        "\n"
                                        "3,0,0,0,0,0,0\n"
                                        "02,5,5,5,0,0,0\n",
                                    Brand::Kuka);
  checkError(e, 7, "pose", {"pose 2", "line 4", "line 7"});
}

TEST_CASE("pose error: a zero or unusable ABB quaternion", "[posecsv][error]") {
  const std::string header = "pose,x_mm,y_mm,z_mm,q1,q2,q3,q4\n";
  SECTION("zero") {
    const ImportError e = expectError(header + "1,0,0,0,1,0,0,0\n# c\n2,10,20,30,0,0,0,0\n", Brand::Abb);
    checkError(e, 4, "q1", {"quaternion", "zero", "q1 = w"});
    CHECK_THAT(e.toString(), Catch::StartsWith("poses.csv:4: column 'q1': "));
  }
  SECTION("zero with signs and in another column order") {
    checkError(expectError("q4,q3,q2,q1,pose,x_mm,y_mm,z_mm\n-0,0.0,0e5,-0.0,1,0,0,0\n", Brand::Abb), 2, "q1",
               {"zero"});
  }
  SECTION("too large to normalise") {
    checkError(expectError(header + "1,0,0,0,1e300,1e300,0,0\n", Brand::Abb), 2, "q1",
               {"cannot be normalised"});
  }
}

TEST_CASE("pose error: empty input, no header, no rows", "[posecsv][error]") {
  for (const std::string text : {"", "\n", " \r\n", "\xEF\xBB\xBF"}) {
    const ImportError e = expectError(text, Brand::Kuka);
    checkError(e, 0, "", {"empty", "flange pose CSV", "pose,x_mm,y_mm,z_mm,a_deg,b_deg,c_deg"});
  }
  checkError(expectError("# only\n# comments\n", Brand::Abb), 0, "",
             {"no header line", "pose,x_mm,y_mm,z_mm,q1,q2,q3,q4"});
  checkError(expectError("# c\n" + kKukaHeader + "# none yet\n\n", Brand::Kuka), 0, "",
             {"no data rows after the header on line 2", "flange pose"});
  // A header error comes before the missing rows.
  checkError(expectError("pose,x_mm\n", Brand::Kuka), 1, "y_mm");
}

TEST_CASE("pose file import: source name and unreadable paths", "[posecsv][file]") {
  SECTION("a good file") {
    const TempFile f("good.csv", "\xEF\xBB\xBFq1,q2,q3,q4,pose,x_mm,y_mm,z_mm\r\n1,0,0,0,4,1,2,3\r\n");
    const auto rows = expectPoses(importFlangePosesCsvFile(f.path(), Brand::Abb));
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].pose == 4);
    CHECK(rows[0].line == 2);
    CHECK(rows[0].position_mm == Vec3(1, 2, 3));
    CHECK(rows[0].R == Mat3::Identity());
  }
  SECTION("errors name the file") {
    const TempFile f("dup.csv", kKukaHeader + "1,0,0,0,0,0,0\n1,0,0,0,0,0,0\n");
    const PoseImportResult r = importFlangePosesCsvFile(f.path(), Brand::Kuka);
    REQUIRE(std::holds_alternative<ImportError>(r));
    CHECK_THAT(std::get<ImportError>(r).toString(), Catch::StartsWith(f.fileName() + ":3: column 'pose': "));
  }
  SECTION("a file that does not exist, a folder") {
    const std::string path = (std::filesystem::temp_directory_path() / "wirecal_no_such_poses.csv").string();
    const PoseImportResult r = importFlangePosesCsvFile(path, Brand::Kuka);
    REQUIRE(std::holds_alternative<ImportError>(r));
    CHECK(std::get<ImportError>(r).source == "wirecal_no_such_poses.csv");
    CHECK(std::get<ImportError>(r).line == 0);
    CHECK_THAT(std::get<ImportError>(r).message, Catch::Contains("does not exist") && Catch::Contains(path));

    const PoseImportResult d =
        importFlangePosesCsvFile(std::filesystem::temp_directory_path().string(), Brand::Kuka);
    REQUIRE(std::holds_alternative<ImportError>(d));
    CHECK_THAT(std::get<ImportError>(d).message,
               Catch::Contains("folder") && Catch::Contains("flange pose CSV"));
  }
  SECTION("an unnamed stream") {
    std::istringstream in("");
    const PoseImportResult r = importFlangePosesCsv(in, "", Brand::Kuka);
    REQUIRE(std::holds_alternative<ImportError>(r));
    CHECK(std::get<ImportError>(r).source == "<input>");
  }
}
