// A small JSON reader for what footfall writes itself (the suite's run JSON and summary.json):
// the resume logic reads earlier results back, and tests check the files through it. Numbers
// are parsed with strtod (so "%.17g" text round-trips bit for bit); null reads as null.
// json_string() and json_number() are the writers' string quoting and number format (suite,
// sweeps, robot defaults).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace footfall::scenarios {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  Type type() const { return type_; }
  bool is_null() const { return type_ == Type::kNull; }
  bool is_object() const { return type_ == Type::kObject; }
  bool is_array() const { return type_ == Type::kArray; }
  // Typed access; throw std::runtime_error on the wrong type.
  bool as_bool() const;
  double as_number() const;  // null reads as NaN (footfall writes non-finite numbers as null)
  const std::string& as_string() const;
  const std::vector<Json>& items() const;                           // array
  const std::vector<std::pair<std::string, Json>>& members() const;  // object, file order
  // Object member, or nullptr (also for a non-object).
  const Json* find(std::string_view key) const;
  // Object member; throws std::runtime_error naming the key if missing.
  const Json& at(std::string_view key) const;

  // Throws std::runtime_error("json: offset N: ...") on malformed text or trailing garbage.
  static Json parse(std::string_view text);

 private:
  friend class JsonParser;
  Type type_ = Type::kNull;
  bool b_ = false;
  double n_ = 0;
  std::string s_;
  std::vector<Json> a_;
  std::vector<std::pair<std::string, Json>> o_;
};

// `s` as a JSON string literal: quotes, backslash, \n \t \r escaped, other control
// characters as \u00XX; bytes >= 0x20 (UTF-8 included) as they are.
std::string json_string(std::string_view s);

// `v` as a JSON number with 17 significant digits (round-trips bit for bit through parse());
// non-finite values as null.
std::string json_number(double v);

}  // namespace footfall::scenarios
