#include "servowalk/app/replay_scene.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace servowalk::app {

namespace {

using Json = nlohmann::json;

// The `index`th block of N values of one of mjModel's arrays.
template <int N, typename T>
const T* block(const T* values, int index) {
  return values + N * static_cast<std::ptrdiff_t>(index);
}

template <int N, typename T>
Json numbers(const T* values, int index) {
  Json out = Json::array();
  for (const T* value = block<N>(values, index); value != block<N>(values, index + 1); ++value) {
    out.push_back(static_cast<double>(*value));
  }
  return out;
}

const char* jointType(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    default:
      return "hinge";
  }
}

// The viewer's name of a geom type; nullptr for those it does not draw (planes, height fields).
const char* geomType(int type) {
  switch (type) {
    case mjGEOM_SPHERE:
      return "sphere";
    case mjGEOM_CAPSULE:
      return "capsule";
    case mjGEOM_ELLIPSOID:
      return "ellipsoid";
    case mjGEOM_CYLINDER:
      return "cylinder";
    case mjGEOM_BOX:
      return "box";
    case mjGEOM_MESH:
      return "mesh";
    default:
      return nullptr;
  }
}

// The visual group of the generated scenes (sim::kVisualGeomGroup); geoms of a body without
// one are drawn from group 0.
constexpr int kVisualGroup = 1;

Json bodies(const mjModel& m) {
  Json out = Json::array();
  for (int b = 1; b < m.nbody; ++b) {
    out.push_back({{"name", mj_id2name(&m, mjOBJ_BODY, b)},
                   {"parent", m.body_parentid[b] - 1},
                   {"pos", numbers<3>(m.body_pos, b)},
                   {"quat", numbers<4>(m.body_quat, b)},
                   {"mocap", m.body_mocapid[b] >= 0}});
  }
  return out;
}

Json joints(const mjModel& m) {
  Json out = Json::array();
  for (int j = 0; j < m.njnt; ++j) {
    const int qpos = m.jnt_qposadr[j];
    out.push_back({{"body", m.jnt_bodyid[j] - 1},
                   {"type", jointType(m.jnt_type[j])},
                   {"qpos", qpos},
                   {"axis", numbers<3>(m.jnt_axis, j)},
                   {"pos", numbers<3>(m.jnt_pos, j)},
                   {"qpos0", m.qpos0[qpos]}});
  }
  return out;
}

// Per body, whether it has a geom of the visual group.
std::vector<bool> bodiesWithVisualGeoms(const mjModel& m) {
  std::vector<bool> out(m.nbody, false);
  for (int g = 0; g < m.ngeom; ++g) {
    if (m.geom_group[g] == kVisualGroup) {
      out[m.geom_bodyid[g]] = true;
    }
  }
  return out;
}

// A geom's colour: its own rgba, or its material's when it keeps MuJoCo's default rgba.
Json geomColour(const mjModel& m, int g) {
  const float* rgba = block<4>(m.geom_rgba, g);
  const int material = m.geom_matid[g];
  const bool default_rgba =
      rgba[0] == 0.5F && rgba[1] == 0.5F && rgba[2] == 0.5F && rgba[3] == 1.0F;
  return material >= 0 && default_rgba ? numbers<4>(m.mat_rgba, material)
                                       : numbers<4>(m.geom_rgba, g);
}

Json geoms(const mjModel& m) {
  const std::vector<bool> visual = bodiesWithVisualGeoms(m);
  Json out = Json::array();
  for (int g = 0; g < m.ngeom; ++g) {
    const int body = m.geom_bodyid[g];
    const char* type = geomType(m.geom_type[g]);
    const int wanted_group = visual[body] ? kVisualGroup : 0;
    if (type == nullptr || body == 0 || m.geom_group[g] != wanted_group) {
      continue;
    }
    Json geom = {{"body", body - 1},
                 {"type", type},
                 {"size", numbers<3>(m.geom_size, g)},
                 {"pos", numbers<3>(m.geom_pos, g)},
                 {"quat", numbers<4>(m.geom_quat, g)},
                 {"rgba", geomColour(m, g)}};
    if (m.geom_type[g] == mjGEOM_MESH) {
      geom["mesh"] = m.geom_dataid[g];
    }
    const int material = m.geom_matid[g];
    if (material >= 0 && m.mat_texid[material] >= 0 &&
        m.tex_type[m.mat_texid[material]] == mjTEXTURE_2D) {
      geom["texture"] = m.mat_texid[material];
    }
    out.push_back(std::move(geom));
  }
  return out;
}

