#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace servowalk::testing {

// Mesh files of a box of full extents `size` centred at `centre`, in the file's own units,
// triangles facing out, for tests of mesh loading: ASCII STL, Wavefront OBJ, and COLLADA with a
// <unit meter="…"> (metres per file unit), a Z_UP axis and the centre as its node's <translate>.
void writeBoxStl(const std::filesystem::path& file, const Eigen::Vector3d& size,
                 const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
void writeBoxObj(const std::filesystem::path& file, const Eigen::Vector3d& size,
                 const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
void writeBoxCollada(const std::filesystem::path& file, const Eigen::Vector3d& size,
                     const Eigen::Vector3d& centre, double metres_per_unit);

// The same box three ways in `dir`: box.stl and box.obj in metres, box.dae in millimetres with
// its centre in the node's transform.
void writeBoxFiles(const std::filesystem::path& dir, const Eigen::Vector3d& size,
                   const Eigen::Vector3d& centre);

// A URDF of one link, "base", whose visuals are the given mesh filenames (each with `attributes`
// added to its <mesh>, e.g. a scale), 0.5 m above the link's origin.
std::string meshLinkUrdf(const std::vector<std::string>& filenames,
                         const std::string& attributes = "");

// A copy of the shipped hrp4like in `dir` whose two feet's collision boxes are the mesh
// `filename` (a URDF mesh filename; the boxes' origins kept), its module with `module_extra`
// appended. Returns the module's path.
std::filesystem::path writeHrp4likeWithMeshFeet(const std::filesystem::path& dir,
                                                const std::string& filename,
                                                const std::string& module_extra = "");

// Whether `message` is one line naming every one of `parts` (a file, an element, a mesh file).
[[nodiscard]] bool isOneLineNaming(const std::string& message,
                                   const std::vector<std::string>& parts);

}  // namespace servowalk::testing
