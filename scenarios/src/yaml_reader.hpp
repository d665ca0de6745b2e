// Strict YAML reading for scenario files (private to scenarios/; scenario_file.hpp has the
// format): every key of a map must be asked for (Map::done() refuses the first unknown one,
// suggesting the nearest known key), values are typed and range-checked (Range, number(),
// integer(), boolean(), string(), choice(), vector3()), and every refusal is a ScenarioError at
// the offending node's line and column, naming the key's full path ("estimator.height.variance").
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <charconv>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/estimator/param_table.hpp"
#include "footfall/scenarios/scenario_file.hpp"

namespace footfall::scenarios::detail {

constexpr double kInf = std::numeric_limits<double>::infinity();


struct Ctx {
  std::string source;
  std::string base_dir;
  mutable int terrains = 0;  // terrain maps read so far (composite parts included)
  // The --set KEY=VALUE overrides applied to the document: a refusal of a key they set (or of
  // a key under one) names the override, not a position in the file that does not hold it.
  const ScenarioOverrides* overrides = nullptr;
  const std::pair<std::string, std::string>* override_of(const std::string& key) const {
    if (overrides == nullptr || key.empty()) return nullptr;
    const std::pair<std::string, std::string>* found = nullptr;
    for (const auto& kv : *overrides) {
      const std::string& k = kv.first;
      if (key == k || (key.size() > k.size() && key.compare(0, k.size(), k) == 0 &&
                       (key[k.size()] == '.' || key[k.size()] == '[')))
        found = &kv;  // the last one given wins, as it does when applied
    }
    return found;
  }
};

// A scalar for a message: quoted, long ones cut (the message stays one readable line).
// (Appended piece by piece: GCC 12 inlines "'" + text into a false -Wrestrict warning.)
inline std::string quote(const std::string& text) {
  constexpr std::size_t kMax = 60;
  std::string q = "'";
  if (text.size() <= kMax) {
    q += text;
    q += '\'';
    return q;
  }
  q.append(text, 0, kMax);
  q += "...' (";
  q += std::to_string(text.size());
  q += " characters)";
  return q;
}

[[noreturn]] inline void fail_at(const Ctx& ctx, const YAML::Mark& mark, const std::string& key,
                          const std::string& message) {
  if (const auto* o = ctx.override_of(key)) {
    std::string m = message;  // appended piecewise (GCC 12 -Wrestrict)
    m += " (set by --set ";
    m += o->first;
    m += "=";
    m += o->second;
    m += ")";
    throw ScenarioError(ctx.source, 0, 0, key, m);
  }
  if (mark.is_null()) throw ScenarioError(ctx.source, 0, 0, key, message);
  throw ScenarioError(ctx.source, mark.line + 1, mark.column + 1, key, message);
}

inline std::string type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Scalar: return n.Tag() == "!" ? "a string" : "a scalar";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a map";
    default: return "an undefined value";
  }
}

