// Outputs are written whole or not at all: an AtomicFile writes to a temporary file beside the
// target (`<target>.tmp.<pid>.<n>`), and commit() flushes it, fsyncs it, renames it into place
// and fsyncs the directory; if it is destroyed uncommitted (an exception, an early return) or
// any step fails, the temporary is removed and any earlier file at the target is untouched.
// Every error names the target path and the system's reason (errno), e.g.
//   cannot write 'out/summary.json': No space left on device
//   cannot write 'out/x.json': cannot create 'out/x.json.tmp.12.3': Not a directory
// Only a new file or an existing regular file is ever replaced: the constructor refuses, and
// commit() checks again just before the rename, any other kind of file at the target (device,
// FIFO, socket, directory, symbolic link -- a link is not followed, renaming would replace the
// link itself), e.g.
//   cannot write '/dev/full': it is a character device (footfall writes only new files or
//   replaces regular files)
// Writes go through FdOutBuf (a streambuf over a POSIX descriptor), so a full disk is reported
// as ENOSPC, not as a generic stream failure.
#pragma once

#include <array>
#include <cstdio>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

namespace footfall::scenarios {

// A buffered std::streambuf writing to a file descriptor it does not own. The first failing
// write(2) is remembered (error(): its errno, 0 = none) and every later write fails too.
class FdOutBuf : public std::streambuf {
 public:
  explicit FdOutBuf(int fd) : fd_(fd) { setp(buf_.data(), buf_.data() + buf_.size()); }
  FdOutBuf(const FdOutBuf&) = delete;
  FdOutBuf& operator=(const FdOutBuf&) = delete;
  int error() const { return error_; }
  // Writes out the buffer; false on error.
  bool flush_all() { return sync() == 0; }

 protected:
  int_type overflow(int_type ch) override;
  int sync() override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;

 private:
  bool write_all(const char* p, std::size_t n);
  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buf_{};
};

class AtomicFile {
 public:
  // Throws std::runtime_error naming the path if the temporary cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, fsyncs, renames into place. Throws std::runtime_error naming the path and the
  // reason on failure (then nothing is at the target that was not there before, and the
  // temporary is gone).
  void commit();
  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return tmp_; }

 private:
  [[noreturn]] void fail(const std::string& what, int err);
  std::string path_, tmp_;
  int fd_;  // the temporary, open until commit() or destruction
  FdOutBuf buf_;
  std::ostream out_;
  bool done_ = false;
};

// What is at `path` when footfall may not replace it: "a character device", "a block device",
// "a FIFO (named pipe)", "a socket", "a directory", "a symbolic link"; "" when the path is
// absent or a regular file. lstat(2): never follows a link.
std::string output_path_problem(const std::string& path);

// Removes the temporaries of every AtomicFile alive now (async-signal-safe: unlink(2) of
// names kept in lock-free slots; for the handlers of interrupt.hpp, before the process dies by
// a signal). At most 256 are tracked at once; beyond that a temporary is only removed by
// AtomicFile itself or by the next suite run in its directory.
void remove_live_temporaries() noexcept;

// The temporaries AtomicFile makes for `target` are named target + kAtomicTempMarker + ...
inline constexpr std::string_view kAtomicTempMarker = ".tmp.";

// Test hook: a simulated full disk. After `bytes` more bytes have been written through
// FdOutBuf in this process, every further write fails with ENOSPC, exactly as write(2) on a
// full disk. bytes < 0 turns it off (the default). Thread-safe. The `footfall` command line
// sets it from the hidden option --fault-disk-budget BYTES.
void set_simulated_disk_budget(long long bytes);

// Writes a CSV row of doubles with round-trip precision (%.17g): equal values give equal text,
// so traces can be compared byte for byte.
void write_csv_row(std::ostream& out, const std::vector<double>& row);
void write_csv_header(std::ostream& out, const std::vector<std::string>& columns);

// The bytes of a file ("" when it cannot be opened; then *ok = false, else true).
std::string read_file_bytes(const std::string& path, bool* ok = nullptr);

}  // namespace footfall::scenarios
