#pragma once

#include <nlohmann/json.hpp>

struct mjModel_;

namespace servowalk::app {

// What the replay viewer draws of a compiled MuJoCo scene, as JSON in MuJoCo's own conventions
// (positions in m, quaternions w x y z, in the parent body's frame; MuJoCo's body 0, the
// world, is left out, so body i is MuJoCo's body i + 1 and a parent of -1 is the world):
//   bodies  [{name, parent, pos, quat, mocap}]
//   joints  [{body, type (free | ball | slide | hinge), qpos (its first qpos index), axis, pos,
//            qpos0}]
//   geoms   [{body, type (sphere | capsule | ellipsoid | cylinder | box | mesh), size, pos,
//            quat, rgba, mesh (index, meshes only), texture (index, or absent)}] — the geoms a
//            person looks at: the visual group where a body has one, else its group 0;
//            planes (the floor) and sites' groups are left out
//   meshes  [{vertices [x y z ...], faces [i j k ...]}]
//   textures [{width, height, rgba (base64 of width × height × 4 bytes)}]
//   sites   [{name, body, type (box | sphere), size, pos, quat}] — the bodies' (not the world's)
// The viewer computes the bodies' poses from a qpos as mj_kinematics does.
[[nodiscard]] nlohmann::json replaySceneDescription(const mjModel_& model);

// RFC 4648 base64 of `size` bytes.
[[nodiscard]] std::string base64(const unsigned char* bytes, std::size_t size);

}  // namespace servowalk::app
