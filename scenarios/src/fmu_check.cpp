#include "footfall/scenarios/fmu_check.hpp"

#include <sys/stat.h>
#include <zip.h>

#include <exception>
#include <memory>
#include <string>

#include "footfall/fmu/importer.hpp"

namespace footfall::scenarios {

namespace {

constexpr zip_int64_t kMaxDescriptionBytes = 16 << 20;  // modelDescription.xml, 16 MiB

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

}  // namespace

std::string read_fmu_description(const std::string& path, fmu::ModelDescription& md) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) return "cannot access the file";
  if (!S_ISREG(st.st_mode)) return "not a regular file";
  int err = 0;
  std::unique_ptr<zip_t, ZipCloser> z(zip_open(path.c_str(), ZIP_RDONLY, &err));
  if (!z) return "not a zip archive (an FMU is a zip file)";
  zip_stat_t zs;
  zip_stat_init(&zs);
  if (zip_stat(z.get(), "modelDescription.xml", 0, &zs) != 0 || !(zs.valid & ZIP_STAT_SIZE))
    return "no modelDescription.xml in the archive";
  if (zs.size > static_cast<zip_uint64_t>(kMaxDescriptionBytes))
    return "modelDescription.xml is larger than 16 MiB";
  std::unique_ptr<zip_file_t, ZipFileCloser> f(zip_fopen(z.get(), "modelDescription.xml", 0));
  if (!f) return "cannot read modelDescription.xml";
  std::string xml(static_cast<std::size_t>(zs.size), '\0');
  if (zip_fread(f.get(), xml.data(), zs.size) != static_cast<zip_int64_t>(zs.size))
    return "cannot read modelDescription.xml";
  try {
    md = fmu::parse_model_description(xml);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::string fmu_file_problem(const std::string& path, int fmi_version) {
  fmu::ModelDescription md;
  if (std::string why = read_fmu_description(path, md); !why.empty()) return why;
  const int version = md.fmi_version;
  if (version != fmi_version)
    return "is an FMI " + std::to_string(version) + " FMU, but backend fmi" +
           std::to_string(fmi_version) + " needs an FMI " + std::to_string(fmi_version) + " FMU";
  return "";
}

}  // namespace footfall::scenarios
