#include "servowalk/model/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "servowalk/config/load_error.hpp"
#include "servowalk/config/text_file.hpp"
#include "servowalk/model/forward_kinematics.hpp"

namespace servowalk::model {

namespace {

using config::LoadError;

// Keeps the first error urdfdom reports, so that it reaches the user in our one-line message
// instead of being printed on its own.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  CapturingOutput() { console_bridge::useOutputHandler(this); }
  ~CapturingOutput() override { console_bridge::restorePreviousOutputHandler(); }
  CapturingOutput(const CapturingOutput&) = delete;
  CapturingOutput& operator=(const CapturingOutput&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) {
      first_error = text;
    }
  }

  std::string first_error;
};

SE3 toSE3(const urdf::Pose& pose) {
  double x = 0;
  double y = 0;
  double z = 0;
  double w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  return {Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix(),
          Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z)};
}

// A mimic joint's position as its leader's function, multiplier · q_leader + offset, the leader
// an actuated (not mimic) joint.
struct Mimicry {
  std::string leader;
  double multiplier = 1.0;
  double offset = 0.0;
};

// A mimic joint's body, numbered once every actuated joint is.
struct PendingMimic {
  int body = 0;
  Mimicry mimicry;
  const urdf::Joint* joint = nullptr;
};

// Builds the Model while walking the URDF tree depth first.
class TreeBuilder {
 public:
  TreeBuilder(std::string file, const LockedJoints& locked, const PackagePaths& packages)
      : file_(std::move(file)), locked_(locked), packages_(packages) {
    const char* ros_package_path = std::getenv("ROS_PACKAGE_PATH");
    ros_package_path_ = ros_package_path != nullptr ? ros_package_path : "";
  }

  Model build(const urdf::ModelInterface& urdf) {
    urdf_ = &urdf;
    model_.name = urdf.getName();
    model_.source_file = file_;
    model_.nbodies = 0;
    const urdf::LinkConstSharedPtr root = urdf.getRoot();
    if (!root) {
      throw LoadError(file_, "robot", "no root link");
    }
    addBody(*root, -1, "root", JointType::kFreeFlyer, Eigen::Vector3d::Zero(), SE3::identity());
    finish();
    for (const auto& [name, value] : locked_) {
      if (used_.count(name) == 0) {
        throw UnknownLockedJoint(file_, name);
      }
    }
    return std::move(model_);
  }

 private:
  void addBody(const urdf::Link& link, int parent, const std::string& joint_name, JointType type,
               const Eigen::Vector3d& axis, const SE3& X_parent_body) {
    const int body = model_.nbodies++;
    model_.body_names.push_back(link.name);
    model_.joint_names.push_back(joint_name);
    model_.parents.push_back(parent);
    model_.joint_types.push_back(type);
    model_.joint_axes.push_back(axis);
    model_.X_parent_body.push_back(X_parent_body);
    // A massless link (no <inertial>, or mass 0) takes the mass of the links fixed to it, as a
    // URDF's massless root base_link takes its pelvis's.
    model_.inertias.push_back(hasMass(link) ? inertiaOf(link) : Inertia{});
    addLink(link, body, SE3::identity());
    if (!(model_.inertias[body].mass > 0.0)) {
      throw LoadError(file_, "link '" + link.name + "'",
                      "a moving link needs mass: an <inertial> on it or on a link fixed to it");
    }
  }

  // Whether a link has an <inertial> with a mass other than 0 (a negative one is an error
  // inertiaOf reports).
  static bool hasMass(const urdf::Link& link) {
    return link.inertial && link.inertial->mass != 0.0;
  }

  // Adds a link rigidly attached to `body` at X_body_link: its frame, geometry and children.
  void addLink(const urdf::Link& link, int body, const SE3& X_body_link) {
    model_.frames.push_back({link.name, body, X_body_link});
    addGeometry(link, body, X_body_link);
    for (const auto& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = findChild(link, joint->child_link_name);
      SE3 X_body_joint = X_body_link * toSE3(joint->parent_to_joint_origin_transform);
      const std::optional<double> locked = lockedValue(*joint);
      if (locked && joint->type != urdf::Joint::FIXED) {
        X_body_joint = X_body_joint * lockedMotion(*joint, *locked);
      }
      if (joint->type == urdf::Joint::FIXED || locked) {
        if (hasMass(*child)) {
          model_.inertias[body] =
              model_.inertias[body].plus(X_body_joint.actInertia(inertiaOf(*child)));
        }
        addLink(*child, body, X_body_joint);
      } else {
        addJoint(*joint, *child, body, X_body_joint);
      }
    }
  }

