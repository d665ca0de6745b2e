// The Slurm job-array scripts of a sweep and their submission (sweep.hpp).
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>
#include <string>

#include "footfall/scenarios/output.hpp"
#include "footfall/scenarios/sweep.hpp"

namespace footfall::scenarios {
namespace {

namespace fsys = std::filesystem;

// POSIX shell single-quoting.
std::string sq(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string absolute(const std::string& p) { return fsys::absolute(p).lexically_normal().string(); }

std::string self_exe() {
  std::array<char, 4096> buf{};
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  return n > 0 ? std::string(buf.data(), static_cast<std::size_t>(n)) : std::string("footfall");
}

void write_script(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
  fsys::permissions(path, fsys::perms::owner_exec | fsys::perms::group_exec, fsys::perm_options::add);
}

// Runs `command` (a shell line), returns its stdout's first line; rc = exit status.
std::string run_capture(const std::string& command, int& rc) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) {
    rc = -1;
    return out;
  }
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) out += buf.data();
  const int st = ::pclose(p);
  rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  if (const auto nl = out.find('\n'); nl != std::string::npos) out.resize(nl);
  return out;
}

}  // namespace

SlurmReport write_slurm(const Sweep& sw, const std::string& out_dir, const SlurmOptions& o,
                        std::ostream& out, std::ostream& err) {
  SlurmReport rep;
  const int runs = static_cast<int>(sw.runs.size());
  const int shards = o.shards > 0 ? std::min(o.shards, runs) : std::min(runs, 1000);
  if (runs == 0 || o.array_max < 0 || o.cpus_per_task < 1 || o.cpus_per_task > 1024) {
    err << "footfall: error: --slurm: " << (runs == 0 ? "the sweep has no runs" : "bad --array-max or --cpus-per-task") << "\n";
    rep.exit_code = 2;
    return rep;
  }
  for (const std::string* v : {&o.partition, &o.time_limit}) {
    for (char c : *v) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == ',')) {
        err << "footfall: error: --slurm: '" << *v << "' is not a partition name or time limit\n";
        rep.exit_code = 2;
        return rep;
      }
    }
  }
  const std::string dir = absolute(out_dir);
  const fsys::path sdir = fsys::path(dir) / "slurm";
  std::error_code ec;
  fsys::create_directories(sdir / "logs", ec);
  if (ec) {
    err << "footfall: error: cannot create '" << (sdir / "logs").string() << "': " << ec.message() << "\n";
    rep.exit_code = 2;
    return rep;
  }
  const std::string exe = self_exe(), file = absolute(sw.path);
  std::ostringstream common;
  common << "#SBATCH --cpus-per-task=" << o.cpus_per_task << "\n";
  if (!o.partition.empty()) common << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time_limit.empty()) common << "#SBATCH --time=" << o.time_limit << "\n";
  std::ostringstream array;
  array << "#!/bin/bash\n# footfall sweep '" << sw.name << "': " << runs << " runs in " << shards
        << " shards (run i belongs to shard i mod " << shards << ").\n"
        << "#SBATCH --job-name=footfall-" << sw.name << "\n#SBATCH --array=0-" << shards - 1;
  if (o.array_max > 0) array << '%' << o.array_max;
  array << "\n#SBATCH --output=" << (sdir / "logs" / "shard_%a.out").string()
        << "\n#SBATCH --error=" << (sdir / "logs" / "shard_%a.err").string() << "\n"
        << common.str() << "set -eu\nexec " << sq(exe) << " sweep " << sq(file) << " --out "
        << sq(dir) << " --shard \"${SLURM_ARRAY_TASK_ID}/" << shards
        << "\" -j \"${SLURM_CPUS_PER_TASK:-1}\" --resume --no-progress\n";
  std::ostringstream merge;
  merge << "#!/bin/bash\n# footfall: merge sweep '" << sw.name
        << "' once its array job succeeded.\n#SBATCH --job-name=footfall-" << sw.name
        << "-merge\n#SBATCH --output=" << (sdir / "logs" / "merge.out").string() << "\n"
        << common.str() << "set -eu\nexec " << sq(exe) << " merge " << sq(dir) << "\n";
  rep.array_script = (sdir / "sweep.sbatch").string();
  rep.merge_script = (sdir / "merge.sbatch").string();
  try {
    write_manifest(sw, dir);
    write_script(rep.array_script, array.str());
    write_script(rep.merge_script, merge.str());
  } catch (const std::exception& e) {
    err << "footfall: error: " << e.what() << "\n";
    rep.exit_code = 1;
    return rep;
  }
  out << "wrote " << rep.array_script << " (" << shards << " array tasks) and " << rep.merge_script << "\n";
  if (!o.submit) {
    out << "submit with: jid=$(sbatch --parsable " << sq(rep.array_script)
        << ") && sbatch --dependency=afterok:$jid " << sq(rep.merge_script) << "\n";
    return rep;
  }
  int rc = 0;
  rep.array_job = run_capture(sq(o.sbatch) + " --parsable " + sq(rep.array_script) + " 2>&1", rc);
  if (rc != 0 || rep.array_job.empty()) {
    err << "footfall: error: sbatch " << rep.array_script << " failed (exit " << rc << "): " << rep.array_job << "\n";
    rep.exit_code = 1;
    return rep;
  }
  rep.array_job = rep.array_job.substr(0, rep.array_job.find(';'));
  rep.merge_job = run_capture(sq(o.sbatch) + " --parsable --dependency=afterok:" + rep.array_job +
                                  " " + sq(rep.merge_script) + " 2>&1",
                              rc);
  if (rc != 0 || rep.merge_job.empty()) {
    err << "footfall: error: sbatch " << rep.merge_script << " failed (exit " << rc << "): " << rep.merge_job << "\n";
    rep.exit_code = 1;
    return rep;
  }
  rep.merge_job = rep.merge_job.substr(0, rep.merge_job.find(';'));
  out << "submitted array job " << rep.array_job << " and merge job " << rep.merge_job
      << " (afterok:" << rep.array_job << ")\n";
  return rep;
}

}  // namespace footfall::scenarios
