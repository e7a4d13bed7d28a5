// The shared foundations of bad-input handling: the one text reader (io/text_lines.hpp), the
// message format (core/error.hpp) and human-readable values (core/user_text.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/user_text.hpp"
#include "io/csv_reader.hpp"
#include "io/decimal.hpp"
#include "io/text_lines.hpp"

using namespace lieshape;
using namespace std::string_literals;

namespace {
std::vector<std::string> lines_of(const std::string& text) {
  io::TextLines lines(text, "t.txt");
  io::TextLine l;
  std::vector<std::string> out;
  while (lines.next(l)) {
    EXPECT_EQ(l.number, static_cast<int>(out.size()) + 1);
    out.emplace_back(l.text);
  }
  return out;
}

std::string message_of(const std::string& text) {
  try {
    io::TextLines lines(text, "t.txt");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(FormatNumber, WritesNumbersTheWayPeopleDo) {
  EXPECT_EQ(format_number(-1.0), "-1");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(2.5), "2.5");
  EXPECT_EQ(format_number(1e-7), "1e-7");
  EXPECT_EQ(format_number(1e308), "1e308");
  EXPECT_EQ(format_number(-1.5e-300), "-1.5e-300");
  EXPECT_EQ(format_number(123456789.0), "123456789");
  EXPECT_EQ(format_number(0.0), "0");
  EXPECT_EQ(format_number(std::nan("")), "NaN");
  EXPECT_EQ(format_number(std::numeric_limits<double>::infinity()), "infinity");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-infinity");
}

TEST(FormatNumber, IsTheShortestTextThatReadsBackExactly) {
  for (double v : {1.0 / 3.0, M_PI, -2.0 / 7.0 * 1e-200, 6.02214076e23, 4.9e-324, 1.7976931348623157e308}) {
    const std::string s = format_number(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    EXPECT_LE(s.size(), 24u) << s;
  }
}

TEST(Escape, ShowsControlBytesAndNonUtf8WithoutCuttingAtNul) {
  EXPECT_EQ(escape("a\tb\nc\rd"), "a\\tb\\nc\\rd");
  EXPECT_EQ(escape("16_05.amc\0x"s), "16_05.amc\\0x");
  EXPECT_EQ(escape("caf\xE9"), "caf\\xE9");             // Latin-1 e-acute
  EXPECT_EQ(escape("caf\xC3\xA9"), "caf\xC3\xA9");      // UTF-8 e-acute is kept
  EXPECT_EQ(escape("\x1B[31m"), "\\x1B[31m");           // terminal escape
  EXPECT_EQ(escape("\xC2\x85"), "\\xC2\\x85");          // C1 control
  EXPECT_EQ(escape("\xED\xA0\x80"), "\\xED\\xA0\\x80"); // UTF-16 surrogate
  EXPECT_EQ(escape(std::string(100, 'x'), 10), std::string(10, 'x') + "...");
  EXPECT_EQ(quote("a'b"), "'a'b'");
}

TEST(Escape, APathTooLongToQuoteKeepsItsFileName) {
  // quote cut '/work/shared/data/cmu/subjects/16/16_45....', without the file's name.
  const std::string path = "/work/shared/data/cmu/subjects/16/16_45.amc";
  EXPECT_EQ(quote_path(path), "'" + path + "'");  // short enough: whole
  EXPECT_EQ(quote_path(path, 30), "'.../cmu/subjects/16/16_45.amc'");  // whole folders that fit
  EXPECT_EQ(quote_path(path, 5), "'.../16_45.amc'");  // never shorter than the file name
  // Characters, not bytes: '/v\xc3\xa9rifi\xc3\xa9/' is 9 characters in 11 bytes.
  EXPECT_EQ(quote_path("d\xc3\xa9j\xc3\xa0/v\xc3\xa9rifi\xc3\xa9/take.bvh", 20), "'.../v\xc3\xa9rifi\xc3\xa9/take.bvh'");
  EXPECT_EQ(quote_path("a\tb/c.amc", 4), "'.../c.amc'");
  EXPECT_EQ(quote_path(std::string(80, 'x'), 10), quote(std::string(80, 'x'), 10));  // no folder: cut as quote does
  // A folder part without '/' after escaping (a backslash separator; control characters escape to
  // \v): the search for a whole folder read past the end (fuzz_manifest, ASan).
  const std::string controls = "Walk" + std::string(60, '\v') + "\\take.amc";
  const std::string q = quote_path(controls, 20);
  EXPECT_NE(q.find("take.amc'"), std::string::npos) << q;
  EXPECT_EQ(quote_path("a\\b\\" + std::string(40, 'c') + "\\d.amc", 12), "'...\\\\d.amc'");
}

TEST(ParseErrorFormat, IsFileLineFieldProblemExpected) {
  const ParseError e("dir/m.tsv", 3, "start", "'x' is not an integer", "expected a frame index");
  EXPECT_STREQ(e.what(), "dir/m.tsv:3: start: 'x' is not an integer (expected a frame index)");
  EXPECT_STREQ(ParseError("", 0, "", "empty").what(), "<input>: empty");
  EXPECT_STREQ(ParseError("a\nb.csv", 2, "col\t1", "bad").what(), "a\\nb.csv:2: col\\t1: bad");
}

TEST(TextLines, SameLinesForLfCrlfCrBomAndTrailingWhitespace) {
  const std::vector<std::string> want = {"a b", "", "c"};
  EXPECT_EQ(lines_of("a b\n\nc"), want);
  EXPECT_EQ(lines_of("a b\r\n\r\nc\r\n"), want);
  EXPECT_EQ(lines_of("a b\r\rc\r"), want);
  EXPECT_EQ(lines_of("\xEF\xBB\xBF" "a b\n\nc\n"), want);
  EXPECT_EQ(lines_of("a b \t\n\t \nc\t\t"), want);
  // A DOS end-of-file mark (Ctrl-Z) at the very end is not text: "frame 173: more frame lines
  // than 'Frames: 173'" blamed the frame count. Elsewhere it stays a character of its line.
  EXPECT_EQ(lines_of("a b\r\n\r\nc\r\n\x1a"), want);
  EXPECT_EQ(lines_of("a b\n\nc\x1a"), want);
  EXPECT_EQ(lines_of("a\x1a\n"), std::vector<std::string>{"a\x1a"});
  EXPECT_TRUE(lines_of("").empty());
  EXPECT_TRUE(lines_of("\xEF\xBB\xBF").empty());
}

TEST(TextLines, RejectsNulAndNonUtf8NamingLineAndColumn) {
  EXPECT_EQ(message_of("ok\nab\0c\n"s),
            "t.txt:2: column 3: contains a NUL byte (expected a text file; is this a binary file?)");
  EXPECT_EQ(message_of("ok\r\nok\r\nlabel caf\xE9\n"),
            "t.txt:3: column 10: byte \\xE9 is not UTF-8 text (expected UTF-8 or ASCII; save the file as UTF-8)");
  EXPECT_EQ(message_of("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80\n"), "");  // UTF-8 is text
  EXPECT_NE(message_of("\xC0\x80"), "");                                      // overlong NUL
  EXPECT_NE(message_of("\xEF\xBB"), "");                                      // cut BOM
}

TEST(Decimal, StrictCNotationUnderflowIsANumber) {
  double v = 0;
  EXPECT_EQ(io::parse_decimal("-1.5e-3", v), io::DecimalStatus::Ok);
  EXPECT_EQ(v, -1.5e-3);
  EXPECT_EQ(io::parse_decimal("1e-320", v), io::DecimalStatus::Ok);
  EXPECT_GT(v, 0.0);
  EXPECT_EQ(io::parse_decimal("1e999", v), io::DecimalStatus::NonFinite);
  for (const char* bad : {"nan", "inf", "0x10", "1,5", "0..0", "1e", ".", "", "--1", "1 "})
    EXPECT_EQ(io::parse_decimal(bad, v), io::DecimalStatus::NotANumber) << bad;
}

// parse_decimal converts with fast_float; every accepted token must read as the correctly rounded
// double, which glibc's strtod (the native oracle) also gives: 17-digit round trips, halfway
// cases, denormals, long mantissas, leading '+', '.5' and '5.' forms.
TEST(Decimal, ReadsTheSameDoubleAsStrtod) {
  std::mt19937_64 rng(20261224);
  std::vector<std::string> tokens = {"+1", ".5", "5.", "-0", "+0.0e+0", "9007199254740993", "2.2250738585072011e-308",
                                     "4.9406564584124654e-324", "1.7976931348623157e308", "0.1000000000000000055511151231257827",
                                     "123456789012345678901234567890e-10", "1E5", "1e+5", "-.25E-2"};
  char buf[64];
  for (int k = 0; k < 20000; ++k) {
    double x;
    std::uint64_t bits = rng();
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    const int digits = 1 + static_cast<int>(rng() % 17);
    std::snprintf(buf, sizeof buf, k % 2 ? "%.*e" : "%.*g", digits, x);
    tokens.emplace_back(buf);
    std::snprintf(buf, sizeof buf, "%.*f", static_cast<int>(rng() % 12), std::ldexp(static_cast<double>(rng() % 100000), -static_cast<int>(rng() % 20)));
    tokens.emplace_back(buf);
  }
  for (const std::string& t : tokens) {
    double v = -1;
    const double expected = std::strtod(t.c_str(), nullptr);
    if (!std::isfinite(expected)) {  // "2e+308": 1.8e308 printed to one digit
      EXPECT_EQ(io::parse_decimal(t, v), io::DecimalStatus::NonFinite) << t;
      continue;
    }
    ASSERT_EQ(io::parse_decimal(t, v), io::DecimalStatus::Ok) << t;
    EXPECT_EQ(std::memcmp(&v, &expected, sizeof v), 0) << t << ": " << v << " vs strtod " << expected;
  }
  double v = 0;
  EXPECT_EQ(io::parse_decimal("-1e400", v), io::DecimalStatus::NonFinite);
  EXPECT_EQ(io::parse_decimal("1e-400", v), io::DecimalStatus::Ok);
  EXPECT_EQ(v, 0.0);
  for (const char* bad : {"+", "+-1", "1e+", "1.2.3", "e5", "+.e1", "1e5.0", "\xef\xbc\x91"})
    EXPECT_EQ(io::parse_decimal(bad, v), io::DecimalStatus::NotANumber) << bad;
}

TEST(NumericCsv, HeaderOnlyWhenEveryFieldIsAName) {
  EXPECT_EQ(io::read_numeric_csv("s,x\n0,1\n1,2\n", "c.csv").values.rows(), 2);
  EXPECT_EQ(io::read_numeric_csv("\xEF\xBB\xBF" "0,1\n1,2\n", "c.csv").values.rows(), 2);  // BOM
  try {
    io::read_numeric_csv("0..0,1\n1,2\n", "c.csv");
    FAIL() << "a malformed first row must not be dropped as a header";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.field(), "column 1");
    EXPECT_NE(std::string(e.what()).find("'0..0' is not a number"), std::string::npos) << e.what();
  }
  // "nan" is a value, not a name: the first row is data and rejected as not finite.
  EXPECT_THROW(io::read_numeric_csv("nan,nan\n1,2\n", "c.csv"), ParseError);
  EXPECT_EQ(io::read_numeric_csv("0,1\t\n1,2 \n", "c.csv").values.cols(), 2);  // trailing tab
  const auto t = io::read_numeric_csv("0,1e-320\n", "c.csv");
  EXPECT_GT(t.values(0, 1), 0.0);
}
