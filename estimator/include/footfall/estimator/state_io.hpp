// Flat state snapshots: every mutable member of the estimator's components is written to
// (and read back from) a vector of doubles, so a saved state restores bit-identically
// (doubles are copied, never printed). Booleans, enums and counters are stored as doubles;
// counters stay exact below 2^53.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace footfall::estimator {

// Appends values to a caller-owned vector.
class StateWriter {
 public:
  explicit StateWriter(std::vector<double>& out) : out_(out) {}
  void put(double v) { out_.push_back(v); }
  void put_bool(bool v) { out_.push_back(v ? 1.0 : 0.0); }
  void put_int(std::int64_t v) { out_.push_back(static_cast<double>(v)); }
  // Size first, then the entries, so a reader can check the dimension.
  void put_vector(const Eigen::VectorXd& v);

 private:
  std::vector<double>& out_;
};

// Reads values back in the order they were written. Throws std::invalid_argument on
// truncated data or a value that cannot be what the writer stored (e.g. a size mismatch).
class StateReader {
 public:
  explicit StateReader(std::span<const double> in) : in_(in) {}
  double get();
  bool get_bool();
  std::int64_t get_int();
  // Reads into v, whose size must already equal the stored size.
  void get_vector(Eigen::VectorXd& v);
  bool at_end() const { return pos_ == in_.size(); }
  std::size_t position() const { return pos_; }

 private:
  std::span<const double> in_;
  std::size_t pos_ = 0;
};

}  // namespace footfall::estimator
