// `footfall run / suite --junit FILE` writes a JUnit XML report: one test case per scenario x
// mode, a failing bound as <failure> naming the metric, the bound, the value and the scenario
// file's line, a run that did not complete as <error>. The outside fact checked is
// well-formedness by libxml2's xmllint (Debian libxml2-utils), not our own writer.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "footfall/scenarios/junit.hpp"
#include "test_util.hpp"

namespace footfall::scenarios {
namespace {

using test::CliRun;
using test::fresh_dir;
using test::run_cli;
using test::slurp;
namespace fsys = std::filesystem;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

bool well_formed(const fsys::path& xml) {
  const std::string cmd = "xmllint --noout '" + xml.string() + "' 2>&1";
  return std::system(cmd.c_str()) == 0;
}

TEST(Junit, OneCasePerRunFailuresNameTheBound) {
  const fsys::path dir = fresh_dir("junit");
  // Two modes; the accuracy bound (line 7) cannot hold (detection lags each touchdown by >= 1 sample), the roll bound (line 8) holds.
  std::ofstream(dir / "b.yaml") << "name: bounded\nduration: 1.5\nsettle: 1\n"
                                   "modes: [timed, event]\n"
                                   "# the bounds\n"
                                   "expect:\n"
                                   "  accuracy_min: 1\n"
                                   "  roll_max_deg: 90\n";
  const CliRun r = run_cli({"run", (dir / "b.yaml").string(), "--no-progress", "--junit",
                            (dir / "r.xml").string()}, dir, 120);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::string xml = slurp(dir / "r.xml");
  ASSERT_FALSE(xml.empty()) << r.err;
  EXPECT_TRUE(well_formed(dir / "r.xml")) << xml;
  EXPECT_EQ(count(xml, "<testcase "), 2) << xml;
  EXPECT_EQ(count(xml, "<failure "), 2) << xml;
  EXPECT_NE(xml.find("name=\"bounded/timed\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"bounded/event\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("tests=\"2\" failures=\"2\" errors=\"0\""), std::string::npos) << xml;
  // metric, bound, limit, value and file:line (the value is the run's, not known here).
  EXPECT_NE(xml.find("message=\"accuracy = 0."), std::string::npos) << xml;
  EXPECT_NE(xml.find(" &lt; min 1 (" + (dir / "b.yaml").string() + ":7)\""), std::string::npos) << xml;
  EXPECT_EQ(xml.find("roll"), std::string::npos) << "a bound that held is reported: " << xml;
}

TEST(Junit, PassingRunsAndTextEscaping) {
  SuiteReport rep;
  RunReport a;
  a.scenario = "a<&>\"'";
  a.run_name = "a/timed";
  a.file = "x.yaml";
  a.state = RunState::kDone;
  a.result.complete = true;
  RunReport b = a;
  b.run_name = "a/event";
  b.state = RunState::kFailed;
  b.error = std::string("stopped\x01 here");
  RunReport c = a;
  c.run_name = "c/timed";
  c.state = RunState::kNotStarted;
  rep.runs = {a, b, c};
  const std::string xml = junit_xml(rep, "s");
  const fsys::path dir = fresh_dir("junit_escape");
  std::ofstream(dir / "e.xml") << xml;
  EXPECT_TRUE(well_formed(dir / "e.xml")) << xml;
  EXPECT_NE(xml.find("classname=\"footfall.a&lt;&amp;&gt;&quot;&apos;\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("<error message=\"stopped? here\" type=\"outcome\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<skipped message=\"not_started\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("tests=\"3\" failures=\"0\" errors=\"1\" skipped=\"1\""), std::string::npos) << xml;
}

}  // namespace
}  // namespace footfall::scenarios