Json meshes(const mjModel& m) {
  Json out = Json::array();
  for (int mesh = 0; mesh < m.nmesh; ++mesh) {
    Json vertices = Json::array();
    const float* v = block<3>(m.mesh_vert, m.mesh_vertadr[mesh]);
    for (const float* end = block<3>(v, m.mesh_vertnum[mesh]); v != end; ++v) {
      vertices.push_back(static_cast<double>(*v));
    }
    Json faces = Json::array();
    const int* f = block<3>(m.mesh_face, m.mesh_faceadr[mesh]);
    for (const int* end = block<3>(f, m.mesh_facenum[mesh]); f != end; ++f) {
      faces.push_back(*f);
    }
    out.push_back({{"vertices", std::move(vertices)}, {"faces", std::move(faces)}});
  }
  return out;
}

// Every texture, RGBA (MuJoCo stores RGB); cube and skybox textures are empty, the viewer draws
// 2D ones only.
Json textures(const mjModel& m) {
  Json out = Json::array();
  for (int t = 0; t < m.ntex; ++t) {
    const int width = m.tex_type[t] == mjTEXTURE_2D ? m.tex_width[t] : 0;
    const int height = m.tex_type[t] == mjTEXTURE_2D ? m.tex_height[t] : 0;
    std::vector<unsigned char> rgba(4 * static_cast<std::size_t>(width) * height);
    const unsigned char* rgb = m.tex_rgb + m.tex_adr[t];
    for (std::size_t i = 0; i < rgba.size() / 4; ++i) {
      rgba[4 * i] = rgb[3 * i];
      rgba[4 * i + 1] = rgb[3 * i + 1];
      rgba[4 * i + 2] = rgb[3 * i + 2];
      rgba[4 * i + 3] = 255;
    }
    out.push_back(
        {{"width", width}, {"height", height}, {"rgba", base64(rgba.data(), rgba.size())}});
  }
  return out;
}

Json sites(const mjModel& m) {
  Json out = Json::array();
  for (int s = 0; s < m.nsite; ++s) {
    if (m.site_bodyid[s] == 0) {
      continue;
    }
    out.push_back({{"name", mj_id2name(&m, mjOBJ_SITE, s)},
                   {"body", m.site_bodyid[s] - 1},
                   {"type", m.site_type[s] == mjGEOM_BOX ? "box" : "sphere"},
                   {"size", numbers<3>(m.site_size, s)},
                   {"pos", numbers<3>(m.site_pos, s)},
                   {"quat", numbers<4>(m.site_quat, s)}});
  }
  return out;
}

}  // namespace

nlohmann::json replaySceneDescription(const mjModel_& model) {
  return {{"bodies", bodies(model)}, {"joints", joints(model)},     {"geoms", geoms(model)},
          {"meshes", meshes(model)}, {"textures", textures(model)}, {"sites", sites(model)},
          {"nq", model.nq}};
}

std::string base64(const unsigned char* bytes, std::size_t size) {
  constexpr std::array<char, 65> kAlphabet{
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"};
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::size_t left = size - i;
    const std::uint32_t chunk = (std::uint32_t{bytes[i]} << 16) |
                                (left > 1 ? std::uint32_t{bytes[i + 1]} << 8 : 0U) |
                                (left > 2 ? std::uint32_t{bytes[i + 2]} : 0U);
    out += kAlphabet[(chunk >> 18) & 63U];
    out += kAlphabet[(chunk >> 12) & 63U];
    out += left > 1 ? kAlphabet[(chunk >> 6) & 63U] : '=';
    out += left > 2 ? kAlphabet[chunk & 63U] : '=';
  }
  return out;
}

}  // namespace servowalk::app
