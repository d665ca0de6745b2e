#include "footfall/scenarios/output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace footfall::scenarios {
namespace {

std::atomic<long long> g_disk_budget{-1};  // bytes left on the simulated disk; < 0: off
std::atomic<unsigned long> g_temp_counter{0};

std::string temp_name(const std::string& path) {
  return path + std::string(kAtomicTempMarker) + std::to_string(::getpid()) + "." +
         std::to_string(g_temp_counter.fetch_add(1));
}

// How many of n bytes the simulated disk still takes (all when the hook is off).
std::size_t budget_take(std::size_t n) {
  long long left = g_disk_budget.load();
  for (;;) {
    if (left < 0) return n;
    const long long take = std::min<long long>(left, static_cast<long long>(n));
    if (g_disk_budget.compare_exchange_weak(left, left - take)) return static_cast<std::size_t>(take);
  }
}

const char* kReplaceRule = " (footfall writes only new files or replaces regular files)";

void refuse_non_regular(const std::string& path) {
  const std::string why = output_path_problem(path);
  if (!why.empty())
    throw std::runtime_error("cannot write '" + path + "': it is " + why + kReplaceRule);
}

int open_temp(const std::string& path, const std::string& tmp) {
  refuse_non_regular(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write '" + path + "': cannot create '" + tmp +
                             "': " + std::strerror(errno));
  return fd;
}

}  // namespace

std::string output_path_problem(const std::string& path) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0) return "";  // absent (or unreachable: creating says why)
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (S_ISDIR(st.st_mode)) return "a directory";
  if (S_ISLNK(st.st_mode)) return "a symbolic link";
  return "not a regular file";
}

void set_simulated_disk_budget(long long bytes) { g_disk_budget.store(bytes < 0 ? -1 : bytes); }

// ---------------------------------------------------------------------------------------------
bool FdOutBuf::write_all(const char* p, std::size_t n) {
  if (error_ != 0) return false;
  while (n > 0) {
    const std::size_t allowed = budget_take(n);
    if (allowed == 0) {
      error_ = ENOSPC;  // the simulated disk is full
      return false;
    }
    const ssize_t w = ::write(fd_, p, allowed);
    if (w < 0) {
      if (errno == EINTR) continue;
      error_ = errno;
      return false;
    }
    if (w == 0) {
      error_ = EIO;
      return false;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

int FdOutBuf::sync() {
  const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
  const bool ok = write_all(pbase(), n);
  setp(buf_.data(), buf_.data() + buf_.size());
  return ok ? 0 : -1;
}

FdOutBuf::int_type FdOutBuf::overflow(int_type ch) {
  if (sync() != 0) return traits_type::eof();
  if (!traits_type::eq_int_type(ch, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(ch);
    pbump(1);
  }
  return traits_type::not_eof(ch);
}

std::streamsize FdOutBuf::xsputn(const char* s, std::streamsize n) {
  if (error_ != 0) return 0;
  const std::streamsize room = epptr() - pptr();
  if (n <= room) {
    std::memcpy(pptr(), s, static_cast<std::size_t>(n));
    pbump(static_cast<int>(n));
    return n;
  }
  if (sync() != 0) return 0;
  if (n < static_cast<std::streamsize>(buf_.size())) {
    std::memcpy(pptr(), s, static_cast<std::size_t>(n));
    pbump(static_cast<int>(n));
    return n;
  }
  return write_all(s, static_cast<std::size_t>(n)) ? n : 0;
}

// ---------------------------------------------------------------------------------------------
// The temporaries of the AtomicFiles alive now, for remove_live_temporaries() (a signal
// handler): fixed slots of lock-free atomic pointers to each AtomicFile's own tmp_ text.
namespace {
constexpr int kTempSlots = 256;
std::array<std::atomic<const char*>, kTempSlots> g_live_temps{};
static_assert(std::atomic<const char*>::is_always_lock_free,
              "the signal handler needs lock-free atomics (async-signal-safe)");

void track_temp(const char* path) {
  for (auto& slot : g_live_temps) {
    const char* expected = nullptr;
    if (slot.compare_exchange_strong(expected, path)) return;
  }  // all slots taken: that temporary is only removed by the normal paths
}

void untrack_temp(const char* path) {
  for (auto& slot : g_live_temps) {
    const char* expected = path;
    if (slot.compare_exchange_strong(expected, nullptr)) return;
  }
}
}  // namespace

void remove_live_temporaries() noexcept {
  for (auto& slot : g_live_temps)
    if (const char* p = slot.load()) (void)::unlink(p);
}

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(temp_name(path_)), fd_(open_temp(path_, tmp_)), buf_(fd_),
      out_(&buf_) {
  track_temp(tmp_.c_str());
}

AtomicFile::~AtomicFile() {
  untrack_temp(tmp_.c_str());
  if (done_) return;
  ::close(fd_);
  ::unlink(tmp_.c_str());
}

void AtomicFile::fail(const std::string& what, int err) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_.c_str());
  done_ = true;
  throw std::runtime_error("cannot write '" + path_ + "': " + what +
                           (err > 0    ? std::string(std::strerror(err))
                            : err == 0 ? std::string("failed")
                                       : std::string()));
}

void AtomicFile::commit() {
  if (done_) throw std::logic_error("AtomicFile::commit: '" + path_ + "' already committed");
  out_.flush();
  if (!buf_.flush_all() || buf_.error() != 0 || !out_) fail("", buf_.error());
  if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) fail("fsync: ", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0 && errno != EINTR) fail("close: ", errno);
  // The last line of defence: something other than a regular file may have appeared at the
  // target while the output was written.
  if (const std::string why = output_path_problem(path_); !why.empty())
    fail("it is " + why + kReplaceRule, -1);
  untrack_temp(tmp_.c_str());  // from here on the name is the target's (a signal keeps it)
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) fail("rename: ", errno);
  done_ = true;
  // Make the rename itself durable (best effort: not every file system supports it).
  std::filesystem::path dir = std::filesystem::path(path_).parent_path();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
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

std::string read_file_bytes(const std::string& path, bool* ok) {
  std::ifstream in(path, std::ios::binary);
  if (ok) *ok = static_cast<bool>(in);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace footfall::scenarios
