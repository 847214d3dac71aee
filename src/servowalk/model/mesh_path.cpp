#include "servowalk/model/mesh_path.hpp"

#include <sstream>
#include <stdexcept>
#include <string_view>

namespace servowalk::model {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPackageScheme = "package://";
constexpr std::string_view kFileScheme = "file://";

fs::path packageDirectory(const std::string& name, const PackagePaths& packages,
                          const std::string& ros_package_path) {
  if (const auto found = packages.find(name); found != packages.end()) {
    return found->second;
  }
  std::stringstream entries(ros_package_path);
  std::string entry;
  while (std::getline(entries, entry, ':')) {
    if (entry.empty()) {
      continue;
    }
    const fs::path dir(entry);
    if (fs::is_directory(dir / name)) {
      return dir / name;
    }
    if (dir.filename() == name && fs::is_directory(dir)) {
      return dir;
    }
  }
  throw std::runtime_error("package '" + name +
                           "' is neither in the robot module's package_paths nor under "
                           "ROS_PACKAGE_PATH ('" +
                           ros_package_path + "')");
}

}  // namespace

fs::path resolveMeshPath(const std::string& uri, const fs::path& urdf_dir,
                         const PackagePaths& packages, const std::string& ros_package_path) {
  fs::path path;
  if (uri.starts_with(kPackageScheme)) {
    const std::string rest = uri.substr(kPackageScheme.size());
    const std::size_t slash = rest.find('/');
    if (slash == 0 || slash == std::string::npos) {
      throw std::runtime_error("'" + uri + "' is not package://NAME/PATH");
    }
    path = packageDirectory(rest.substr(0, slash), packages, ros_package_path) /
           rest.substr(slash + 1);
  } else if (uri.starts_with(kFileScheme)) {
    path = uri.substr(kFileScheme.size());
  } else {
    path = fs::path(uri).is_absolute() ? fs::path(uri) : urdf_dir / uri;
  }
  if (!fs::is_regular_file(path)) {
    throw std::runtime_error("mesh '" + uri + "': no such file (" + path.string() + ")");
  }
  return path.lexically_normal();
}

}  // namespace servowalk::model
