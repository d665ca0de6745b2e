#include "footfall/model/data_paths.hpp"

#include <filesystem>
#include <system_error>

namespace footfall::model {

const std::string& installed_data_dir() {
  static const std::string dir = [] {
    namespace fsys = std::filesystem;
    std::error_code ec;
    const fsys::path exe = fsys::read_symlink("/proc/self/exe", ec);
    if (ec) return std::string();
    const fsys::path share = exe.parent_path().parent_path() / "share" / "footfall";
    if (!fsys::is_regular_file(share / "urdf" / "cheetah3.urdf", ec)) return std::string();
    return share.lexically_normal().string();
  }();
  return dir;
}

std::string data_path(const std::string& relative, const std::string& build_path) {
  const std::string& dir = installed_data_dir();
  return dir.empty() ? build_path : dir + "/" + relative;
}

}  // namespace footfall::model