inline int edit_distance(std::string_view a, std::string_view b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

inline std::string suggest(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  int best_d = 1 << 30;
  for (const auto& k : known) {
    const int d = edit_distance(key, k);
    if (d < best_d) best_d = d, best = k;
  }
  std::string s;
  if (!best.empty() && best_d <= std::max<int>(2, static_cast<int>(key.size()) / 3))
    s = " (did you mean '" + best + "'?)";
  s += "; known keys:";
  for (size_t i = 0; i < known.size(); ++i) s += (i ? ", " : " ") + known[i];
  return s;
}

// A value range (the parameter tables' type, estimator/param_table.hpp): the bounds are
// inclusive unless marked open; +-inf means unbounded; the value must be finite.
using Range = estimator::ParamRange;
// "must be in (0, 1] m", "must be >= 0", as the tables' messages.
inline std::string range_rule(const Range& r, std::string_view unit) {
  return "must be " + estimator::detail::rule_text(estimator::ParamKind::kReal, r, unit, {});
}
using estimator::detail::closed;
using estimator::detail::lopen;
using estimator::detail::open;
using estimator::detail::ropen;
inline Range nonnegative() { return {0, kInf, false, false}; }

class Map {
 public:
  Map(const Ctx& ctx, const YAML::Node& node, std::string path)
      : ctx_(ctx), node_(node), path_(std::move(path)) {
    if (node.IsNull()) return;  // an empty section
    if (!node.IsMap())
      fail_at(ctx, node.Mark(), path_, "expected a map of keys, got " + type_name(node));
    for (auto it = node.begin(); it != node.end(); ++it) {
      // Copies: yaml-cpp's iterator-> returns a temporary proxy, so a reference to its
      // `first` dangles at the end of the statement (ASan: stack-use-after-scope).
      const YAML::Node k = it->first;
      const YAML::Node v = it->second;
      if (!k.IsScalar())
        fail_at(ctx, k.Mark(), path_, "keys must be plain names, got " + type_name(k));
      const std::string& name = k.Scalar();  // owned by the document, which outlives us
      if (name.size() > kMaxScenarioKeyLength)
        fail_at(ctx, k.Mark(), path_,
                "key " + quote(name) + " is longer than " + std::to_string(kMaxScenarioKeyLength) +
                    " characters");
      const auto [first, fresh] = index_.emplace(name, entries_.size());
      if (!fresh)
        fail_at(ctx, k.Mark(), join(name),
                "duplicate key (first given on line " +
                    std::to_string(entries_[first->second].key_node.Mark().line + 1) + ")");
      entries_.push_back({name, k, v, false});
    }
  }

  const std::string& path() const { return path_; }
  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const Ctx& ctx() const { return ctx_; }
  const YAML::Node& node() const { return node_; }
  YAML::Mark mark() const { return node_.Mark(); }

  // The value under `key` (marks the key as known), or nullptr.
  const YAML::Node* get(const std::string& key) {
    // Once, in the order first asked for (the top level asks for `name` and `robot` twice).
    if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
    const auto it = index_.find(key);
    if (it == index_.end()) return nullptr;
    Entry& e = entries_[it->second];
    e.used = true;
    return &e.value;
  }
  bool has(const std::string& key) const { return index_.count(key) != 0; }
  YAML::Mark key_mark(const std::string& key) const {
    const auto it = index_.find(key);
    return it == index_.end() ? node_.Mark() : entries_[it->second].key_node.Mark();
  }

  // Rejects the first key never asked for.
  void done() const {
    for (const auto& e : entries_)
      if (!e.used) fail_at(ctx_, e.key_node.Mark(), join(e.key), "unknown key" + suggest(e.key, known_));
  }

  struct Entry {
    std::string key;
    YAML::Node key_node, value;
    bool used = false;
  };
  std::vector<Entry>& entries() { return entries_; }

 private:
  const Ctx& ctx_;
  YAML::Node node_;
  std::string path_;
  std::vector<Entry> entries_;
  std::map<std::string, std::size_t> index_;  // key -> entries_ index
  std::vector<std::string> known_;
};

inline double to_number(const Ctx& ctx, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar() || n.Tag() == "!")
    fail_at(ctx, n.Mark(), key, "expected a number, got " + type_name(n));
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(ctx, n.Mark(), key, "expected a number, got " + quote(n.Scalar()));
  }
  if (!std::isfinite(v)) fail_at(ctx, n.Mark(), key, "must be finite, got " + quote(n.Scalar()));
  return v;
}

inline void check_range(const Ctx& ctx, const YAML::Node& n, const std::string& key, double v,
                 const Range& r, std::string_view unit) {
  if (!r.contains(v)) fail_at(ctx, n.Mark(), key, range_rule(r, unit) + ", got " + format_number(v));
}

inline bool number(Map& m, const std::string& key, double& out, const Range& r, std::string_view unit = "") {
  const YAML::Node* n = m.get(key);
  if (!n) return false;
  const std::string path = m.join(key);
  const double v = to_number(m.ctx(), *n, path);
  check_range(m.ctx(), *n, path, v, r, unit);
  out = v;
  return true;
}

