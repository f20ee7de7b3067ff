// The strict JSON reader: syntax errors with line and column, key paths in every message,
// unknown keys, wrong types, duplicate keys.
#include "arena/io/json_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "temp_dir.h"

namespace arena {
namespace {

using arena::testing::contains;

std::string error_of_parse(std::string_view text) {
  try {
    parse_json_text(text, "in.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReaderTest, ANulByteIsAnErrorAtItsLineAndColumn) {
  EXPECT_EQ(error_of_parse(std::string("{\"a\": 1}\n\0{\"b\"", 12)),
            "in.json:2:1: a NUL byte, which JSON text cannot hold");
  EXPECT_EQ(error_of_parse(std::string("{\"a\": \"x\0y\"}", 13)),
            "in.json:1:9: a NUL byte, which JSON text cannot hold");
}

TEST(JsonReaderTest, NestingDeeperThanTheLimitIsRefusedEarly) {
  EXPECT_EQ(error_of_parse(std::string(200, '[') + std::string(200, ']')), "");
  const std::string deep = std::string(5'000'000, '[');  // would take gigabytes to parse whole
  EXPECT_EQ(error_of_parse(deep), "in.json: objects and arrays nested deeper than 256 levels");
}

TEST(JsonReaderTest, NumbersInMessagesAreExact) {
  EXPECT_EQ(format_number(86400.0000001), "86400.0000001");
  EXPECT_EQ(format_number(600), "600");
  EXPECT_EQ(format_number(0.015), "0.015");
  EXPECT_EQ(format_number(1e30), "1e+30");
}

TEST(JsonReaderTest, OffsetBecomesLineAndColumn) {
  const std::string text = "ab\ncde\n\nf";
  EXPECT_EQ(position_of_offset(text, 0).line, 1);
  EXPECT_EQ(position_of_offset(text, 0).column, 1);
  EXPECT_EQ(position_of_offset(text, 4).line, 2);
  EXPECT_EQ(position_of_offset(text, 4).column, 2);
  EXPECT_EQ(position_of_offset(text, 8).line, 4);
  EXPECT_EQ(position_of_offset(text, 8).column, 1);
}

TEST(JsonReaderTest, SyntaxErrorNamesFileLineAndColumn) {
  EXPECT_PRED2(contains, error_of_parse("{\n  \"a\": 1,\n  \"b\": ,\n}"), "in.json:3:8: ");
  EXPECT_PRED2(contains, error_of_parse("{\"a\": tru}"), "in.json:1:10: ");
  EXPECT_PRED2(contains, error_of_parse(""), "in.json:1:1: ");
  EXPECT_PRED2(contains, error_of_parse("{\"a\": 1}\nx"), "in.json:2:1: ");
}

TEST(JsonReaderTest, DuplicateKeyIsAnErrorWithItsPath) {
  EXPECT_EQ(error_of_parse(R"({"a": {"b": [{"c": 1, "c": 2}]}})"),
            "in.json: key 'a.b[0].c': given twice");
  EXPECT_EQ(error_of_parse(R"({"a": 1, "b": [1, {"x": 0}], "a": 2})"),
            "in.json: key 'a': given twice");
  EXPECT_EQ(error_of_parse(R"([{"a": 1}, {"a": 1}])"), "");  // one key per object is fine
}

TEST(JsonReaderTest, MissingFileIsAnInputError) {
  EXPECT_THROW(parse_json_file("/nonexistent/arena/file.json"), InputError);
}

TEST(JsonReaderTest, ReadsTypedFieldsAndKeepsDefaults) {
  const Json j = Json::parse(R"({"i": 3, "d": 2, "b": true, "s": "x", "u": 18446744073709551615})");
  JsonReader r(j, "in.json");
  int i = 0, absent = 7;
  double d = 0;
  bool b = false;
  std::string s;
  std::uint64_t u = 0;
  r.read("i", i);
  r.read("d", d);
  r.read("b", b);
  r.read("s", s);
  r.read("u", u);
  r.read("absent", absent);
  r.finish();
  EXPECT_EQ(i, 3);
  EXPECT_EQ(d, 2.0);  // an integer is a fine number
  EXPECT_TRUE(b);
  EXPECT_EQ(s, "x");
  EXPECT_EQ(u, 18446744073709551615ULL);
  EXPECT_EQ(absent, 7);
}

std::string error_of_read(std::string_view text, auto read) {
  const Json j = Json::parse(text);
  try {
    JsonReader r(j, "in.json", "config");
    read(r);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonReaderTest, WrongTypeNamesFileAndKeyPath) {
  EXPECT_EQ(error_of_read(R"({"radio": {"loss_rate": "high"}})",
                          [](JsonReader& r) {
                            double v = 0;
                            JsonReader radio = r.object("radio");
                            radio.read("loss_rate", v);
                          }),
            "in.json: key 'config.radio.loss_rate': expected a number, got string \"high\"");
  EXPECT_EQ(error_of_read(R"({"n": 2.5})",
                          [](JsonReader& r) {
                            int v = 0;
                            r.read("n", v);
                          }),
            "in.json: key 'config.n': expected an integer, got number 2.5");
  EXPECT_EQ(error_of_read(R"({"n": -1})",
                          [](JsonReader& r) {
                            std::uint64_t v = 0;
                            r.read("n", v);
                          }),
            "in.json: key 'config.n': expected a non-negative integer, got integer -1");
  EXPECT_EQ(error_of_read(R"({"n": 3000000000})",
                          [](JsonReader& r) {
                            int v = 0;
                            r.read("n", v);
                          }),
            "in.json: key 'config.n': integer 3000000000 is out of range");
  EXPECT_EQ(error_of_read(R"({"o": [1]})", [](JsonReader& r) { r.object("o"); }),
            "in.json: key 'config.o': expected an object, got array");
  EXPECT_EQ(error_of_read(R"({"a": [{}, 3]})", [](JsonReader& r) { r.object_array("a"); }),
            "in.json: key 'config.a[1]': expected an object, got integer 3");
}

TEST(JsonReaderTest, UnknownKeyIsReportedWithTheKnownOnes) {
  EXPECT_EQ(error_of_read(R"({"latency_s": 0.1, "los_rate": 0.5})",
                          [](JsonReader& r) {
                            double v = 0;
                            r.read("latency_s", v);
                            r.read("loss_rate", v);
                            r.finish();
                          }),
            "in.json: key 'config.los_rate': unknown key (expected one of: latency_s, loss_rate)");
}

TEST(JsonReaderTest, RequiredKeyMustBePresent) {
  EXPECT_EQ(error_of_read(R"({})",
                          [](JsonReader& r) {
                            double v = 0;
                            r.read_required("duration_s", v);
                          }),
            "in.json: key 'config.duration_s': missing (this key is required)");
}

}  // namespace
}  // namespace arena
