#include "servowalk/sim/foot_contacts.hpp"

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

#include "servowalk/sim/floor_clearance.hpp"
#include "servowalk/sim/mjcf_writer.hpp"

namespace servowalk::sim {

FootContactSensor::FootContactSensor(const Simulation& simulation, int left_foot_body,
                                     int right_foot_body)
    : floor_geom_(mj_name2id(simulation.mujocoModel(), mjOBJ_GEOM, kFloorGeomName)),
      left_mj_body_(left_foot_body + 1),
      right_mj_body_(right_foot_body + 1) {
  if (floor_geom_ < 0) {
    throw std::invalid_argument("FootContactSensor: the scene has no geom named 'floor'");
  }
  const mjModel* m = simulation.mujocoModel();
  const int robot_root = m->body_rootid[left_mj_body_];
  for (int geom = 0; geom < m->ngeom; ++geom) {
    const int body = m->geom_bodyid[geom];
    if (m->body_rootid[body] != robot_root || body == left_mj_body_ || body == right_mj_body_ ||
        m->geom_group[geom] == kVisualGeomGroup || collidesWithFloor(simulation, geom)) {
      continue;
    }
    if (!hasFloorClearance(simulation, geom)) {
      const char* name = mj_id2name(m, mjOBJ_GEOM, geom);
      throw std::invalid_argument("FootContactSensor: geom '" +
                                  (name != nullptr ? std::string(name) : std::to_string(geom)) +
                                  "' does not meet the floor in MuJoCo and is not a sphere, "
                                  "capsule, cylinder, box or mesh");
    }
    unmodelled_geoms_.push_back(geom);
  }
}

// MuJoCo's filter for a geom pair: the contype of either against the conaffinity of the other.
bool FootContactSensor::collidesWithFloor(const Simulation& simulation, int geom) const {
  const mjModel* m = simulation.mujocoModel();
  return (m->geom_contype[geom] & m->geom_conaffinity[floor_geom_]) != 0 ||
         (m->geom_contype[floor_geom_] & m->geom_conaffinity[geom]) != 0;
}

FloorContacts FootContactSensor::measure(const Simulation& simulation) const {
  const mjModel* m = simulation.mujocoModel();
  const mjData* d = simulation.mujocoData();
  FloorContacts out;
  Eigen::Vector2d moment_terms = Eigen::Vector2d::Zero();  // (Σ x fz - z fx, Σ y fz - z fy)
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& contact = d->contact[i];
    const bool floor_first = contact.geom1 == floor_geom_;
    if (!floor_first && contact.geom2 != floor_geom_) {
      continue;
    }
    mjtNum f_contact[6];
    mj_contactForce(m, d, i, f_contact);
    // Rows of contact.frame are the contact axes in world coordinates, the normal pointing from
    // geom1 to geom2, and the force is geom1's push on geom2.
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_contact_world(
        contact.frame);
    const Eigen::Vector3d f_world_on_robot = (floor_first ? 1.0 : -1.0) *
                                             R_contact_world.transpose() *
                                             Eigen::Map<const Eigen::Vector3d>(f_contact);
    const int body = m->geom_bodyid[floor_first ? contact.geom2 : contact.geom1];
    FootContact* foot =
        body == left_mj_body_ ? &out.left : (body == right_mj_body_ ? &out.right : nullptr);
    if (foot == nullptr) {
      ++out.other_contacts;
    } else {
      foot->force_world += f_world_on_robot;
      ++foot->contacts;
    }
    const Eigen::Map<const Eigen::Vector3d> p_world_contact(contact.pos);
    // ZMP on z = 0: the floor-plane moments of all contact forces about it vanish.
    moment_terms += p_world_contact.head<2>() * f_world_on_robot.z() -
                    p_world_contact.z() * f_world_on_robot.head<2>();
    out.total_normal_force += f_world_on_robot.z();
  }
  for (const int geom : unmodelled_geoms_) {
    if (floorClearance(simulation, floor_geom_, geom) <= 0.0) {
      ++out.other_contacts;
    }
  }
  out.zmp_valid = out.total_normal_force > kMinNormalForce;
  if (out.zmp_valid) {
    out.p_world_zmp = moment_terms / out.total_normal_force;
  }
  return out;
}

}  // namespace servowalk::sim