  // The value a moving joint is held at: its own in the locked joints, or a mimic joint's from
  // the locked joint its chain leads to; nullopt for a joint that moves. A value outside the
  // joint's own <limit> is an error.
  std::optional<double> lockedValue(const urdf::Joint& joint) {
    if (joint.type == urdf::Joint::FIXED) {
      return std::nullopt;
    }
    std::optional<double> value;
    if (const auto own = locked_.find(joint.name); own != locked_.end()) {
      used_.insert(joint.name);
      value = own->second;
    } else if (joint.mimic) {
      const Mimicry mimicry = resolveMimic(joint);
      if (const auto leader = locked_.find(mimicry.leader); leader != locked_.end()) {
        value = mimicry.multiplier * leader->second + mimicry.offset;
      }
    }
    if (value && joint.limits && joint.type != urdf::Joint::CONTINUOUS &&
        (*value < joint.limits->lower - 1e-9 || *value > joint.limits->upper + 1e-9)) {
      throw LoadError(file_, "joint '" + joint.name + "'",
                      "locked at " + std::to_string(*value) + ", outside its <limit> [" +
                          std::to_string(joint.limits->lower) + ", " +
                          std::to_string(joint.limits->upper) + "]");
    }
    return value;
  }

  // A mimic joint's leader: the first joint up its chain of mimics that is actuated or locked.
  Mimicry resolveMimic(const urdf::Joint& joint) const {
    const std::string where = "joint '" + joint.name + "'";
    Mimicry mimicry{joint.name, 1.0, 0.0};
    const urdf::Joint* current = &joint;
    for (std::size_t depth = 0; current->mimic && (depth == 0 || locked_.count(current->name) == 0);
         ++depth) {
      if (depth > urdf_->joints_.size()) {
        throw LoadError(file_, where, "its <mimic> joints form a cycle");
      }
      const urdf::JointMimic& mimic = *current->mimic;
      const urdf::JointConstSharedPtr leader = urdf_->getJoint(mimic.joint_name);
      if (!leader) {
        throw LoadError(file_, where,
                        "mimics joint '" + mimic.joint_name + "', which is not in the URDF");
      }
      if (leader->type == urdf::Joint::FIXED) {
        throw LoadError(file_, where, "mimics fixed joint '" + mimic.joint_name + "'");
      }
      // q = m (m' q'' + o') + o.
      mimicry.offset += mimicry.multiplier * mimic.offset;
      mimicry.multiplier *= mimic.multiplier;
      mimicry.leader = leader->name;
      current = leader.get();
    }
    if (!std::isfinite(mimicry.multiplier) || mimicry.multiplier == 0.0 ||
        !std::isfinite(mimicry.offset)) {
      throw LoadError(file_, where, "mimic multiplier must be finite and non-zero, offset finite");
    }
    return mimicry;
  }

  // A moving joint's type and unit axis; throws for the types and axes the Model cannot hold.
  std::pair<JointType, Eigen::Vector3d> typeAndAxis(const urdf::Joint& joint,
                                                    const std::string& where) const {
    JointType type = JointType::kRevolute;
    if (joint.type == urdf::Joint::PRISMATIC) {
      type = JointType::kPrismatic;
    } else if (joint.type != urdf::Joint::REVOLUTE && joint.type != urdf::Joint::CONTINUOUS) {
      throw LoadError(file_, where,
                      "unsupported joint type (revolute, continuous, prismatic, "
                      "fixed only)");
    }
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    if (!(axis.norm() > 1e-9)) {
      throw LoadError(file_, where, "zero axis");
    }
    return {type, axis.normalized()};
  }

  // The child's placement in the joint frame of a joint held at `value`.
  SE3 lockedMotion(const urdf::Joint& joint, double value) const {
    const auto [type, axis] = typeAndAxis(joint, "joint '" + joint.name + "'");
    return jointMotion(type, axis, value);
  }

  void addJoint(const urdf::Joint& joint, const urdf::Link& child, int body,
                const SE3& X_body_joint) {
    const std::string where = "joint '" + joint.name + "'";
    const auto [type, axis] = typeAndAxis(joint, where);
    if (joint.mimic) {
      mimics_.push_back({model_.nbodies, resolveMimic(joint), &joint});
    } else {
      addLimits(joint, where);
    }
    addBody(child, body, joint.name, type, axis, X_body_joint);
  }

