// The JSON reader reads back what JsonWriter writes, and rejects malformed text.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tptd/text/json_reader.h"
#include "tptd/text/json_writer.h"

namespace {

using namespace tptd::text;

TEST(JsonReader, ReadsBackWhatJsonWriterWrites) {
  JsonWriter w;
  w.begin_object()
      .key("n")
      .value(-9007199254740993LL)
      .key("x")
      .value(0.30000000000000004)
      .key("tiny")
      .value(5e-324)
      .key("s")
      .value(std::string("a\"b\\c\n\t\x01 \xc3\xa9"))
      .key("inf")
      .value(HUGE_VAL)
      .key("flags")
      .begin_array()
      .value(true)
      .value(false)
      .null()
      .end_array()
      .key("empty")
      .begin_object()
      .end_object()
      .end_object();
  const JsonValue v = parse_json(w.str() + "\n");
  ASSERT_EQ(v.keys().size(), 7u);
  EXPECT_EQ(v.keys()[0], "n");
  EXPECT_EQ(v.at("n").as_int(), -9007199254740993LL);
  EXPECT_EQ(v.at("x").as_double(), 0.30000000000000004);
  EXPECT_EQ(v.at("tiny").as_double(), 5e-324);
  EXPECT_EQ(v.at("s").as_string(), "a\"b\\c\n\t\x01 \xc3\xa9");
  EXPECT_EQ(v.at("inf").as_double(), HUGE_VAL);
  ASSERT_EQ(v.at("flags").items().size(), 3u);
  EXPECT_TRUE(v.at("flags").items()[0].as_bool());
  EXPECT_FALSE(v.at("flags").items()[1].as_bool());
  EXPECT_TRUE(v.at("flags").items()[2].is_null());
  EXPECT_TRUE(v.at("empty").keys().empty());
  EXPECT_EQ(v.find("missing"), nullptr);
}

TEST(JsonReader, DecodesUnicodeEscapesToUtf8) {
  EXPECT_EQ(parse_json(R"("\u00e9\u20ac\ud83d\ude00\/")").as_string(),
            "\xc3\xa9\xe2\x82\xac\xf0\x9f\x98\x80/");
}

TEST(JsonReader, KeepsSpacedOutputAndWhitespace) {
  const JsonValue v = parse_json(" { \"a\" : [ 1 , 2 ] ,\r\n \"b\":{} } ");
  EXPECT_EQ(v.at("a").items()[1].as_int(), 2);
}

TEST(JsonReader, TypeMismatchesThrow) {
  const JsonValue v = parse_json(R"({"a":1.5,"b":"x","c":1e3})");
  EXPECT_THROW(v.at("a").as_int(), JsonError);
  EXPECT_THROW(v.at("c").as_int(), JsonError);
  EXPECT_THROW(v.at("b").as_double(), JsonError);
  EXPECT_THROW(v.at("a").as_string(), JsonError);
  EXPECT_THROW(v.at("zz"), JsonError);
  EXPECT_THROW(v.items(), JsonError);
  EXPECT_THROW(parse_json("99999999999999999999").as_int(), JsonError);
}

TEST(JsonReader, RejectsMalformedText) {
  for (const char* bad : {"",         "{",     "[1,]",  "{\"a\":}",   "{\"a\" 1}", "{a:1}",
                          "[1 2]",    "01",    "1.",    "-",          ".5",        "1e",
                          "tru",      "nul",   "\"abc", "\"\\x\"",    "\"\\u12\"", "\"\\ud800\"",
                          "\"a\nb\"", "{} {}", "[1]]",  "{\"a\":1,}", "+1",        "NaN"})
    EXPECT_THROW(parse_json(bad), JsonError) << bad;
  EXPECT_THROW(parse_json(std::string(300, '[') + std::string(300, ']')), JsonError);
  EXPECT_NO_THROW(parse_json(std::string(200, '[') + std::string(200, ']')));
}

}  // namespace
