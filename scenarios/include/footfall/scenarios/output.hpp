// Outputs are written whole or not at all: an AtomicFile writes to a temporary file beside the
// target and renames it into place on commit(); if it is destroyed uncommitted (an exception,
// an early return) the temporary is removed and any earlier file at the target is untouched.
#pragma once

#include <cstdio>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace footfall::scenarios {

class AtomicFile {
 public:
  // Throws std::runtime_error naming the path if the temporary cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Flushes, checks the stream, renames into place. Throws std::runtime_error on failure
  // (then nothing is at the target that was not there before).
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes a CSV row of doubles with round-trip precision (%.17g): equal values give equal text,
// so traces can be compared byte for byte.
void write_csv_row(std::ostream& out, const std::vector<double>& row);
void write_csv_header(std::ostream& out, const std::vector<std::string>& columns);

}  // namespace footfall::scenarios