  void addLimits(const urdf::Joint& joint, const std::string& where) {
    const double inf = std::numeric_limits<double>::infinity();
    if (!joint.limits || !(joint.limits->velocity > 0.0) || !(joint.limits->effort > 0.0)) {
      throw LoadError(file_, where, "needs <limit> with positive velocity and effort");
    }
    const bool bounded = joint.type != urdf::Joint::CONTINUOUS;
    if (bounded && !(joint.limits->lower < joint.limits->upper)) {
      throw LoadError(file_, where, "limit lower must be below upper");
    }
    lower_.push_back(bounded ? joint.limits->lower : -inf);
    upper_.push_back(bounded ? joint.limits->upper : inf);
    velocity_.push_back(joint.limits->velocity);
    effort_.push_back(joint.limits->effort);
  }

  Inertia inertiaOf(const urdf::Link& link) const {
    const urdf::Inertial& in = *link.inertial;
    const std::string where = "link '" + link.name + "'";
    if (!(in.mass > 0.0) || !std::isfinite(in.mass)) {
      throw LoadError(file_, where, "mass must be positive (got " + std::to_string(in.mass) + ")");
    }
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    checkInertia(I, where);
    const SE3 X = toSE3(in.origin);
    return {in.mass, X.p, X.R * I * X.R.transpose()};
  }

  void checkInertia(const Eigen::Matrix3d& I, const std::string& where) const {
    if (!I.allFinite()) {
      throw LoadError(file_, where, "inertia is not finite");
    }
    const Eigen::Vector3d d = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    const double tolerance = 1e-9 * std::max(1.0, d.maxCoeff());
    if (d.minCoeff() <= 0.0 || d[0] + d[1] < d[2] - tolerance) {
      throw LoadError(file_, where,
                      "inertia is not physically valid (principal moments must be positive and "
                      "satisfy the triangle inequality)");
    }
  }

  void addGeometry(const urdf::Link& link, int body, const SE3& X_body_link) {
    int index = 0;
    for (const auto& collision : link.collision_array) {
      addShape(link.name + "/collision/" + std::to_string(index++), collision->geometry.get(), body,
               X_body_link * toSE3(collision->origin), true, nullptr);
    }
    index = 0;
    for (const auto& visual : link.visual_array) {
      addShape(link.name + "/visual/" + std::to_string(index++), visual->geometry.get(), body,
               X_body_link * toSE3(visual->origin), false, visual->material.get());
    }
  }

