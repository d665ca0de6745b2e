// JUnit XML reports of suite runs, the format CI systems display natively (GitLab, GitHub
// Actions test reporters, Jenkins' JUnit plugin, CTest dashboards):
//   <testsuites name="footfall" tests=N failures=F errors=E time=WALL>
//     <testsuite name="footfall suite" ...>
//       <testcase classname="footfall.<scenario>" name="<scenario>/<mode>" file=... time=...>
//         <failure message="accuracy = 0.951 < min 0.97 (step_up.yaml:31)" type="bound">
//           one line per failed bound: metric, bound, limit, value, file:line </failure>
//         or <error message="what stopped the run" type="outcome"/>  (it did not complete)
//         or <skipped message="not run"/>                             (interrupted / not started)
// A case's time is the run's wall time [s]. Text is escaped for XML 1.0 (&, <, >, ", ' and
// control characters other than tab, line feed and carriage return, which XML cannot hold).
#pragma once

#include <string>

#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {

// The report of one suite or run invocation.
std::string junit_xml(const SuiteReport& report, const std::string& suite_name);

// `text` escaped for an XML attribute or element.
std::string xml_escape(const std::string& text);

}  // namespace footfall::scenarios
