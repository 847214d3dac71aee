#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/sim/simulation.hpp"

namespace servowalk::sim {

// The floor's push on one foot, summed over that foot's contacts.
struct FootContact {
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();  // N, world axes
  int contacts = 0;                                       // number of MuJoCo contact points
  [[nodiscard]] double normalForce() const { return force_world.z(); }  // N, on flat ground
};

// What the floor does to the robot at one instant, from MuJoCo's mj_contactForce.
struct FloorContacts {
  FootContact left;
  FootContact right;
  // Zero-moment point on the floor (z = 0), world frame, m; valid when the floor carries more
  // than FootContactSensor::kMinNormalForce.
  Eigen::Vector2d p_world_zmp = Eigen::Vector2d::Zero();
  bool zmp_valid = false;
  double total_normal_force = 0.0;  // N
  // Floor contacts of the robot's bodies other than the feet (a fall): MuJoCo's contact points,
  // plus the robot's collision geoms MuJoCo does not collide with the floor
  // (FloorCollision::kFeetOnly) that touch or cross it.
  int other_contacts = 0;
};

// Measures floor contact forces per foot and the ZMP in a scene from writeSceneMjcf.
class FootContactSensor {
 public:
  static constexpr double kMinNormalForce = 1.0;  // N, below it the ZMP is undefined

  // `left_foot_body` and `right_foot_body` are our body indices (MuJoCo's are one more, its
  // body 0 being the world). Throws std::invalid_argument when the scene has no floor geom, or
  // when a robot collision geom that MuJoCo does not collide with the floor has a shape
  // floorClearance does not handle.
  FootContactSensor(const Simulation& simulation, int left_foot_body, int right_foot_body);

  // Allocation-free; reads the contacts of the last mj_forward or mj_step.
  [[nodiscard]] FloorContacts measure(const Simulation& simulation) const;

 private:
  [[nodiscard]] bool collidesWithFloor(const Simulation& simulation, int geom) const;

  int floor_geom_ = -1;
  int left_mj_body_ = -1;
  int right_mj_body_ = -1;
  std::vector<int> unmodelled_geoms_;  // robot collision geoms MuJoCo does not meet the floor with
};

}  // namespace servowalk::sim
