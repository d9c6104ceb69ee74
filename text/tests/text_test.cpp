// The text formats every tptd output shares: numbers that read back exactly, JSON and CSV quoting.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "tptd/text/csv.h"
#include "tptd/text/json_writer.h"
#include "tptd/text/number.h"

namespace {

using namespace tptd::text;

TEST(Number, FormatDoubleIsTheShortestStringThatReadsBackExactly) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(-3), "-3");
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(1e-5), "1e-05");
  EXPECT_EQ(format_double(1e-300), "1e-300");
  EXPECT_EQ(format_double(0.30000000000000004), "0.30000000000000004");
  for (double v : {1.0 / 3, 2.0 / 7, 1e308, 5e-324, -123456.789}) {
    EXPECT_EQ(std::strtod(format_double(v).c_str(), nullptr), v) << format_double(v);
  }
}

TEST(Number, FormatDoubleFixedWritesModerateExponentsInFixedNotation) {
  EXPECT_EQ(format_double_fixed(1e-5), "0.00001");
  EXPECT_EQ(format_double_fixed(0.1), "0.1");
  EXPECT_EQ(format_double_fixed(-0.0), "-0");
  EXPECT_EQ(format_double_fixed(1e-300), "1e-300");  // fixed would take 302 characters
  EXPECT_EQ(format_double_fixed(1e21), "1000000000000000000000");
  EXPECT_EQ(format_double_fixed(1e300), "1e+300");
}

TEST(Json, StringsEscapeQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(json_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_string("line\nnext\ttab"), "\"line\\nnext\\ttab\"");
  EXPECT_EQ(json_string(std::string("\x01", 1)), "\"\\u0001\"");
}

TEST(Json, WriterSeparatesElementsAndKeepsKeyOrder) {
  JsonWriter j;
  j.begin_object()
      .key("b")
      .value(1)
      .key("a")
      .begin_array()
      .value(0.5)
      .value(true)
      .null()
      .end_array();
  j.key("s").value("x").key("nan").value(std::numeric_limits<double>::quiet_NaN()).end_object();
  EXPECT_EQ(j.str(), "{\"b\":1,\"a\":[0.5,true,null],\"s\":\"x\",\"nan\":null}");
}

TEST(Json, SpacedWriterPutsASpaceAfterEveryCommaAndColonOutsideStrings) {
  JsonWriter j(JsonWriter::Spacing::spaced);
  j.begin_object().key("a").begin_array().value(1).value(2).end_array().key("o").begin_object();
  j.end_object().key("s").value("x, y: z").end_object();
  EXPECT_EQ(j.str(), "{\"a\": [1, 2], \"o\": {}, \"s\": \"x, y: z\"}");
}

TEST(Json, InfinitiesAreWrittenAsStringsBecauseJsonHasNoNumberForThem) {
  JsonWriter j;
  j.begin_array().value(-INFINITY).value(INFINITY).end_array();
  EXPECT_EQ(j.str(), "[\"-inf\",\"inf\"]");
}

TEST(Csv, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
}

}  // namespace
