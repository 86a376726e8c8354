#include "simspark/sexp.h"

#include <catch2/catch.hpp>

#include <random>
#include <string>

using simspark::MessageError;
using simspark::ReadSexps;
using simspark::Sexp;
using simspark::SexpWriter;

namespace {

// The error a message gives, or "" when it reads.
std::string ErrorOf(std::string_view message, const simspark::ReadLimits& limits = {}) {
  try {
    ReadSexps(message, limits);
  } catch (const MessageError& e) {
    return e.what();
  }
  return "";
}

size_t OffsetOf(std::string_view message) {
  try {
    ReadSexps(message);
  } catch (const MessageError& e) {
    return e.offset();
  }
  return std::string::npos;
}

}  // namespace

TEST_CASE("sexp reads SimSpark's percept shapes into lists and atoms", "[simspark][sexp]") {
  const std::string m =
      "(time (now 46.72))(GS (unum 3) (team left) (t 0.00) (pm BeforeKickOff))"
      "(HJ (n hj1) (ax -0.00))";
  const auto items = ReadSexps(m);
  REQUIRE(items.size() == 3);
  CHECK(items[0].head() == "time");
  const Sexp* now = items[0].Find("now");
  REQUIRE(now != nullptr);
  CHECK(now->size() == 2);
  CHECK(simspark::ParseNumber((*now)[1], m, "time") == Approx(46.72));
  CHECK(items[1].Find("pm")->items()[1].text() == "BeforeKickOff");
  CHECK(items[1].Find("unum")->offset() == m.find("(unum"));
  CHECK(items[2].Find("ax")->items()[1].offset() == m.find("-0.00"));
  CHECK(items[1].Find("missing") == nullptr);
}

TEST_CASE("sexp accepts whitespace, empty lists, quoted atoms and trailing NULs", "[simspark][sexp]") {
  const std::string m = std::string(" \t(a ()\r\n(b \"x y\\\")\" c))") + '\0' + '\0';
  const auto items = ReadSexps(m);
  REQUIRE(items.size() == 1);
  const Sexp& a = items[0];
  REQUIRE(a.size() == 3);
  CHECK(a[1].is_list());
  CHECK(a[1].size() == 0);
  CHECK(a[2][1].text() == "x y\")");
  CHECK(a[2][1].quoted());
  CHECK(a[2][2].text() == "c");
  // A quote inside a bare atom is an ordinary byte (SimSpark forwards such say messages).
  CHECK(ReadSexps("(hear 1.00 self ab\"cd)")[0][3].text() == "ab\"cd");
  CHECK(ReadSexps("").empty());
  CHECK(ReadSexps("   ").empty());
}

TEST_CASE("sexp errors name the offending byte and show an excerpt", "[simspark][sexp]") {
  CHECK(OffsetOf("(a b))") == 5);
  CHECK_THAT(ErrorOf("(a b))"), Catch::Contains("')' without a matching '('") &&
                                    Catch::Contains("byte 5") && Catch::Contains("(a b))"));
  // The innermost list still open is the one named.
  CHECK(OffsetOf("(time (now 46.7") == 6);
  CHECK_THAT(ErrorOf("(time (now 46.7"), Catch::Contains("unterminated list: 2 '(' still open"));
  CHECK(OffsetOf("(say \"hello)") == 5);
  CHECK_THAT(ErrorOf("(say \"hello)"), Catch::Contains("unterminated quoted atom"));
  CHECK_THAT(ErrorOf(std::string("(a \x01 b)")),
             Catch::Contains("control byte 0x01") && Catch::Contains("\\x01"));
  CHECK_THAT(ErrorOf(std::string("(a\0b)", 5)), Catch::Contains("control byte 0x00 outside"));
}

TEST_CASE("sexp limits bound depth, item count and atom length", "[simspark][sexp]") {
  simspark::ReadLimits limits;
  limits.max_depth = 8;
  CHECK(ErrorOf(std::string(8, '(') + std::string(8, ')'), limits).empty());
  CHECK_THAT(ErrorOf(std::string(9, '(') + std::string(9, ')'), limits),
             Catch::Contains("nested deeper than 8"));
  // A million open parentheses is refused without recursion (default depth limit).
  CHECK_THAT(ErrorOf(std::string(1'000'000, '(')), Catch::Contains("nested deeper than 256"));
  limits.max_items = 4;
  CHECK(ErrorOf("(a b c)", limits).empty());
  CHECK_THAT(ErrorOf("(a b c d)", limits), Catch::Contains("more than 4 items"));
  limits.max_atom_bytes = 5;
  CHECK(ErrorOf("(abcde)", limits).empty());
  CHECK_THAT(ErrorOf("(abcdef)", limits), Catch::Contains("longer than 5 bytes"));
  CHECK_THAT(ErrorOf("(\"abcdef\")", limits), Catch::Contains("longer than 5 bytes"));
}

