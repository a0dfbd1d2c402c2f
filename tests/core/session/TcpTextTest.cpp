// The TCP text an operator types or pastes, in the notations of their locale: decimal commas are read
// where nothing else can be meant and refused with a reason where they could also separate numbers.

#include <catch2/catch.hpp>

#include "session/TcpText.h"

using namespace wirecal::session;
using wirecal::geometry::Vec3;

namespace {

const Vec3 kWant(1295.78, -46.49, 1042.74);

void checkReads(const std::string& text, const Vec3& want = kWant) {
  INFO("text: '" << text << "'");
  const TcpParse p = parseTcp(text);
  INFO("error: " << p.message);
  REQUIRE(p.value);
  CHECK((*p.value - want).norm() < 1e-9);
  CHECK(p.error == TcpTextError::None);
  CHECK(p.message.empty());
  CHECK(parseTcpText(text) == p.value);
}

void checkRefused(const std::string& text, TcpTextError why) {
  INFO("text: '" << text << "'");
  const TcpParse p = parseTcp(text);
  CHECK_FALSE(p.value);
  CHECK(p.error == why);
  CHECK_FALSE(parseTcpText(text));
  // The reason names the accepted formats, so that the operator can retype it.
  CHECK_THAT(p.message, Catch::Contains("X 1295.78 Y -46.49 Z 1042.74") &&
                            Catch::Contains("X 1295,78 Y -46,49 Z 1042,74") && Catch::Contains("tabs"));
}

}  // namespace

TEST_CASE("German decimal commas after labels are read, not cut at the comma", "[session][tcp]") {
  // The old parser read (1295, -46, 1042) here.
  checkReads("X 1295,78 Y -46,49 Z 1042,74");
  checkReads("x: 1295,78 y: -46,49 z: 1042,74");
  checkReads("X=1295,78 Y=-46,49 Z=1042,74 A=10,5 B=20 C=30");
  checkReads("X 1295,78; Y -46,49; Z 1042,74");
  checkReads("X 1295,78, Y -46,49, Z 1042,74");  // a comma and a blank after a number separate
  checkReads("X +1295,780 Y -46,490 Z +1042,740");
  checkReads("X 1295,78 Y -46.49 Z 1042,74");  // each number is unambiguous on its own
}

TEST_CASE("German spreadsheet cells with decimal commas are read", "[session][tcp]") {
  checkReads("1295,78\t-46,49\t1042,74");
  checkReads("1295,78\t-46,49\t1042,74\t10,5\t0\t0");  // orientation cells follow
  checkReads("1295,78;-46,49;1042,74");
  checkReads("1295,78; -46,49; 1042,74\n");
  checkReads("\t1295,78\t-46,49\t1042,74\t");
  checkReads("1295.78\t-46,49\t1042.74");  // cells typed in two locales
}

TEST_CASE("A decimal comma that could also separate numbers is refused, never guessed", "[session][tcp]") {
  // The old parser read (1295, 78, -46) here: it took the commas for separators.
  checkRefused("1295,78 -46,49 1042,74", TcpTextError::AmbiguousComma);
  checkRefused("[1295,78, -46,49, 1042,74]", TcpTextError::AmbiguousComma);
  checkRefused("1295,78 -46.49 1042.74", TcpTextError::AmbiguousComma);
  checkRefused("1295,78\t-46,49 1042,74", TcpTextError::AmbiguousComma);  // two numbers in one cell
}

TEST_CASE("Numbers with thousands separators or two decimal points are refused", "[session][tcp]") {
  checkRefused("1,295.78 -46.49 1,042.74", TcpTextError::NotANumber);
  checkRefused("1,295.78\t-46.49\t1,042.74", TcpTextError::NotANumber);
  checkRefused("X 1,295.78 Y -46.49 Z 1,042.74", TcpTextError::NotANumber);
  checkRefused("X 1.295,78 Y -46,49 Z 1.042,74", TcpTextError::NotANumber);  // German thousands
  checkRefused("1.2.3 4 5", TcpTextError::NotANumber);
  checkRefused("X 1e999 Y 2 Z 3", TcpTextError::NotANumber);
}

TEST_CASE("Points, lists and blanks read as before", "[session][tcp]") {
  for (const std::string t :
       {"X 1295.78 Y -46.49 Z 1042.74", "x: 1295.78, y: -46.49, z: 1042.74",
        "X=1295.78 Y=-46.49 Z=1042.74 A=10 B=20 C=30", "[1295.78, -46.49, 1042.74]",
        "1295.78\t-46.49\t1042.74", "1295.78 -46.49 1042.74", "[[1295.78,-46.49,1042.74],[1,0,0,0]]",
        "[1295.78,46.49,1042.74]", "1295.78, -46.49, 1042.74", "(1295.78; -46.49; 1042.74)"})
    checkReads(t, t == "[1295.78,46.49,1042.74]" ? Vec3(1295.78, 46.49, 1042.74) : kWant);
  checkReads("1200, 0, 300", Vec3(1200, 0, 300));
  checkReads("1200,0,300", Vec3(1200, 0, 300));  // several commas in a row can only separate
  checkReads("-1200,0,300e0", Vec3(-1200, 0, 300));
  checkReads("1.2e3 .5 -7.", Vec3(1200, 0.5, -7));
}

TEST_CASE("Text that is not a position is refused with its reason", "[session][tcp]") {
  checkRefused("", TcpTextError::Empty);
  checkRefused("  \t ", TcpTextError::Empty);
  checkRefused("1295.78 -46.49", TcpTextError::TooFewNumbers);
  checkRefused("1295,78\t-46,49", TcpTextError::TooFewNumbers);
  checkRefused("hello 1 2 3", TcpTextError::NotAPosition);
  checkRefused("X 1295,78 Y -46,49", TcpTextError::NotAPosition);  // no Z
  checkRefused("1 2 e", TcpTextError::NotANumber);
  checkRefused("1 2 3-4", TcpTextError::NotANumber);
  checkRefused(std::string(kMaxTcpTextLength + 1, '1'), TcpTextError::TooLong);
  CHECK(tcpTextErrorMessage(TcpTextError::None).empty());
}
