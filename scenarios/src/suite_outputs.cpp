// The suite's output directory (suite_internal.hpp): a run's output stem, atomic text writes,
// reading files back, resuming a run from its earlier outputs, removing stale outputs.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <ios>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/suite.hpp"
#include "suite_internal.hpp"

namespace footfall::scenarios::suite_detail {

namespace fsys = std::filesystem;

namespace {

// The last line of a text file ("" if none / unreadable).
std::string last_line(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return "";
  const std::streamoff size = in.tellg();
  const std::streamoff from = std::max<std::streamoff>(0, size - 4096);
  in.seekg(from);
  std::string tail(static_cast<size_t>(size - from), '\0');
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  const size_t nl = tail.rfind('\n');
  return nl == std::string::npos ? tail : tail.substr(nl + 1);
}

}  // namespace

std::string output_stem(const RunReport& r) {
  return r.scenario + "." + std::string(mode_key(r.mode));
}

void write_text(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

bool try_resume(RunReport& r, const std::string& stem, bool need_trace, std::string& why) {
  if (r.key.empty()) {
    why = "no resume key";
    return false;
  }
  bool ok = false;
  const std::string text = read_file_bytes(stem + ".json", &ok);
  if (!ok) {
    why = "no earlier result";
    return false;
  }
  try {
    const Json j = Json::parse(text);
    const Json* status = j.find("status");
    if (!status || status->as_string() != "done" || !j.at("complete").as_bool()) {
      why = "earlier result incomplete";
      return false;
    }
    if (j.at("resume").at("key").as_string() != r.key) {
      why = "earlier result from another scenario file or binary";
      return false;
    }
    if (need_trace) {
      const std::string tail = last_line(stem + ".csv");
      if (tail.rfind("# footfall-trace: complete=1 ", 0) != 0 ||
          tail.find(" key=" + r.key) == std::string::npos) {
        why = "earlier trace missing, incomplete or from another run";
        return false;
      }
    }
    r.result = result_from_run_json(text);
    r.result.name = r.run_name;
  } catch (const std::exception& e) {
    why = std::string("earlier result unreadable: ") + e.what();
    return false;
  }
  return true;
}

void remove_file(const std::string& path) {
  std::error_code ec;
  fsys::remove(path, ec);
}

void remove_stale_temps(const std::string& dir, const std::vector<std::string>& targets) {
  std::error_code ec;
  for (const auto& entry : fsys::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const size_t at = name.find(kAtomicTempMarker);
    if (at == std::string::npos) continue;
    const std::string target = name.substr(0, at);
    if (std::find(targets.begin(), targets.end(), target) != targets.end())
      remove_file(entry.path().string());
  }
}

}  // namespace footfall::scenarios::suite_detail