TEST_CASE("sexp numbers are finite decimals, errors name the atom", "[simspark][sexp]") {
  const std::string m = "(ax 1.5e2 +3 -0.00 1.2.3 nan inf 0x10 . 7 99)";
  const auto items = ReadSexps(m);
  const Sexp& l = items[0];
  CHECK(simspark::ParseNumber(l[1], m, "x") == 150.0);
  CHECK(simspark::ParseNumber(l[2], m, "x") == 3.0);
  CHECK(simspark::ParseNumber(l[3], m, "x") == 0.0);
  for (size_t i = 4; i <= 8; ++i) {
    try {
      simspark::ParseNumber(l[i], m, "the angle of hj1");
      FAIL("accepted " << l[i].text());
    } catch (const MessageError& e) {
      CHECK(e.offset() == l[i].offset());
      CHECK_THAT(e.what(), Catch::Contains("the angle of hj1: `" + l[i].text() +
                                           "` is not a finite number"));
    }
  }
  CHECK(simspark::ParseInteger(l[9], m, "unum", 1, 11) == 7);
  CHECK_THROWS_WITH(simspark::ParseInteger(l[10], m, "unum", 1, 11),
                    Catch::Contains("unum: `99` is not an integer in 1..11"));
  CHECK_THROWS_WITH(simspark::ParseInteger(l[1], m, "unum", 1, 11),
                    Catch::Contains("is not an integer"));
  CHECK_THROWS_WITH(simspark::ParseNumber(ReadSexps("((a))")[0][0], "", "x"),
                    Catch::Contains("expected a number, found a list"));
}

TEST_CASE("sexp writer prints as SimSpark does and reads back", "[simspark][sexp]") {
  SexpWriter w;
  w.Open("HJ").Open("n").Atom("hj1").Close().Open("ax").Float(-1.234).Close().Close();
  w.Open("GYR").Open("rt").Float(0.005).Float(-0.004).Float(12.345678).Close().Close();
  w.Open("say").Atom("two words").Close();
  CHECK(w.depth() == 0);
  // 0.005 as a float is 0.00499999989: SimSpark prints 0.00.
  CHECK(w.str() == "(HJ (n hj1) (ax -1.23))(GYR (rt 0.00 -0.00 12.35))(say \"two words\")");
  const auto items = ReadSexps(w.str());
  REQUIRE(items.size() == 3);
  CHECK(items[2][1].text() == "two words");
  for (const Sexp& s : items) CHECK(ReadSexps(simspark::ToText(s)).front() == s);
  SexpWriter more(4);
  more.Open().Number(1.0 / 3).Integer(-7).Atom("").Atom("a\"b").Atom("\"q").Close();
  CHECK(more.str() == "(0.3333 -7 \"\" a\"b \"\\\"q\")");
  CHECK(ReadSexps(more.str())[0][4].text() == "\"q");
  CHECK(simspark::IsBareAtom("lae3"));
  CHECK_FALSE(simspark::IsBareAtom("a b"));
  CHECK_FALSE(simspark::IsBareAtom("(x"));
}

TEST_CASE("sexp excerpt escapes bytes and marks cuts", "[simspark][sexp]") {
  CHECK(simspark::Excerpt("abc", 1) == "abc");
  CHECK(simspark::Excerpt(std::string("a\nb"), 0) == "a\\x0ab");
  const std::string long_text(200, 'x');
  const std::string e = simspark::Excerpt(long_text, 100, 40);
  CHECK(e.substr(0, 3) == "...");
  CHECK(e.substr(e.size() - 3) == "...");
  CHECK(e.size() == 46);
}

TEST_CASE("sexp reader survives random bytes and random cuts", "[simspark][sexp]") {
  // Seeded random messages over the grammar's alphabet: each either reads or gives a
  // MessageError whose offset lies inside the message.
  std::mt19937 rng(20261217);
  const std::string alphabet = "()  \"\\ab1.-\n\x01";
  int errors = 0;
  for (int i = 0; i < 5000; ++i) {
    std::string m(rng() % 64, ' ');
    for (char& c : m) c = alphabet[rng() % alphabet.size()];
    try {
      const auto items = ReadSexps(m);
      for (const Sexp& s : items) CHECK(ReadSexps(simspark::ToText(s)).front() == s);
    } catch (const MessageError& e) {
      ++errors;
      CHECK(e.offset() <= m.size());
    }
  }
  CHECK(errors > 1000);  // most random messages are malformed
}
