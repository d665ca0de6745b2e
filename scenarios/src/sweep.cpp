// Sweep files: parse, expand, resolve and run (sweep.hpp). The merge is in sweep_merge.cpp.
#include "footfall/scenarios/sweep.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <ostream>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/json.hpp"
#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/scenario_file.hpp"
#include "footfall/scenarios/simulation.hpp"
#include "footfall/scenarios/suite.hpp"
#include "parallel.hpp"
#include "text_format.hpp"

namespace footfall::scenarios {
namespace {

namespace fsys = std::filesystem;
namespace fc = footfall::control;

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;

std::uint64_t fnv(std::string_view s, std::uint64_t h = kFnvOffset) {
  for (const unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}


// ---- errors with the sweep file's position ----

struct Where {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& msg) const {
    const YAML::Mark m = n.Mark();
    throw ScenarioError(file, m.line >= 0 ? m.line + 1 : 0, m.column >= 0 ? m.column + 1 : 0, key,
                        msg);
  }
};

std::string read_text(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fsys::is_regular_file(path, ec))
    throw ScenarioError(path, 0, 0, "", what + " is not a regular file (or does not exist)");
  if (fsys::file_size(path, ec) > kMaxScenarioBytes)
    throw ScenarioError(path, 0, 0, "", what + " is larger than " +
                                            std::to_string(kMaxScenarioBytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  if (!in.good() && !in.eof()) throw ScenarioError(path, 0, 0, "", "cannot read " + what);
  return os.str();
}

// Dotted scenario key: segments of [A-Za-z0-9_], at most 8 deep.
void check_key(const Where& w, const YAML::Node& n, const std::string& key) {
  int depth = 1;
  bool ok = !key.empty() && key.front() != '.' && key.back() != '.' && key.size() <= 128;
  for (char c : key) {
    if (c == '.') ++depth;
    ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.');
  }
  if (!ok || depth > 8 || key.find("..") != std::string::npos)
    w.fail(n, key, "not a scenario key (dotted path such as estimator.cutoff_hz)");
  if (key == "modes" || key == "expect" || key.rfind("expect.", 0) == 0 || key == "controller.mode")
    w.fail(n, key, "set by the sweep itself (modes:) or not sweepable (expect)");
}

std::string scalar_text(const Where& w, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) w.fail(n, key, "must be a number, a string or a boolean");
  return n.Scalar();
}

void check_unique_keys(const Where& w, const YAML::Node& map, const std::string& section) {
  std::set<std::string> seen;
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (!seen.insert(k).second) w.fail(kv.first, section + k, "duplicate key");
  }
}

// range(a, b[, step]) -> integers; std::nullopt if the text is not a range() call.
std::optional<std::vector<std::string>> parse_range(const Where& w, const YAML::Node& n,
                                                    const std::string& key) {
  const std::string& s = n.Scalar();
  if (s.rfind("range(", 0) != 0) return std::nullopt;
  long long a = 0, b = 0, step = 1;
  char close = 0;
  int got = std::sscanf(s.c_str(), "range(%lld , %lld , %lld %c", &a, &b, &step, &close);
  if (got != 4) {
    step = 1;
    got = std::sscanf(s.c_str(), "range(%lld , %lld %c", &a, &b, &close);
    if (got != 3) w.fail(n, key, "expected range(a, b) or range(a, b, step), got '" + s + "'");
  }
  if (close != ')' || step <= 0 || b <= a)
    w.fail(n, key, "range(a, b[, step]) needs integers a < b and step > 0, got '" + s + "'");
  if ((b - a + step - 1) / step > kMaxSweepRuns)
    w.fail(n, key, "range has more than " + std::to_string(kMaxSweepRuns) + " values");
  std::vector<std::string> v;
  for (long long x = a; x < b; x += step) v.push_back(std::to_string(x));
  return v;
}

struct Axis {
  std::string key;
  std::vector<std::string> values;  // grid values (YAML scalar text)
  // random design: kind and parameters
  std::string kind;  // "uniform", "integers", "choice"
  double lo = 0, hi = 0;
  long long ilo = 0, ihi = 0;
};

std::vector<Axis> parse_grid(const Where& w, const YAML::Node& grid) {
  if (!grid.IsMap() || grid.size() == 0) w.fail(grid, "grid", "must be a non-empty map of key: values");
  check_unique_keys(w, grid, "grid.");
  std::vector<Axis> axes;
  for (const auto& kv : grid) {
    Axis a;
    a.key = kv.first.as<std::string>();
    check_key(w, kv.first, a.key);
    const YAML::Node& v = kv.second;
    if (v.IsScalar()) {
      auto r = parse_range(w, v, "grid." + a.key);
      if (!r) w.fail(v, "grid." + a.key, "must be a list of values or range(a, b[, step])");
      a.values = std::move(*r);
    } else if (v.IsSequence() && v.size() > 0) {
      for (const auto& e : v) a.values.push_back(scalar_text(w, e, "grid." + a.key));
    } else {
      w.fail(v, "grid." + a.key, "must be a non-empty list of values or range(a, b[, step])");
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

double number_of(const Where& w, const YAML::Node& n, const std::string& key) {
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    w.fail(n, key, "must be a finite number");
  return v;
}

std::vector<Axis> parse_random(const Where& w, const YAML::Node& r, int& samples,
                               std::uint64_t& seed) {
  if (!r.IsMap()) w.fail(r, "random", "must be a map {samples, seed, axes}");
  check_unique_keys(w, r, "random.");
  for (const auto& kv : r) {
    const std::string k = kv.first.as<std::string>();
    if (k != "samples" && k != "seed" && k != "axes")
      w.fail(kv.first, "random." + k, "unknown key (known: samples, seed, axes)");
  }
  if (!r["samples"] || !r["axes"]) w.fail(r, "random", "needs samples and axes");
  const double s = number_of(w, r["samples"], "random.samples");
  if (s < 1 || s > kMaxSweepRuns || s != std::floor(s))
    w.fail(r["samples"], "random.samples", "must be an integer in [1, " + std::to_string(kMaxSweepRuns) + "]");
  samples = static_cast<int>(s);
  seed = 0;
  if (r["seed"]) {
    const double d = number_of(w, r["seed"], "random.seed");
    if (d < 0 || d > 9e15 || d != std::floor(d))
      w.fail(r["seed"], "random.seed", "must be an integer in [0, 9e15]");
    seed = static_cast<std::uint64_t>(d);
  }
  const YAML::Node& ax = r["axes"];
  if (!ax.IsMap() || ax.size() == 0) w.fail(ax, "random.axes", "must be a non-empty map");
  check_unique_keys(w, ax, "random.axes.");
  std::vector<Axis> axes;
  for (const auto& kv : ax) {
    Axis a;
    a.key = kv.first.as<std::string>();
    check_key(w, kv.first, a.key);
    const std::string where = "random.axes." + a.key;
    const YAML::Node& d = kv.second;
    if (!d.IsMap() || d.size() != 1)
      w.fail(d, where, "must be one of {uniform: [lo, hi]}, {integers: [lo, hi]}, {choice: [...]}");
    a.kind = d.begin()->first.as<std::string>();
    const YAML::Node& p = d.begin()->second;
    if (a.kind == "uniform" || a.kind == "integers") {
      if (!p.IsSequence() || p.size() != 2) w.fail(p, where + "." + a.kind, "must be [lo, hi]");
      a.lo = number_of(w, p[0], where);
      a.hi = number_of(w, p[1], where);
      if (!(a.hi > a.lo)) w.fail(p, where + "." + a.kind, "needs lo < hi");
      if (a.kind == "integers") {
        if (a.lo != std::floor(a.lo) || a.hi != std::floor(a.hi) || std::abs(a.lo) > 9e15 ||
            std::abs(a.hi) > 9e15)
          w.fail(p, where + ".integers", "needs integers within +-9e15");
        a.ilo = static_cast<long long>(a.lo);
        a.ihi = static_cast<long long>(a.hi);
      }
    } else if (a.kind == "choice") {
      if (!p.IsSequence() || p.size() == 0) w.fail(p, where + ".choice", "must be a non-empty list");
      for (const auto& e : p) a.values.push_back(scalar_text(w, e, where + ".choice"));
    } else {
      w.fail(d, where, "unknown distribution '" + a.kind + "' (uniform, integers, choice)");
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

// Exact draws from 64-bit words: a uniform double in [0, 1) from the top 53 bits, an integer
// in [0, n) by rejection (no modulo bias), so the design is the same on every machine.
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }
std::uint64_t below(std::mt19937_64& g, std::uint64_t n) {
  const std::uint64_t limit = ~0ull - (~0ull % n);
  std::uint64_t x;
  do x = g();
  while (x >= limit);
  return x % n;
}

using Point = std::vector<SweepAxisValue>;

std::vector<Point> grid_points(const std::vector<Axis>& axes, const Where& w, const YAML::Node& at) {
  double total = 1;
  for (const Axis& a : axes) total *= static_cast<double>(a.values.size());
  if (total > kMaxSweepRuns)
    w.fail(at, "grid", "expands to " + num17(total) + " points, more than " + std::to_string(kMaxSweepRuns));
  std::vector<Point> pts(1);
  for (const Axis& a : axes) {  // the last axis varies fastest
    std::vector<Point> next;
    for (const Point& p : pts) {
      for (const std::string& v : a.values) {
        Point q = p;
        q.push_back({a.key, v});
        next.push_back(std::move(q));
      }
    }
    pts = std::move(next);
  }
  return pts;
}

std::vector<Point> random_points(const std::vector<Axis>& axes, int samples, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<Point> pts;
  for (int i = 0; i < samples; ++i) {
    Point p;
    for (const Axis& a : axes) {
      std::string v;
      if (a.kind == "uniform") {
        v = num17(a.lo + (a.hi - a.lo) * unit(g));
      } else if (a.kind == "integers") {
        v = std::to_string(a.ilo + static_cast<long long>(
                                       below(g, static_cast<std::uint64_t>(a.ihi - a.ilo) + 1)));
      } else {
        v = a.values[below(g, a.values.size())];
      }
      p.push_back({a.key, v});
    }
    pts.push_back(std::move(p));
  }
  return pts;
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

std::string describe(const Point& p) {
  std::string s;
  for (const auto& v : p) s += (s.empty() ? "" : ", ") + v.key + "=" + v.value;
  return s.empty() ? "no axes" : s;
}

// The hash of a resolved run: the resolved scenario, the files it reads, the executable.
std::string run_id(const std::string& resolved, const ScenarioFile& sf) {
  std::string text = "footfall-sweep-run-v1\n" + resolved + "\nbinary " + build_id() + "\n";
  if (!sf.config.urdf.empty()) text += "urdf " + file_hash(sf.config.urdf) + "\n";
  if (!sf.config.fmu_path.empty()) text += "fmu " + file_hash(sf.config.fmu_path) + "\n";
  if (!sf.config.controller_fmu_path.empty())
    text += "controller_fmu " + file_hash(sf.config.controller_fmu_path) + "\n";
  if (sf.config.plant_backend != PlantBackend::kInProcess)
    text += "plant_fmu " + file_hash(plant_fmu_file(sf.config)) + "\n";
  return hex(fnv(text));
}

std::vector<std::string> base_files(const Where& w, const YAML::Node& b, const fsys::path& dir) {
  std::vector<std::string> out;
  const auto add = [&](const YAML::Node& n) {
    const std::string s = scalar_text(w, n, "base");
    const fsys::path p = fsys::path(s).is_absolute() ? fsys::path(s) : dir / s;
    out.push_back(p.lexically_normal().string());
  };
  if (b.IsScalar()) {
    add(b);
  } else if (b.IsSequence() && b.size() > 0) {
    for (const auto& e : b) add(e);
  } else {
    w.fail(b, "base", "must be a scenario file or a non-empty list of them");
  }
  return out;
}

std::vector<fc::ControlMode> parse_modes(const Where& w, const YAML::Node& m) {
  std::vector<fc::ControlMode> out;
  if (!m.IsSequence() || m.size() == 0 || m.size() > 2) w.fail(m, "modes", "must be [timed], [event] or [timed, event]");
  for (const auto& e : m) {
    const std::string s = scalar_text(w, e, "modes");
    const fc::ControlMode mode = s == "timed" ? fc::ControlMode::kTimed
                                 : s == "event" ? fc::ControlMode::kEventBased
                                                : (w.fail(e, "modes", "unknown mode '" + s + "' (timed, event)"),
                                                   fc::ControlMode::kTimed);
    if (std::find(out.begin(), out.end(), mode) != out.end()) w.fail(e, "modes", "duplicate mode");
    out.push_back(mode);
  }
  return out;
}

bool valid_name(const std::string& n) {
  if (n.empty() || n.size() > 64) return false;
  return std::all_of(n.begin(), n.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

}  // namespace

Sweep load_sweep(const std::string& path) {
  Sweep sw;
  sw.path = path;
  const std::string text = read_text(path, "the sweep file");
  sw.file_hash = hex(fnv(text));
  const Where w{path};
  YAML::Node root;
  try {
    root = load_single_document(text, path, "a sweep file");
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) w.fail(root, "", "must be a map (name, base, modes, set, grid or random)");
  check_unique_keys(w, root, "");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != "name" && k != "base" && k != "modes" && k != "set" && k != "grid" && k != "random")
      w.fail(kv.first, k, "unknown key (known: name, base, modes, set, grid, random)");
  }
  sw.name = root["name"] ? scalar_text(w, root["name"], "name") : fsys::path(path).stem().string();
  if (!valid_name(sw.name))
    w.fail(root["name"] ? root["name"] : root, "name", "must be 1-64 characters of A-Z a-z 0-9 _ - .");
  if (!root["base"]) w.fail(root, "base", "required: the scenario file(s) to sweep");
  if (root["grid"] && root["random"]) w.fail(root["random"], "random", "give grid or random, not both");
  const fsys::path dir = fsys::path(path).parent_path();
  const std::vector<std::string> bases = base_files(w, root["base"], dir);
  std::optional<std::vector<fc::ControlMode>> modes;
  if (root["modes"]) modes = parse_modes(w, root["modes"]);
  Point fixed;
  if (root["set"]) {
    const YAML::Node& s = root["set"];
    if (!s.IsMap()) w.fail(s, "set", "must be a map of key: value");
    check_unique_keys(w, s, "set.");
    for (const auto& kv : s) {
      const std::string k = kv.first.as<std::string>();
      check_key(w, kv.first, k);
      fixed.push_back({k, scalar_text(w, kv.second, "set." + k)});
    }
  }
  std::vector<Point> points(1);
  if (root["grid"]) {
    const auto axes = parse_grid(w, root["grid"]);
    for (const Axis& a : axes) sw.axis_keys.push_back(a.key);
    points = grid_points(axes, w, root["grid"]);
  } else if (root["random"]) {
    int samples = 0;
    std::uint64_t seed = 0;
    const auto axes = parse_random(w, root["random"], samples, seed);
    for (const Axis& a : axes) sw.axis_keys.push_back(a.key);
    points = random_points(axes, samples, seed);
  }
  for (const std::string& base : bases) {
    const std::string base_text = read_text(base, "the base scenario '" + base + "'");
    const ScenarioFile base_sf = load_scenario_file(base);  // its own errors, with its lines
    const YAML::Node base_node = YAML::Load(base_text);
    const std::vector<fc::ControlMode> run_modes = modes ? *modes : base_sf.modes;
    const std::string base_dir = fsys::path(base).parent_path().string();
    for (const Point& p : points) {
      for (const fc::ControlMode mode : run_modes) {
        if (sw.runs.size() >= static_cast<std::size_t>(kMaxSweepRuns))
          w.fail(root, "", "expands to more than " + std::to_string(kMaxSweepRuns) + " runs");
        YAML::Node n = YAML::Clone(base_node);
        n.remove("expect");
        if (n["controller"] && n["controller"].IsMap()) n["controller"].remove("mode");
        for (const auto& v : fixed) set_yaml_key(n, v.key, v.value);
        for (const auto& v : p) set_yaml_key(n, v.key, v.value);
        n["modes"] = YAML::Load(std::string("[") + std::string(mode_key(mode)) + "]");
        if (!n["name"]) n["name"] = base_sf.name;
        SweepRun run;
        run.index = static_cast<int>(sw.runs.size());
        run.base = base;
        run.base_name = base_sf.name;
        run.mode = mode;
        run.axes = p;
        run.resolved_yaml = emit(n);
        try {
          const ScenarioFile sf = parse_scenario(run.resolved_yaml, base, base_dir);
          run.id = run_id(run.resolved_yaml, sf);
        } catch (const ScenarioError& e) {
          throw ScenarioError(path, 0, 0, e.key(),
                              "run " + std::to_string(run.index) + " (" + base_sf.name + ", " +
                                  std::string(mode_key(mode)) + ", " + describe(p) + "): " +
                                  e.message());
        }
        sw.runs.push_back(std::move(run));
      }
    }
  }
  return sw;
}

std::pair<int, int> parse_shard(const std::string& text) {
  int i = -1, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &extra) != 2 || n < 1 || n > kMaxSweepRuns ||
      i < 0 || i >= n)
    throw std::invalid_argument("--shard '" + text + "': expected I/N with 0 <= I < N <= " +
                                std::to_string(kMaxSweepRuns));
  return {i, n};
}

namespace {

std::string axes_json(const std::vector<SweepAxisValue>& axes) {
  std::string s = "{";
  for (std::size_t i = 0; i < axes.size(); ++i)
    s += (i ? ", " : "") + json_string(axes[i].key) + ": " + json_string(axes[i].value);
  return s + "}";
}

std::string sweep_fields(const Sweep& sw, const SweepRun& r) {
  return "{\"id\": " + json_string(r.id) + ", \"index\": " + std::to_string(r.index) +
         ", \"sweep\": " + json_string(sw.name) + ", \"sweep_file_hash\": " + json_string(sw.file_hash) +
         ", \"binary\": " + json_string(build_id()) + ", \"base\": " + json_string(r.base_name) +
         ", \"mode\": " + json_string(mode_key(r.mode)) + ", \"axes\": " + axes_json(r.axes) + "}";
}

std::string manifest_json(const Sweep& sw) {
  std::string s = "{\"format\": \"footfall-sweep-v1\", \"sweep\": " + json_string(sw.name) +
                  ", \"sweep_file\": " + json_string(sw.path) + ", \"sweep_file_hash\": " +
                  json_string(sw.file_hash) + ", \"binary\": " + json_string(build_id()) +
                  ", \"axes\": [";
  for (std::size_t i = 0; i < sw.axis_keys.size(); ++i) s += (i ? ", " : "") + json_string(sw.axis_keys[i]);
  s += "], \"runs\": [\n";
  for (std::size_t i = 0; i < sw.runs.size(); ++i) s += (i ? ",\n  " : "  ") + sweep_fields(sw, sw.runs[i]);
  return s + "\n]}\n";
}

void write_whole(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

// A result that resuming may keep: a run JSON of this id, complete.
bool has_result(const std::string& path, const std::string& id) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream os;
  os << in.rdbuf();
  try {
    const Json j = Json::parse(os.str());
    const Json* sw = j.find("sweep");
    return sw != nullptr && sw->at("id").as_string() == id && j.at("complete").as_bool();
  } catch (const std::exception&) {
    return false;
  }
}

// The name of the sweep whose manifest is in `out_dir` ("" when there is none or it is not one).
std::string sweep_in(const std::string& out_dir) {
  std::ifstream in(fsys::path(out_dir) / "sweep.json", std::ios::binary);
  if (!in) return "";
  std::ostringstream os;
  os << in.rdbuf();
  try {
    const Json j = Json::parse(os.str());
    const Json* format = j.find("format");
    if (format == nullptr || format->as_string() != "footfall-sweep-v1") return "";
    return j.at("sweep").as_string();
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

void write_manifest(const Sweep& sweep, const std::string& out_dir) {
  std::error_code ec;
  fsys::create_directories(fsys::path(out_dir) / "runs", ec);
  write_whole((fsys::path(out_dir) / "sweep.json").string(), manifest_json(sweep));
}

SweepReport run_sweep(const Sweep& sw, const SweepOptions& opt, std::ostream& out,
                      std::ostream& err) {
  SweepReport rep;
  if (opt.out_dir.empty()) {
    err << "footfall: error: sweep: --out DIR is required\n";
    rep.exit_code = 2;
    return rep;
  }
  const fsys::path runs_dir = fsys::path(opt.out_dir) / "runs";
  std::error_code ec;
  fsys::create_directories(runs_dir, ec);
  if (ec || !fsys::is_directory(runs_dir, ec)) {
    err << "footfall: error: cannot create '" << runs_dir.string() << "': "
        << (ec ? ec.message() : std::string("not a directory")) << "\n";
    rep.exit_code = 2;
    return rep;
  }
  // A directory that holds another sweep's results is not this sweep's: writing this manifest
  // would orphan them silently (the same sweep again, e.g. another shard or a resume, is fine).
  if (const std::string other = sweep_in(opt.out_dir); !other.empty() && other != sw.name) {
    err << "footfall: error: --out: '" << opt.out_dir << "' holds the results of sweep '" << other
        << "' (its sweep.json), not of sweep '" << sw.name
        << "': give another --out, or remove that directory first\n";
    rep.exit_code = 2;
    return rep;
  }
  try {
    write_manifest(sw, opt.out_dir);
  } catch (const std::exception& e) {
    err << "footfall: error: " << e.what() << "\n";
    rep.exit_code = 1;
    return rep;
  }
  std::vector<const SweepRun*> todo;
  for (const SweepRun& r : sw.runs) {
    if (r.index % opt.shards != opt.shard) continue;
    if (opt.resume && has_result((runs_dir / (r.id + ".json")).string(), r.id)) {
      ++rep.resumed;
      continue;
    }
    todo.push_back(&r);
  }
  const int threads = std::clamp<int>(
      opt.jobs > 0 ? opt.jobs : static_cast<int>(std::thread::hardware_concurrency()), 1,
      static_cast<int>(std::max<std::size_t>(1, todo.size())));
  if (opt.progress)
    err << "footfall: sweep '" << sw.name << "': " << todo.size() << " runs of shard "
        << opt.shard << "/" << opt.shards << " on " << threads << " thread(s)"
        << (rep.resumed ? " (" + std::to_string(rep.resumed) + " resumed)" : "") << "\n";
  std::mutex mu;
  std::atomic<int> stopped{0};
  const auto t0 = std::chrono::steady_clock::now();
  // One run of the shard; at an interrupt it starts nothing (the rest return at once).
  auto run_one = [&](std::size_t i, int /*slot*/) {
    if (opt.stop != nullptr && opt.stop->load() != 0) {
      stopped = opt.stop->load();
      return;
    }
    const SweepRun& r = *todo[i];
    RunReport rr;
    rr.scenario = r.base_name;
    rr.file = r.base;
    rr.mode = r.mode;
    rr.run_name = r.base_name + "/" + std::string(mode_key(r.mode));
    rr.key = r.id;
    try {
      const ScenarioFile sf =
          parse_scenario(r.resolved_yaml, r.base, fsys::path(r.base).parent_path().string());
      SimulationConfig cfg = sf.config_for(r.mode);
      cfg.record_trace = false;
      rr.duration = cfg.duration;
      rr.result = run_simulation(cfg, opt.stop);
      rr.state = rr.result.complete ? RunState::kDone
                 : rr.result.outcome == RunOutcome::kInterrupted ? RunState::kInterrupted
                                                                  : RunState::kFailed;
      if (!rr.result.complete) rr.error = rr.result.stop_reason;
    } catch (const std::exception& e) {
      rr.state = RunState::kFailed;
      rr.error = e.what();
      rr.result = SimulationResult{};
      rr.result.outcome = RunOutcome::kError;
      rr.result.stop_reason = rr.error;
    }
    if (rr.state == RunState::kInterrupted) {
      stopped = opt.stop != nullptr ? opt.stop->load() : 2;
      return;  // an interrupted run leaves no result (it is run again on resume)
    }
    std::string write_error;
    try {
      const std::string stem = (runs_dir / r.id).string();
      write_whole(stem + ".yaml", r.resolved_yaml);
      std::string json = run_json(rr);
      const auto close = json.find_last_of('}');
      json = json.substr(0, close) + ", \"sweep\": " + sweep_fields(sw, r) + "}\n";
      write_whole(stem + ".json", json);  // last: its presence means the run is recorded
    } catch (const std::exception& e) {
      write_error = e.what();
    }
    std::lock_guard<std::mutex> lock(mu);
    ++rep.ran;
    const bool ok = rr.state == RunState::kDone && write_error.empty();
    if (!ok) {
      ++rep.failed;
      rep.failed_ids.push_back(r.id);
      err << "footfall: run " << r.id << " (" << rr.run_name << ", " << describe(r.axes)
          << ") " << (write_error.empty() ? "failed: " + rr.error : write_error) << "\n";
    }
    if (opt.progress) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      err << "  [" << rep.ran << "/" << todo.size() << "] " << r.id << " " << rr.run_name << " "
          << describe(r.axes) << (ok ? " ok" : " FAILED");
      // Time left from the mean wall time per finished run and the threads in use.
      const double left = el / rep.ran * (static_cast<double>(todo.size()) - rep.ran);
      char t[64];
      std::snprintf(t, sizeof t, "  %.1f s, ~%.0f s left\n", el, left);
      err << t;
    }
  };
  detail::parallel_for(todo.size(), threads, run_one);
  std::sort(rep.failed_ids.begin(), rep.failed_ids.end());
  out << "sweep '" << sw.name << "' shard " << opt.shard << "/" << opt.shards << ": " << rep.ran
      << " ran, " << rep.resumed << " resumed, " << rep.failed << " failed, of "
      << sw.runs.size() << " runs in the sweep\n";
  rep.exit_code = stopped != 0 ? 128 + stopped : rep.failed > 0 ? 1 : 0;
  return rep;
}

int sweep_command(const SweepCommandOptions& o, std::ostream& out, std::ostream& err) {
  Sweep sw;
  SweepOptions run = o.run;
  try {
    sw = load_sweep(o.file);
    const auto [i, n] = parse_shard(o.shard);
    run.shard = i;
    run.shards = n;
  } catch (const std::exception& e) {
    err << "footfall: error: " << e.what() << "\n";
    return 2;
  }
  if (run.out_dir.empty()) {
    err << "footfall: error: sweep: --out DIR is required\n";
    return 2;
  }
  if (run.jobs < 0 || run.jobs > 4096) {
    err << "footfall: error: sweep: --jobs " << run.jobs << " must be in [0, 4096] (0 = all cores)\n";
    return 2;
  }
  if (o.slurm) return write_slurm(sw, run.out_dir, o.slurm_options, out, err).exit_code;
  return run_sweep(sw, run, out, err).exit_code;
}

int merge_command(const MergeOptions& o, std::ostream& out, std::ostream& err) {
  return merge_sweep(o, out, err).exit_code;
}

}  // namespace footfall::scenarios
