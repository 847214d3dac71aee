#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

// MuJoCo's types, forward-declared so that this header does not pull mujoco.h into its users.
struct mjModel_;
struct mjData_;

namespace servowalk::sim {

// Outcome of a physics step.
enum class StepStatus {
  kOk,
  kDiverged,  // MuJoCo found a bad acceleration (and reset its state) or the state is not finite
};

// A MuJoCo world compiled from MJCF text, owning its mjModel and mjData. The robot state is read
// and written in our (q, v) convention (through state_bridge.hpp); raw access is for the oracle
// tests, the contact measurement and the benchmark. The robot's degrees of freedom are the free
// joint and every hinge or slide joint that no joint equality makes follow another (a URDF
// mimic joint): setState sets a follower from its leader, state() leaves it out.
class Simulation {
 public:
  // Compiles `mjcf`; a compile error is a config::LoadError naming `scene_name` and MuJoCo's
  // message. The robot must be on the first joint (a free joint) of the scene.
  Simulation(const std::string& mjcf, const std::string& scene_name);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  [[nodiscard]] int nq() const;           // our configuration size, 7 + the robot's joint dofs
  [[nodiscard]] int nv() const;           // our velocity size, 6 + the robot's joint dofs
  [[nodiscard]] int nu() const;           // number of actuators (one torque motor per joint)
  [[nodiscard]] double timestep() const;  // s
  [[nodiscard]] double time() const;      // s since the start
  // The instant (s) that MuJoCo's derived data — sensors, contacts, body poses — describe: a
  // step computes them from the state it starts from, so after a step they are one timestep
  // older than the state; after setState they are the state's.
  [[nodiscard]] double derivedTime() const { return derived_time_; }

  // Sets the robot state (our convention, sizes nq and nv), zeroes the time and the warnings,
  // and runs mj_forward so that every derived quantity matches it.
  void setState(const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& v);
  // The robot state in our convention.
  void state(Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> v) const;

  // One physics step with actuator controls `ctrl` (size nu; joint torques, N m or N, which
  // MuJoCo clamps to ±tau_max). `sensors` false skips MuJoCo's sensors in this step (their
  // data keep the last computed values): a control tick reads them after its last step only,
  // and the accelerometer and force/torque sensors cost a pass of the dynamics per step.
  // Allocation-free.
  StepStatus step(const Eigen::Ref<const Eigen::VectorXd>& ctrl, bool sensors = true);
  // An external force (N, world axes) on our body `body` at its centre of mass, applied by
  // every following step until changed (MuJoCo's xfrc_applied; body 0 is MuJoCo's body 1).
  void setExternalForce(int body, const Eigen::Vector3d& force_world);

  [[nodiscard]] const mjModel_* mujocoModel() const { return model_.get(); }
  [[nodiscard]] mjData_* mujocoData() { return data_.get(); }
  [[nodiscard]] const mjData_* mujocoData() const { return data_.get(); }

 private:
  struct ModelDeleter {
    void operator()(mjModel_* model) const;
  };
  struct DataDeleter {
    void operator()(mjData_* data) const;
  };

  // A joint that a joint equality makes follow another: q = offset + multiplier · q_leader.
  struct Follower {
    int qpos = 0;
    int qvel = 0;
    int leader_qpos = 0;
    int leader_qvel = 0;
    double offset = 0.0;
    double multiplier = 1.0;
  };

  void mapJoints(const std::string& scene_name);

  std::unique_ptr<mjModel_, ModelDeleter> model_;
  std::unique_ptr<mjData_, DataDeleter> data_;
  std::vector<int> dof_qpos_;  // per robot joint dof: its MuJoCo qpos and qvel addresses
  std::vector<int> dof_qvel_;
  std::vector<Follower> followers_;
  Eigen::VectorXd qpos_;  // staging buffers for the state bridge, our layout (nq, nv)
  Eigen::VectorXd qvel_;
  double derived_time_ = 0.0;
};

}  // namespace servowalk::sim
