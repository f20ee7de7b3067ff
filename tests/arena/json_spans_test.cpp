// Finding an object's members without parsing them (arena/io/json_spans.h): nested values,
// strings with escaped quotes and brackets, and every way a line can be cut short or broken.
#include "arena/io/json_spans.h"

#include <gtest/gtest.h>

#include <string>

namespace arena {
namespace {

TEST(JsonSpansTest, FindsEachMemberAndItsValueText) {
  const std::string text =
      R"( {"type":"frame", "ball":{"x":1.5,"y":[2,{"z":"]}"}]}, "s":"a \"}\" \\", "n":-3e2 } )";
  std::vector<JsonSpan> spans;
  ASSERT_FALSE(object_spans(text, spans));
  ASSERT_EQ(spans.size(), 4u);
  EXPECT_EQ(spans[0].key, "type");
  EXPECT_EQ(spans[0].value, "\"frame\"");
  EXPECT_EQ(spans[1].value, R"({"x":1.5,"y":[2,{"z":"]}"}]})");
  EXPECT_EQ(text.substr(spans[1].offset, spans[1].value.size()), spans[1].value);
  EXPECT_EQ(spans[2].value, R"("a \"}\" \\")");
  EXPECT_EQ(spans[3].value, "-3e2");
  ASSERT_NE(find_span(spans, "n"), nullptr);
  EXPECT_EQ(find_span(spans, "missing"), nullptr);
  ASSERT_FALSE(object_spans("{}", spans));
  EXPECT_TRUE(spans.empty());
}

TEST(JsonSpansTest, ALineCutShortOrBrokenIsFoundWithItsOffset) {
  std::vector<JsonSpan> spans;
  const auto cut = object_spans(R"({"a":1,"b":{"c":[1,2)", spans);
  ASSERT_TRUE(cut);
  EXPECT_STREQ(cut->what, "a value is cut short");
  EXPECT_EQ(cut->offset, 11u);
  EXPECT_STREQ(object_spans(R"({"a":1,)", spans)->what, "the object is cut short");
  EXPECT_STREQ(object_spans(R"({"a":"x)", spans)->what, "a value is cut short");
  EXPECT_STREQ(object_spans(R"({"a" 1})", spans)->what, "expected ':'");
  EXPECT_STREQ(object_spans(R"({"a":1 "b":2})", spans)->what, "expected ',' or '}'");
  EXPECT_STREQ(object_spans(R"({"a":1}})", spans)->what, "bytes after the object");
  EXPECT_STREQ(object_spans(R"([1])", spans)->what, "expected an object");
  EXPECT_STREQ(object_spans("", spans)->what, "expected an object");
}

}  // namespace
}  // namespace arena
