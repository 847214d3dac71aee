#include "mesh_fixtures.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <fstream>
#include <iterator>
#include <regex>
#include <stdexcept>

#include "scratch_directory.hpp"

namespace servowalk::testing {

namespace {

// Vertex i has the box's x, y, z at the low (bit clear) or high (bit set) side of bits 0, 1, 2.
Eigen::Vector3d corner(int i, const Eigen::Vector3d& size, const Eigen::Vector3d& centre) {
  const Eigen::Vector3d side((i & 1) != 0 ? 0.5 : -0.5, (i & 2) != 0 ? 0.5 : -0.5,
                             (i & 4) != 0 ? 0.5 : -0.5);
  return centre + side.cwiseProduct(size);
}

// Counter-clockwise seen from outside.
constexpr std::array<std::array<int, 3>, 12> kTriangles{{{0, 2, 3},
                                                         {0, 3, 1},
                                                         {4, 5, 7},
                                                         {4, 7, 6},
                                                         {0, 1, 5},
                                                         {0, 5, 4},
                                                         {3, 2, 6},
                                                         {3, 6, 7},
                                                         {2, 0, 4},
                                                         {2, 4, 6},
                                                         {1, 3, 7},
                                                         {1, 7, 5}}};

}  // namespace

void writeBoxStl(const std::filesystem::path& file, const Eigen::Vector3d& size,
                 const Eigen::Vector3d& centre) {
  std::ofstream out(file);
  out << "solid box\n";
  for (const auto& triangle : kTriangles) {
    const Eigen::Vector3d a = corner(triangle[0], size, centre);
    const Eigen::Vector3d b = corner(triangle[1], size, centre);
    const Eigen::Vector3d c = corner(triangle[2], size, centre);
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    out << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\nouter loop\n";
    for (const Eigen::Vector3d& p : {a, b, c}) {
      out << "vertex " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
    out << "endloop\nendfacet\n";
  }
  out << "endsolid box\n";
}

void writeBoxObj(const std::filesystem::path& file, const Eigen::Vector3d& size,
                 const Eigen::Vector3d& centre) {
  std::ofstream out(file);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = corner(i, size, centre);
    out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  for (const auto& triangle : kTriangles) {
    out << "f " << triangle[0] + 1 << ' ' << triangle[1] + 1 << ' ' << triangle[2] + 1 << '\n';
  }
}

void writeBoxCollada(const std::filesystem::path& file, const Eigen::Vector3d& size,
                     const Eigen::Vector3d& centre, double metres_per_unit) {
  std::ofstream out(file);
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
         "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
         "<asset><unit name=\"unit\" meter=\""
      << metres_per_unit
      << "\"/><up_axis>Z_UP</up_axis></asset>\n"
         "<library_geometries><geometry id=\"box\"><mesh>\n"
         "<source id=\"box-positions\"><float_array id=\"box-positions-array\" count=\"24\">";
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = corner(i, size, Eigen::Vector3d::Zero());
    out << p.x() << ' ' << p.y() << ' ' << p.z() << ' ';
  }
  out << "</float_array><technique_common><accessor source=\"#box-positions-array\" count=\"8\" "
         "stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
         "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
         "<vertices id=\"box-vertices\"><input semantic=\"POSITION\" "
         "source=\"#box-positions\"/></vertices>\n"
         "<triangles count=\"12\"><input semantic=\"VERTEX\" source=\"#box-vertices\" "
         "offset=\"0\"/><p>";
  for (const auto& triangle : kTriangles) {
    out << triangle[0] << ' ' << triangle[1] << ' ' << triangle[2] << ' ';
  }
  out << "</p></triangles>\n</mesh></geometry></library_geometries>\n"
         "<library_visual_scenes><visual_scene id=\"scene\"><node id=\"box-node\"><translate>"
      << centre.x() << ' ' << centre.y() << ' ' << centre.z()
      << "</translate><instance_geometry url=\"#box\"/></node></visual_scene>"
         "</library_visual_scenes>\n"
         "<scene><instance_visual_scene url=\"#scene\"/></scene>\n</COLLADA>\n";
}

void writeBoxFiles(const std::filesystem::path& dir, const Eigen::Vector3d& size,
                   const Eigen::Vector3d& centre) {
  writeBoxStl(dir / "box.stl", size, centre);
  writeBoxObj(dir / "box.obj", size, centre);
  writeBoxCollada(dir / "box.dae", 1000.0 * size, 1000.0 * centre, 0.001);
}

std::string meshLinkUrdf(const std::vector<std::string>& filenames, const std::string& attributes) {
  std::string visuals;
  for (const std::string& filename : filenames) {
    visuals += "<visual><origin xyz=\"0 0 0.5\"/><geometry><mesh filename=\"" + filename + "\"" +
               attributes + "/></geometry></visual>";
  }
  return "<robot name=\"r\"><link name=\"base\"><inertial><mass value=\"2\"/><inertia "
         "ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>" +
         visuals + "</link></robot>";
}

std::filesystem::path writeHrp4likeWithMeshFeet(const std::filesystem::path& dir,
                                                const std::string& filename,
                                                const std::string& module_extra) {
  const std::filesystem::path robot =
      std::filesystem::path(SERVOWALK_SOURCE_DIR) / "robots/hrp4like";
  std::string urdf = readTextFile(robot / "hrp4like.urdf");
  // A foot's visual box comes before its collision box: the visual is kept.
  const std::regex foot_collision(
      "(<collision>\\s*<origin[^>]*>\\s*<geometry>)<box size=\"0.224 0.13 0.03\"/>");
  if (std::distance(std::sregex_iterator(urdf.begin(), urdf.end(), foot_collision),
                    std::sregex_iterator()) != 2) {
    throw std::runtime_error("writeHrp4likeWithMeshFeet: hrp4like's feet are not two boxes");
  }
  urdf = std::regex_replace(urdf, foot_collision, "$1<mesh filename=\"" + filename + "\"/>");
  writeTextFile(dir / "hrp4like.urdf", urdf);
  writeTextFile(dir / "module.yaml", readTextFile(robot / "module.yaml") + module_extra);
  return dir / "module.yaml";
}

bool isOneLineNaming(const std::string& message, const std::vector<std::string>& parts) {
  return message.find('\n') == std::string::npos &&
         std::all_of(parts.begin(), parts.end(), [&message](const std::string& part) {
           return message.find(part) != std::string::npos;
         });
}

}  // namespace servowalk::testing
