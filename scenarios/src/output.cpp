#include "footfall/scenarios/output.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace footfall::scenarios {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  out_.open(tmp_, std::ios::out | std::ios::trunc);
  if (!out_)
    throw std::runtime_error("cannot write '" + path_ + "': cannot create '" + tmp_ +
                             "': " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
    committed_ = true;
    throw std::runtime_error("cannot write '" + path_ + "': write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  committed_ = true;
  if (ec) {
    std::filesystem::remove(tmp_, ec);
    throw std::runtime_error("cannot write '" + path_ + "': rename failed: " + ec.message());
  }
}

void write_csv_row(std::ostream& out, const std::vector<double>& row) {
  std::array<char, 32> buf;
  for (size_t i = 0; i < row.size(); ++i) {
    std::snprintf(buf.data(), buf.size(), "%.17g", row[i]);
    if (i) out << ',';
    out << buf.data();
  }
  out << '\n';
}

void write_csv_header(std::ostream& out, const std::vector<std::string>& columns) {
  for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
}

}  // namespace footfall::scenarios
