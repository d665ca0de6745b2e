#include "footfall/scenarios/junit.hpp"

#include <cstdio>
#include <sstream>

#include "footfall/scenarios/scenario_file.hpp"

namespace footfall::scenarios {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r')
          out += '?';  // not representable in XML 1.0
        else
          out += c;
    }
  }
  return out;
}

namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s >= 0 ? s : 0.0);
  return buf;
}

std::string bound_text(const RunReport& run, const Check& c) {
  std::ostringstream m;
  m << describe_check(c) << " (" << run.file << ":" << c.bound.line << ")";
  return m.str();
}

void write_case(std::ostringstream& x, const RunReport& run) {
  x << "    <testcase classname=\"footfall." << xml_escape(run.scenario) << "\" name=\""
    << xml_escape(run.run_name) << "\" file=\"" << xml_escape(run.file) << "\" time=\""
    << seconds(run.result.wall_s) << "\"";
  if (run.state == RunState::kNotStarted || run.state == RunState::kInterrupted) {
    x << ">\n      <skipped message=\"" << run_state_name(run.state) << "\"/>\n    </testcase>\n";
    return;
  }
  if (run.state != RunState::kDone) {
    const std::string why = run.error.empty() ? std::string(run_state_name(run.state)) : run.error;
    x << ">\n      <error message=\"" << xml_escape(why) << "\" type=\"outcome\"/>\n    </testcase>\n";
    return;
  }
  std::string failed, first;
  for (const Check& c : run.checks) {
    if (c.passed) continue;
    const std::string t = bound_text(run, c);
    if (first.empty()) first = t;
    failed += t;
    failed += '\n';
  }
  if (!run.output_error.empty()) {
    if (first.empty()) first = run.output_error;
    failed += run.output_error;
    failed += '\n';
  }
  if (failed.empty()) {
    x << "/>\n";
    return;
  }
  x << ">\n      <failure message=\"" << xml_escape(first) << "\" type=\"bound\">"
    << xml_escape(failed) << "</failure>\n    </testcase>\n";
}

}  // namespace

std::string junit_xml(const SuiteReport& rep, const std::string& suite_name) {
  int failures = 0, errors = 0, skipped = 0;
  std::size_t tests = rep.runs.size();
  if (rep.determinism_checked) {
    ++tests;
    if (!rep.determinism_ok) ++failures;
  }
  for (const RunReport& r : rep.runs) {
    if (r.state == RunState::kNotStarted || r.state == RunState::kInterrupted) ++skipped;
    else if (r.state != RunState::kDone) ++errors;
    else if (!r.passed()) ++failures;
  }
  std::ostringstream x;
  const std::string counts = "tests=\"" + std::to_string(tests) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"" + std::to_string(errors) +
                             "\" skipped=\"" + std::to_string(skipped) + "\" time=\"" +
                             seconds(rep.wall_s) + "\"";
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites name=\"footfall\" " << counts << ">\n"
    << "  <testsuite name=\"" << xml_escape(suite_name) << "\" " << counts << ">\n";
  for (const RunReport& r : rep.runs) write_case(x, r);
  if (rep.determinism_checked) {
    x << "    <testcase classname=\"footfall.determinism\" name=\"determinism "
      << xml_escape(rep.determinism_run) << "\"";
    if (rep.determinism_ok)
      x << "/>\n";
    else
      x << ">\n      <failure message=\"" << xml_escape(rep.determinism_detail)
        << "\" type=\"determinism\"/>\n    </testcase>\n";
  }
  x << "  </testsuite>\n</testsuites>\n";
  return x.str();
}

}  // namespace footfall::scenarios
