// The terrain text format (terrain_text.hpp).
#include "footfall/model/terrain_text.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace footfall::model {
namespace {

constexpr int kMaxDepth = 16;  // the message below says 16
constexpr long long kMaxCount = 10000;

void put(std::string& s, double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, " %.17g", v);
  s += buf;
}

void write(std::string& s, const TerrainSpec& spec) {
  std::visit(
      [&s](const auto& p) {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, FlatParams>) {
          s += "flat";
          put(s, p.height);
        } else if constexpr (std::is_same_v<T, StepParams>) {
          s += "step";
          for (double v : {p.x_edge, p.height_before, p.height_after, p.smoothing_width}) put(s, v);
        } else if constexpr (std::is_same_v<T, SlopeParams>) {
          s += "slope";
          for (double v : {p.normal.x(), p.normal.y(), p.normal.z(), p.height_at_origin}) put(s, v);
        } else if constexpr (std::is_same_v<T, RoughParams>) {
          s += "rough";
          put(s, p.amplitude);
          put(s, p.correlation_length);
          s += ' ';
          s += std::to_string(p.seed);
          s += ' ';
          s += std::to_string(p.num_waves);
          put(s, p.mean_height);
        } else if constexpr (std::is_same_v<T, BoxesParams>) {
          s += "boxes";
          put(s, p.base_height);
          put(s, p.edge_width);
          s += ' ';
          s += std::to_string(p.blocks.size());
          for (const Block& b : p.blocks) {
            s += "\n  block";
            for (double v : {b.x_min, b.x_max, b.y_min, b.y_max, b.top}) put(s, v);
          }
        } else {
          static_assert(std::is_same_v<T, CompositeParams>);
          s += "composite ";
          s += std::to_string(p.parts.size());
          for (const TerrainSpec& part : p.parts) {
            s += '\n';
            write(s, part);
          }
        }
      },
      spec.params);
}

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  std::string_view token() {
    skip();
    if (pos_ >= text_.size()) {
      ++count_;  // the token that is missing
      fail("end of file", "more");
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !space(text_[pos_]) && text_[pos_] != '#') ++pos_;
    ++count_;
    last_ = text_.substr(start, pos_ - start);
    return last_;
  }
  double number() {
    const std::string t(token());
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || errno == ERANGE || !(v == v) ||
        v == std::numeric_limits<double>::infinity() || v == -std::numeric_limits<double>::infinity())
      fail(t, "a finite number");
    return v;
  }
  long long whole(long long lo, long long hi) {
    const std::string t(token());
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (end != t.c_str() + t.size() || t.empty() || errno == ERANGE || v < lo || v > hi) {
      std::string what = "a whole number in [";  // appended: GCC 12's -Wrestrict misfires on +
      what += std::to_string(lo);
      what += ", ";
      what += std::to_string(hi);
      what += ']';
      fail(t, what);
    }
    return v;
  }
  void expect(std::string_view word) {
    if (const std::string_view t = token(); t != word) {
      std::string what = "'";
      what += word;
      what += '\'';
      fail(t, what);
    }
  }
  void end() {
    skip();
    if (pos_ < text_.size()) {
      token();
      fail(last_, "the end of the file (one terrain per file)");
    }
  }
  [[noreturn]] void fail(std::string_view got, const std::string& expected) const {
    std::string msg = "terrain file: token ";
    msg += std::to_string(count_);
    msg += " ('";
    msg += got.substr(0, 40);
    msg += "'): expected ";
    msg += expected;
    throw std::invalid_argument(msg);
  }

 private:
  static bool space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
  void skip() {
    while (pos_ < text_.size()) {
      if (space(text_[pos_])) {
        ++pos_;
      } else if (text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }
  std::string_view text_;
  std::size_t pos_ = 0;
  int count_ = 0;
  std::string_view last_;
};

TerrainSpec read(Reader& in, int depth) {
  if (depth > kMaxDepth) in.fail("composite", "at most 16 nested composites");
  const std::string kind(in.token());
  TerrainSpec spec;
  if (kind == "flat") {
    spec.params = FlatParams{in.number()};
  } else if (kind == "step") {
    StepParams p;
    p.x_edge = in.number();
    p.height_before = in.number();
    p.height_after = in.number();
    p.smoothing_width = in.number();
    spec.params = p;
  } else if (kind == "slope") {
    SlopeParams p;
    p.normal.x() = in.number();
    p.normal.y() = in.number();
    p.normal.z() = in.number();
    p.height_at_origin = in.number();
    spec.params = p;
  } else if (kind == "rough") {
    RoughParams p;
    p.amplitude = in.number();
    p.correlation_length = in.number();
    p.seed = static_cast<std::uint64_t>(in.whole(0, std::numeric_limits<long long>::max()));
    p.num_waves = static_cast<int>(in.whole(0, 1 << 20));
    p.mean_height = in.number();
    spec.params = p;
  } else if (kind == "boxes") {
    BoxesParams p;
    p.base_height = in.number();
    p.edge_width = in.number();
    const long long n = in.whole(0, kMaxCount);
    for (long long i = 0; i < n; ++i) {
      in.expect("block");
      Block b;
      b.x_min = in.number();
      b.x_max = in.number();
      b.y_min = in.number();
      b.y_max = in.number();
      b.top = in.number();
      p.blocks.push_back(b);
    }
    spec.params = std::move(p);
  } else if (kind == "composite") {
    CompositeParams p;
    const long long n = in.whole(1, kMaxCount);
    for (long long i = 0; i < n; ++i) p.parts.push_back(read(in, depth + 1));
    spec.params = std::move(p);
  } else {
    in.fail(kind, "a terrain kind: flat, step, slope, rough, boxes or composite");
  }
  return spec;
}

}  // namespace

std::string terrain_text(const TerrainSpec& spec) {
  std::string s = "footfall-terrain 1\n";
  write(s, spec);
  s += '\n';
  return s;
}

TerrainSpec parse_terrain_text(std::string_view text) {
  Reader in(text);
  in.expect("footfall-terrain");
  in.expect("1");
  TerrainSpec spec = read(in, 0);
  in.end();
  return spec;
}

}  // namespace footfall::model