template <class Int>
inline bool integer(Map& m, const std::string& key, Int& out, long long lo, long long hi) {
  const YAML::Node* n = m.get(key);
  if (!n) return false;
  const std::string path = m.join(key);
  if (!n->IsScalar() || n->Tag() == "!")
    fail_at(m.ctx(), n->Mark(), path, "expected an integer, got " + type_name(*n));
  // Decimal digits with an optional sign only: yaml-cpp would read 010 as octal 8 and 0x10 as
  // 16 (YAML 1.1's forms), which no one writing encoder counts means.
  const std::string& text = n->Scalar();
  long long v = 0;
  const std::size_t digits_from = !text.empty() && (text[0] == '-' || text[0] == '+') ? 1 : 0;
  const char* first = text.data() + digits_from;
  const char* last = text.data() + text.size();
  const auto r = std::from_chars(first, last, v);
  if (digits_from == text.size() || *first < '0' || *first > '9' || r.ec != std::errc() ||
      r.ptr != last)
    fail_at(m.ctx(), n->Mark(), path, "expected an integer, got " + quote(text) + " (decimal digits)");
  if (digits_from == 1 && text[0] == '-') v = -v;
  if (v < lo || v > hi)
    fail_at(m.ctx(), n->Mark(), path,
            "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                std::to_string(v));
  out = static_cast<Int>(v);
  return true;
}

inline bool boolean(Map& m, const std::string& key, bool& out) {
  const YAML::Node* n = m.get(key);
  if (!n) return false;
  const std::string path = m.join(key);
  if (!n->IsScalar() || n->Tag() == "!")
    fail_at(m.ctx(), n->Mark(), path, "expected true or false, got " + type_name(*n));
  try {
    out = n->as<bool>();
  } catch (const YAML::Exception&) {
    fail_at(m.ctx(), n->Mark(), path, "expected true or false, got " + quote(n->Scalar()));
  }
  return true;
}

inline bool string(Map& m, const std::string& key, std::string& out) {
  const YAML::Node* n = m.get(key);
  if (!n) return false;
  if (!n->IsScalar()) fail_at(m.ctx(), n->Mark(), m.join(key), "expected a string, got " + type_name(*n));
  out = n->Scalar();
  return true;
}

// One of `names` (returns its index), or -1 when absent.
inline int choice(Map& m, const std::string& key, const std::vector<std::string>& names) {
  const YAML::Node* n = m.get(key);
  if (!n) return -1;
  const std::string path = m.join(key);
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + names[i];
  if (!n->IsScalar()) fail_at(m.ctx(), n->Mark(), path, "expected one of " + list + ", got " + type_name(*n));
  for (size_t i = 0; i < names.size(); ++i)
    if (n->Scalar() == names[i]) return static_cast<int>(i);
  fail_at(m.ctx(), n->Mark(), path, "must be one of " + list + ", got " + quote(n->Scalar()));
}

// A 3-vector: [x, y, z], or one number for all three.
inline bool vector3(Map& m, const std::string& key, Eigen::Vector3d& out, const Range& r,
             std::string_view unit = "") {
  const YAML::Node* n = m.get(key);
  if (!n) return false;
  const std::string path = m.join(key);
  if (n->IsScalar()) {
    const double v = to_number(m.ctx(), *n, path);
    check_range(m.ctx(), *n, path, v, r, unit);
    out.setConstant(v);
    return true;
  }
  if (!n->IsSequence() || n->size() != 3)
    fail_at(m.ctx(), n->Mark(), path,
            "expected a number or a sequence of 3 numbers, got " +
                (n->IsSequence() ? "a sequence of " + std::to_string(n->size()) : type_name(*n)));
  for (int i = 0; i < 3; ++i) {
    const YAML::Node e = (*n)[i];
    const std::string p = path + "[" + std::to_string(i) + "]";
    const double v = to_number(m.ctx(), e, p);
    check_range(m.ctx(), e, p, v, r, unit);
    out[i] = v;
  }
  return true;
}

// Runs a validate()-style check, turning its exception into a ScenarioError at `mark`.
template <class F>
inline void wrap(const Ctx& ctx, const YAML::Mark& mark, const std::string& key, F&& f) {
  try {
    f();
  } catch (const ScenarioError&) {
    throw;
  } catch (const std::exception& e) {
    fail_at(ctx, mark, key, e.what());
  }
}

}  // namespace footfall::scenarios::detail
