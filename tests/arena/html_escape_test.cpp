// Tests for the one XML/HTML escaping helper (arena/io/html_escape.cpp) and the two writers that
// use it, JUnit XML (arena/batch/junit.cpp) and the field picture (arena/report/field_svg.cpp):
// markup in a name comes out as text, never as markup.
#include "arena/io/html_escape.h"

#include <gtest/gtest.h>

#include "arena/batch/junit.h"
#include "arena/report/field_svg.h"

namespace arena {
namespace {

TEST(XmlEscapedTest, ReplacesTheFiveCharactersThatCouldBeMarkup) {
  EXPECT_EQ(xml_escaped("<b>&\"'"), "&lt;b&gt;&amp;&quot;&apos;");
  // An entity in the input is escaped again: the page shows what the name says.
  EXPECT_EQ(xml_escaped("&amp;"), "&amp;amp;");
  EXPECT_EQ(xml_escaped("plain o1_deep_stagger"), "plain o1_deep_stagger");
}

TEST(XmlEscapedTest, DropsControlCharactersXmlForbidsAndKeepsUtf8) {
  // 0x01 and 0x1b are not allowed in XML 1.0, nor (here) the carriage return; tab and line feed
  // are. The UTF-8 bytes of "é" pass through.
  EXPECT_EQ(xml_escaped(std::string("a\x01"
                                    "b\tc\nd\re\x1b"
                                    "f \xc3\xa9")),
            "ab\tc\nde"
            "f \xc3\xa9");
}

TEST(XmlEscapedTest, JunitNamesAndFieldCaptionsAreEscapedByIt) {
  JunitCase c;
  c.classname = "t";
  c.name = "<b>&";
  const std::string xml = junit_xml("s", {c});
  EXPECT_NE(xml.find("name=\"&lt;b&gt;&amp;\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find("<b>&"), std::string::npos);

  FieldPicture picture;
  picture.caption = "<b>& \"q\"";
  const std::string svg = field_svg(picture);
  EXPECT_NE(svg.find("<title>&lt;b&gt;&amp; &quot;q&quot;</title>"), std::string::npos);
  EXPECT_EQ(svg.find("<b>&"), std::string::npos);
}

}  // namespace
}  // namespace arena