  void addShape(const std::string& name, const urdf::Geometry* geometry, int body,
                const SE3& X_body_geom, bool collision, const urdf::Material* material) {
    Geometry g;
    g.name = name;
    g.body = body;
    g.X_body_geom = X_body_geom;
    g.collision = collision;
    if (material != nullptr) {
      g.rgba << material->color.r, material->color.g, material->color.b, material->color.a;
    }
    if (geometry == nullptr) {
      throw LoadError(file_, name, "missing geometry");
    }
    switch (geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& box = dynamic_cast<const urdf::Box&>(*geometry);
        g.shape = Geometry::Shape::kBox;
        g.size << box.dim.x, box.dim.y, box.dim.z;
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = dynamic_cast<const urdf::Cylinder&>(*geometry);
        g.shape = Geometry::Shape::kCylinder;
        g.size << cylinder.radius, cylinder.length, 0.0;
        break;
      }
      case urdf::Geometry::SPHERE: {
        const auto& sphere = dynamic_cast<const urdf::Sphere&>(*geometry);
        g.shape = Geometry::Shape::kSphere;
        g.size << sphere.radius, 0.0, 0.0;
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = dynamic_cast<const urdf::Mesh&>(*geometry);
        g.shape = Geometry::Shape::kMesh;
        g.size << mesh.scale.x, mesh.scale.y, mesh.scale.z;
        if (!(g.size.minCoeff() > 0.0)) {
          throw LoadError(file_, name, "mesh scale must be positive");
        }
        try {
          g.mesh_file = resolveMeshPath(mesh.filename, std::filesystem::path(file_).parent_path(),
                                        packages_, ros_package_path_);
        } catch (const std::runtime_error& error) {
          throw LoadError(file_, name, error.what());
        }
        break;
      }
      default:
        throw LoadError(file_, name, "unknown geometry type");
    }
    model_.geometries.push_back(g);
  }

  urdf::LinkConstSharedPtr findChild(const urdf::Link& link, const std::string& name) const {
    for (const auto& child : link.child_links) {
      if (child->name == name) {
        return child;
      }
    }
    throw LoadError(file_, "link '" + name + "'", "child link not found");
  }

  // Numbers the actuated joints in body order and points each mimic body at its leader's dof.
  void finish() {
    model_.idx_q.assign(model_.nbodies, 0);
    model_.idx_v.assign(model_.nbodies, 0);
    model_.mimic_multiplier.assign(model_.nbodies, 1.0);
    model_.mimic_offset.assign(model_.nbodies, 0.0);
    model_.mimic_leader.assign(model_.nbodies, -1);
    std::vector<bool> mimic(model_.nbodies, false);
    for (const auto& pending : mimics_) {
      mimic[pending.body] = true;
    }
    for (int i = 1; i < model_.nbodies; ++i) {
      if (!mimic[i]) {
        model_.idx_q[i] = 7 + model_.njoints();
        model_.idx_v[i] = 6 + model_.njoints();
        model_.joint_bodies.push_back(i);
      }
    }
    const int n = model_.njoints();
    model_.nq = 7 + n;
    model_.nv = 6 + n;
    model_.q_lower = Eigen::Map<Eigen::VectorXd>(lower_.data(), n);
    model_.q_upper = Eigen::Map<Eigen::VectorXd>(upper_.data(), n);
    model_.v_max = Eigen::Map<Eigen::VectorXd>(velocity_.data(), n);
    model_.tau_max = Eigen::Map<Eigen::VectorXd>(effort_.data(), n);
    model_.armature = Eigen::VectorXd::Zero(model_.nv);
    for (const auto& pending : mimics_) {
      addMimic(pending);
    }
  }

  // Points a mimic body at its leader's dof and narrows the leader's limits to those that keep
  // the mimic joint within its own <limit>, if it has one.
  void addMimic(const PendingMimic& pending) {
    const int leader = *model_.findJointBody(pending.mimicry.leader);
    const int j = model_.idx_v[leader] - 6;
    const int body = pending.body;
    model_.idx_q[body] = model_.idx_q[leader];
    model_.idx_v[body] = model_.idx_v[leader];
    model_.mimic_multiplier[body] = pending.mimicry.multiplier;
    model_.mimic_offset[body] = pending.mimicry.offset;
    model_.mimic_leader[body] = leader;
    const urdf::Joint& joint = *pending.joint;
    if (!joint.limits) {
      return;
    }
    const double m = pending.mimicry.multiplier;
    const double o = pending.mimicry.offset;
    if (joint.type != urdf::Joint::CONTINUOUS) {
      if (!(joint.limits->lower < joint.limits->upper)) {
        throw LoadError(file_, "joint '" + joint.name + "'", "limit lower must be below upper");
      }
      const double a = (joint.limits->lower - o) / m;
      const double b = (joint.limits->upper - o) / m;
      model_.q_lower[j] = std::max(model_.q_lower[j], std::min(a, b));
      model_.q_upper[j] = std::min(model_.q_upper[j], std::max(a, b));
      if (!(model_.q_lower[j] < model_.q_upper[j])) {
        throw LoadError(file_, "joint '" + joint.name + "'",
                        "its <limit> and its leader '" + pending.mimicry.leader +
                            "''s leave the leader no range");
      }
    }
    if (joint.limits->velocity > 0.0) {
      model_.v_max[j] = std::min(model_.v_max[j], joint.limits->velocity / std::abs(m));
    }
  }

  std::string file_;
  const LockedJoints& locked_;
  const PackagePaths& packages_;
  std::string ros_package_path_;
  const urdf::ModelInterface* urdf_ = nullptr;
  std::set<std::string> used_;  // the locked joints found
  std::vector<PendingMimic> mimics_;
  Model model_;
  std::vector<double> lower_;
  std::vector<double> upper_;
  std::vector<double> velocity_;
  std::vector<double> effort_;
};

}  // namespace

UnknownLockedJoint::UnknownLockedJoint(const std::string& file, std::string joint)
    : LoadError(file, "joint '" + joint + "'",
                "locked, but the URDF has no moving joint of that name"),
      joint_(std::move(joint)) {}

Model parseUrdf(const std::string& xml, const std::string& file, const LockedJoints& locked,
                const PackagePaths& packages) {
  urdf::ModelInterfaceSharedPtr urdf;
  {
    CapturingOutput output;
    urdf = urdf::parseURDF(xml);
    if (!urdf) {
      const std::string reason = output.first_error.empty() ? "does not parse" : output.first_error;
      throw LoadError(file, "URDF", reason);
    }
  }
  return TreeBuilder(file, locked, packages).build(*urdf);
}

Model loadUrdf(const std::string& path, const LockedJoints& locked, const PackagePaths& packages) {
  return parseUrdf(config::readTextFile(path), path, locked, packages);
}

}  // namespace servowalk::model
