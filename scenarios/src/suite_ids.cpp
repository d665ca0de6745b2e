// The suite's identities: FNV-1a 64 hashes of files (file_hash) and of this executable
// (binary_hash), the build's id (build_id) and a run's resume key (run_resume_key).
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "footfall/scenarios/build_info.hpp"
#include "footfall/scenarios/suite.hpp"

namespace footfall::scenarios {

namespace fc = footfall::control;

namespace {

constexpr std::uint64_t kFnvOffset = 1469598103934665603ull, kFnvPrime = 1099511628211ull;

std::uint64_t fnv1a(std::uint64_t h, const char* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(p[i]);
    h *= kFnvPrime;
  }
  return h;
}

std::string hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace

std::string file_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t h = kFnvOffset;
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a(h, buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) return "";
  return hex64(h);
}

const std::string& binary_hash() {
  static const std::string h = file_hash("/proc/self/exe");
  return h;
}

const std::string& build_id() {
  static const std::string id =
      std::string(build_version()) + "+" + build_revision() + "." + binary_hash();
  return id;
}

std::string run_resume_key(const ScenarioFile& sf, fc::ControlMode mode) {
  const std::string& exe = binary_hash();
  const std::string file = file_hash(sf.path);
  if (exe.empty() || file.empty()) return "";
  std::string text = "footfall-run-v1\nfile " + file + "\nbinary " + build_id() + "\nmode " +
                     std::string(mode_key(mode)) + "\n";
  for (const auto& [key, value] : sf.overrides) {
    text += "set ";
    text += key;
    text += "=";
    text += value;
    text += "\n";
  }
  const SimulationConfig& c = sf.config;
  if (!c.urdf.empty()) {
    const std::string u = file_hash(c.urdf);
    if (u.empty()) return "";
    text += "urdf " + u + "\n";
  }
  if (c.estimator_backend != EstimatorBackend::kInProcess) {
    const std::string path =
        !c.fmu_path.empty()
            ? c.fmu_path
            : default_fmu_path(c.estimator_backend == EstimatorBackend::kFmi3 ? 3 : 2);
    const std::string fh = file_hash(path);
    if (fh.empty()) return "";
    text += "fmu " + fh + "\n";
  }
  if (c.plant_backend != PlantBackend::kInProcess) {
    const std::string ph = file_hash(plant_fmu_file(c));
    if (ph.empty()) return "";
    text += "plant_fmu " + ph + "\n";
  }
  if (c.controller_backend == ControllerBackend::kExternalFmu) {
    const std::string ch = file_hash(c.controller_fmu_path);
    if (ch.empty()) return "";
    text += "controller_fmu " + ch + "\n";
  }
  return hex64(fnv1a(kFnvOffset, text.data(), text.size()));
}

}  // namespace footfall::scenarios
