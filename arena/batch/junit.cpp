// JUnit XML summaries (junit.h).
#include "arena/batch/junit.h"

#include <cstdio>
#include <fstream>

#include "arena/io/html_escape.h"
#include "arena/io/replace_file.h"

namespace arena {

namespace {

std::string seconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3f", s);
  return buffer;
}

}  // namespace

std::string junit_xml(const std::string& suite, const std::vector<JunitCase>& cases) {
  int failures = 0;
  double total = 0.0;
  for (const JunitCase& c : cases) {
    failures += c.failure ? 1 : 0;
    total += c.time_s;
  }
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites>\n  <testsuite name=\"" + xml_escaped(suite) + "\" tests=\"" +
         std::to_string(cases.size()) + "\" failures=\"" + std::to_string(failures) +
         "\" errors=\"0\" time=\"" + seconds(total) + "\">\n";
  for (const JunitCase& c : cases) {
    xml += "    <testcase classname=\"" + xml_escaped(c.classname) + "\" name=\"" +
           xml_escaped(c.name) + "\" time=\"" + seconds(c.time_s) + "\">\n";
    if (c.failure) xml += "      <failure message=\"" + xml_escaped(*c.failure) + "\"/>\n";
    if (!c.output.empty()) xml += "      <system-out>" + xml_escaped(c.output) + "</system-out>\n";
    xml += "    </testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

std::optional<std::string> write_junit(const std::filesystem::path& path, const std::string& suite,
                                       const std::vector<JunitCase>& cases) {
  if (std::optional<std::string> problem = replace_problem(path)) return problem;
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << junit_xml(suite, cases);
    out.close();
    if (!out) return "cannot write " + tmp.string();
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return "cannot rename " + tmp.string() + " into place (" + ec.message() + ")";
  return std::nullopt;
}

}  // namespace arena
