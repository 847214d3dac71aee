#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace servowalk::model {

// Where ROS packages live: package name → its directory.
using PackagePaths = std::map<std::string, std::filesystem::path>;

// The file a URDF <mesh filename="…"> names, as ROS tools resolve it:
//  - package://NAME/REST: NAME's directory from `packages`, else the first entry D of
//    `ros_package_path` (a colon-separated list, as ROS_PACKAGE_PATH) with a directory D/NAME,
//    or D itself when it is named NAME;
//  - file://PATH: PATH;
//  - anything else: a path, relative to `urdf_dir` unless absolute.
// Throws std::runtime_error, in one line, when the package is not found or the file does not
// exist.
[[nodiscard]] std::filesystem::path resolveMeshPath(const std::string& uri,
                                                    const std::filesystem::path& urdf_dir,
                                                    const PackagePaths& packages,
                                                    const std::string& ros_package_path);

}  // namespace servowalk::model
