#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "servowalk/model/se3.hpp"

namespace servowalk::model {

// The joint that moves a body relative to its parent. Body 0 is always the free-flying base;
// every other body has one 1-DoF joint (fixed joints are fused away when loading), which is
// either actuated (a degree of freedom) or a mimic of an actuated one.
enum class JointType { kFreeFlyer, kRevolute, kPrismatic };

// A named frame rigidly attached to a body: a URDF link (moving or fused by a fixed joint).
struct Frame {
  std::string name;
  int body = 0;
  SE3 X_body_frame;  // pose of the frame in its body's frame
};

// A shape attached to a body (a primitive or a mesh file), for collision or display.
struct Geometry {
  enum class Shape { kBox, kCylinder, kSphere, kMesh };
  int body = 0;
  // Pose of the shape's centre in its body's frame (a cylinder's axis is z); of a mesh file's
  // frame for a mesh.
  SE3 X_body_geom;
  Shape shape = Shape::kBox;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full extents (m); cylinder: radius,
                                                   // length; sphere: radius; mesh: scale
  std::filesystem::path mesh_file;                 // a mesh's file, resolved
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
  bool collision = false;  // true for a URDF <collision>, false for a <visual>
  std::string name;        // "<link>/collision/<i>" or "<link>/visual/<i>"
};

// An immutable kinematic tree with a free-flyer root, as read from a URDF (after Pinocchio's
// Model). Bodies are numbered in depth-first order, so parents[i] < i. Actuated joint j moves
// body joint_bodies[j]; its position is q[7 + j] and its velocity v[6 + j]. A mimic joint (a
// URDF <mimic>) is no degree of freedom: its body's joint position is multiplier · q[idx_q] +
// offset, with its leader's idx_q and idx_v, so algorithms add its motion to the leader's column.
// Configuration q = [p_world_base (m); quat_world_base (x, y, z, w); joint positions] (nq),
// velocity v = [v_base (m/s, base frame); w_base (rad/s, base frame); joint rates] (nv).
struct Model {
  std::string name;         // robot name from the URDF
  std::string source_file;  // the URDF it was loaded from

  int nq = 7;       // configuration size: 7 + number of joints
  int nv = 6;       // velocity size: 6 + number of joints
  int nbodies = 1;  // number of moving bodies, the base included
  // Number of actuated joints (degrees of freedom besides the base's).
  [[nodiscard]] int njoints() const { return static_cast<int>(joint_bodies.size()); }

  // Per body (size nbodies).
  std::vector<std::string> body_names;   // URDF link names
  std::vector<std::string> joint_names;  // URDF joint names; "root" for the base
  std::vector<int> parents;              // parent body, -1 for the base
  std::vector<JointType> joint_types;
  std::vector<Eigen::Vector3d> joint_axes;  // unit axis in the body frame (unused for the base)
  std::vector<SE3> X_parent_body;           // body frame in the parent's at joint position 0
  std::vector<Inertia> inertias;            // in the body frame, fused children included
  std::vector<int> idx_q;                   // first index in q
  std::vector<int> idx_v;                   // first index in v
  // A body's joint position is mimic_multiplier · q[idx_q] + mimic_offset: 1 and 0 but for a
  // mimic joint, whose leader is the actuated body mimic_leader (-1 for an actuated joint).
  std::vector<double> mimic_multiplier;
  std::vector<double> mimic_offset;  // rad or m
  std::vector<int> mimic_leader;

  std::vector<int> joint_bodies;  // per actuated joint: the body it moves

  // Per actuated joint (size njoints), from the URDF <limit> unless the robot module's drives
  // replace them (rad or m, rad/s or m/s, N m or N).
  Eigen::VectorXd q_lower;
  Eigen::VectorXd q_upper;
  Eigen::VectorXd v_max;
  Eigen::VectorXd tau_max;
  // Reflected rotor inertia (kg m^2) added to the mass matrix diagonal (size nv, 0 for the base).
  Eigen::VectorXd armature;

  std::vector<Frame> frames;  // one per URDF link, moving or fused, then the module's
  std::vector<Geometry> geometries;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // m/s^2, world frame

  // Index of a frame, or of an actuated joint, by name; nullopt when there is none.
  [[nodiscard]] std::optional<int> findFrame(std::string_view frame_name) const;
  [[nodiscard]] std::optional<int> findJoint(std::string_view joint) const;
  // The body whose joint has this URDF name (actuated or mimic); nullopt when there is none.
  [[nodiscard]] std::optional<int> findJointBody(std::string_view joint) const;
  // URDF name of actuated joint j.
  [[nodiscard]] const std::string& jointName(int joint) const {
    return joint_names[joint_bodies[joint]];
  }
  // Sum of all body masses (kg).
  [[nodiscard]] double totalMass() const;
};

}  // namespace servowalk::model
