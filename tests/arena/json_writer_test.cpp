// The streaming JSON writer of the match log (arena/io/json_writer.h) against nlohmann's dump(),
// which wrote the log before it: the log's digest is over its bytes, so every number, string
// and bracket must come out the same. Hand-written expectations pin the formats (Grisu2 digits,
// "1.0", "1e-06", lower-case \u escapes); comparisons with dump() cover many more values.
#include "arena/io/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "arena/io/json_reader.h"
#include "arena/io/number_format.h"
#include "sim/wire/random_stream.h"

namespace arena {
namespace {

template <typename T>
std::string written(const T& v) {
  JsonWriter out;
  out.value(v);
  return std::string(out.text());
}

// Writes a Json value with the writer, member by member: the same document two ways.
void write_value(JsonWriter& out, const Json& j) {
  switch (j.type()) {
    case Json::value_t::object:
      out.begin_object();
      for (const auto& [k, v] : j.items()) write_value(out.key(k), v);
      out.end_object();
      break;
    case Json::value_t::array:
      out.begin_array();
      for (const Json& v : j) write_value(out, v);
      out.end_array();
      break;
    case Json::value_t::string:
      out.value(j.get_ref<const std::string&>());
      break;
    case Json::value_t::boolean:
      out.value(j.get<bool>());
      break;
    case Json::value_t::number_integer:
      out.value(j.get<std::int64_t>());
      break;
    case Json::value_t::number_unsigned:
      out.value(j.get<std::uint64_t>());
      break;
    case Json::value_t::number_float:
      out.value(j.get<double>());
      break;
    default:
      out.null();
      break;
  }
}

std::string written_json(const Json& j) {
  JsonWriter out;
  write_value(out, j);
  return std::string(out.text());
}

double from_bits(std::uint64_t bits) {
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

TEST(JsonWriterTest, DoublesAreWrittenAsDumpWritesThem) {
  // Hand-checked against nlohmann 3.11's dump(): Grisu2's shortest digits, ".0" on integral
  // values, exponents from 1e+15 up and below 1e-4, with a sign and at least two digits.
  EXPECT_EQ(written(0.0), "0.0");
  EXPECT_EQ(written(-0.0), "-0.0");
  EXPECT_EQ(written(round_for_log(-1e-9)), "0.0") << "the log's -0 is rounded away first";
  EXPECT_EQ(written(1.0), "1.0");
  EXPECT_EQ(written(-2.5), "-2.5");
  EXPECT_EQ(written(0.1), "0.1");
  EXPECT_EQ(written(1e-6), "1e-06");
  EXPECT_EQ(written(1e-5), "1e-05");
  EXPECT_EQ(written(1e-4), "0.0001");
  EXPECT_EQ(written(123456.789), "123456.789");
  EXPECT_EQ(written(1e14), "100000000000000.0");
  EXPECT_EQ(written(1e15), "1e+15");
  EXPECT_EQ(written(1e21), "1e+21");
  EXPECT_EQ(written(5e-324), "5e-324");
  EXPECT_EQ(written(0.30000000000000004), "0.30000000000000004");
  EXPECT_EQ(written(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_EQ(written(std::numeric_limits<double>::min()), "2.2250738585072014e-308");
  EXPECT_EQ(written(round_for_log(0.36666666666)), "0.366667");
}

TEST(JsonWriterTest, NonFiniteDoublesAreNullAsInDump) {
  EXPECT_EQ(written(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(written(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(written(-std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(Json(std::numeric_limits<double>::infinity()).dump(), "null");
}

TEST(JsonWriterTest, ManyDoublesMatchDump) {
  sim::wire::RandomStream random(2004, "json-writer-test");
  int compared = 0;
  for (int i = 0; i < 20000; ++i) {
    // Any bit pattern (every exponent, subnormals; NaN and infinities are null on both sides),
    // values as the log holds them (rounded to 1e-6, up to field size and speeds) and integral
    // values up to 2^60.
    const double any = from_bits(random.next_u64());
    const double logged = round_for_log(random.uniform(-20.0, 20.0));
    const double integral =
        std::ldexp(std::floor(random.uniform(0.0, 1024.0)), static_cast<int>(random.below(51)));
    for (double v : {any, logged, integral, -integral}) {
      ASSERT_EQ(written(v), Json(v).dump()) << "bits " << std::hexfloat << v;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 80000);
}

TEST(JsonWriterTest, AMillionLogRoundedDoublesMatchDump) {
  // The writer's shortcut for values rounded to 1e-6 (micro_digits in json_writer.cpp) must
  // give Grisu2's digits: values of every magnitude up to 1e10 (past the shortcut's 1e9), each
  // n / 10^6 sitting anywhere in its double's rounding interval, near-ties included.
  sim::wire::RandomStream random(2004, "json-writer-test/micro");
  for (int i = 0; i < 1000000; ++i) {
    const double scale = std::pow(10.0, static_cast<double>(random.below(11)) - 1.0);
    const double v = round_for_log(random.uniform(-1.0, 1.0) * scale);
    ASSERT_EQ(written(v), Json(v).dump()) << std::hexfloat << v;
  }
}

TEST(JsonWriterTest, MicrometreValuesNearPowersOfTwoMatchDump) {
  // Below a power of two the rounding interval is half as wide: the shortcut's one special case.
  for (int k = -20; k < 30; ++k) {
    const double p = std::ldexp(1.0, k);
    for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 1e300)}) {
      ASSERT_EQ(written(v), Json(v).dump()) << std::hexfloat << v;
    }
    const double n = std::round(p * 1e6);
    for (int j = -200; j <= 200; ++j) {
      const double v = (n + j) / 1e6;
      ASSERT_EQ(written(v), Json(v).dump()) << std::hexfloat << v;
      ASSERT_EQ(written(-v), Json(-v).dump()) << std::hexfloat << -v;
    }
  }
}

TEST(JsonWriterTest, IntegersAreDecimalIncludingTheExtremes) {
  EXPECT_EQ(written(0), "0");
  EXPECT_EQ(written(-1), "-1");
  EXPECT_EQ(written(std::numeric_limits<std::int64_t>::min()), "-9223372036854775808");
  EXPECT_EQ(written(std::numeric_limits<std::int64_t>::max()), "9223372036854775807");
  EXPECT_EQ(written(std::numeric_limits<std::uint64_t>::max()), "18446744073709551615");
  EXPECT_EQ(written(std::size_t{42}), "42");
  EXPECT_EQ(written(std::numeric_limits<int>::min()), Json(std::numeric_limits<int>::min()).dump());
  EXPECT_EQ(written(true), "true");
  EXPECT_EQ(written(false), "false");
  EXPECT_EQ(written(nullptr), "null");
}

TEST(JsonWriterTest, StringLiteralsAreStringsNotBooleans) {
  EXPECT_EQ(written("frame"), "\"frame\"");
  const char* own = "own";
  EXPECT_EQ(written(own), "\"own\"");
}

TEST(JsonWriterTest, StringsAreEscapedAsDumpEscapesThem) {
  EXPECT_EQ(written(std::string_view("")), "\"\"");
  EXPECT_EQ(written(std::string_view("say \"hi\" \\ / done")), R"("say \"hi\" \\ / done")");
  EXPECT_EQ(written(std::string_view("\b\f\n\r\t")), R"("\b\f\n\r\t")");
  EXPECT_EQ(written(std::string_view("\x01\x1f", 2)), R"("\u0001\u001f")");
  EXPECT_EQ(written(std::string_view("\0", 1)), R"("\u0000")");
  EXPECT_EQ(written(std::string_view("\x7f")), "\"\x7f\"") << "DEL is not a control escape";
  // Every byte below 0x80 on its own, against dump().
  for (int c = 0; c < 0x80; ++c) {
    const std::string s(1, static_cast<char>(c));
    ASSERT_EQ(written(std::string_view(s)), Json(s).dump()) << "byte " << c;
  }
}

TEST(JsonWriterTest, Utf8IsCopiedAsIs) {
  const std::string text =
      "caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80 \xf4\x8f\xbf\xbf";  // é € 😀 U+10FFFF
  EXPECT_EQ(written(std::string_view(text)), "\"" + text + "\"");
  EXPECT_EQ(written(std::string_view(text)), Json(text).dump());
}

TEST(JsonWriterTest, InvalidUtf8BecomesReplacementCharactersWithoutThrowing) {
  // dump() throws on these; the writer never throws in a tick and writes what dump() writes
  // with error_handler_t::replace.
  const std::string bad[] = {
      "a\xff"
      "b",
      "\xc3",
      "\xc0\xaf",
      "\xed\xa0\x80",
      "\xf4\x90\x80\x80",
      "\xe2\x82"
      "x",
      "\x80\x80",
      "ok\xf0\x9f\x98"};
  for (const std::string& s : bad) {
    EXPECT_THROW(static_cast<void>(Json(s).dump()), Json::type_error);
    EXPECT_EQ(written(std::string_view(s)),
              Json(s).dump(-1, ' ', false, Json::error_handler_t::replace));
  }
  EXPECT_EQ(written(std::string_view("a\xff"
                                     "b")),
            "\"a\xef\xbf\xbd"
            "b\"");
}

TEST(JsonWriterTest, KeysAreEscapedLikeStrings) {
  JsonWriter out;
  out.begin_object().member("a\"b\n", 1).member("caf\xc3\xa9", 2).end_object();
  EXPECT_EQ(out.text(), "{\"a\\\"b\\n\":1,\"caf\xc3\xa9\":2}");
}

TEST(JsonWriterTest, CommasGoBetweenMembersAndElementsOnly) {
  JsonWriter w;
  w.begin_object();
  w.key("empty_array").begin_array().end_array();
  w.key("empty_object").begin_object().end_object();
  w.key("list").begin_array().value(1).begin_array().end_array().begin_object().end_object();
  w.begin_object().member("b", nullptr).end_object().value("s").end_array();
  w.member("last", true);
  w.end_object();
  EXPECT_EQ(w.text(),
            R"({"empty_array":[],"empty_object":{},"list":[1,[],{},{"b":null},"s"],"last":true})");
}

TEST(JsonWriterTest, GrowsPastItsFirstCapacity) {
  JsonWriter out(4);
  out.begin_array();
  for (int i = 0; i < 1000; ++i) out.value(0.5 * i).value("item");
  out.end_array().raw("\n");
  Json expected = Json::array();
  for (int i = 0; i < 1000; ++i) {
    expected.push_back(0.5 * i);
    expected.push_back("item");
  }
  EXPECT_EQ(out.text(), expected.dump() + "\n");
}

TEST(JsonWriterTest, RawBytesTakeNoCommaAndKeepTheNextOne) {
  JsonWriter out;
  out.begin_array().value(1).raw(" ").value(2).end_array();
  EXPECT_EQ(out.text(), "[1 ,2]");
}

TEST(JsonWriterTest, DocumentsMatchDumpKeyForKey) {
  const Json frame = Json::parse(R"({"type":"frame","tick":88,"t":0.366667,
    "ball":{"x":0.0,"y":-1e-06,"vx":123456.789,"vy":1e21},
    "robots":[{"team":"yellow","id":0,"x":-1.25,"theta":3.141593,"omega":-0.0}],
    "referee":null,"phase":"stopped","score":{"yellow":1,"blue":0},"delivered":["g"," "],
    "teams":{"blue":{"belief":{"ball":null,"own":[],"opponents":[]},"big":18446744073709551615,
             "neg":-9223372036854775808,"note":"tab\there \u00e9 \u0001"}}})");
  EXPECT_EQ(written_json(frame), frame.dump());
  EXPECT_EQ(written_json(Json::array()), "[]");
  EXPECT_EQ(written_json(Json::object()), "{}");
}

}  // namespace
}  // namespace arena
