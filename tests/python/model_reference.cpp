// The C++ side of the Python binding tests: reads {"module", "q", "v", "a", "frame"} (JSON) from
// argv[1] and prints, as JSON, what the model's algorithms give for them, computed here without
// the bindings: the frame's placement, velocity and Jacobians, M, the nonlinear effects, the
// inverse dynamics, the CoM and its Jacobian.
#include <Eigen/Core>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "servowalk/model/center_of_mass.hpp"
#include "servowalk/model/crba.hpp"
#include "servowalk/model/data.hpp"
#include "servowalk/model/forward_kinematics.hpp"
#include "servowalk/model/frames.hpp"
#include "servowalk/model/rnea.hpp"
#include "servowalk/model/robot_module.hpp"

namespace {

namespace model = servowalk::model;
using nlohmann::json;

Eigen::VectorXd vectorOf(const json& values) {
  const std::vector<double> numbers = values.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(numbers.data(),
                                           static_cast<Eigen::Index>(numbers.size()));
}

json rowsOf(const Eigen::MatrixXd& matrix) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    rows.push_back(std::vector<double>(matrix.cols()));
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) {
      rows.back()[static_cast<std::size_t>(c)] = matrix(r, c);
    }
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 2) {
    std::cerr << "usage: model_reference INPUT.json\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  const json input = json::parse(in);
  const model::RobotModule robot = model::loadRobotModule(input.at("module").get<std::string>());
  const model::Model& m = robot.model;
  model::Data data(m);
  const Eigen::VectorXd q = vectorOf(input.at("q"));
  const Eigen::VectorXd v = vectorOf(input.at("v"));
  const Eigen::VectorXd a = vectorOf(input.at("a"));
  const int frame = *m.findFrame(input.at("frame").get<std::string>());

  model::forwardKinematics(m, data, q, v);
  model::crba(m, data);
  model::nonLinearEffects(m, data);
  model::centerOfMass(m, data);
  const model::SE3 X = model::framePlacement(m, data, frame);
  Eigen::Matrix4d placement = Eigen::Matrix4d::Identity();
  placement.topLeftCorner<3, 3>() = X.R;
  placement.topRightCorner<3, 1>() = X.p;
  Eigen::MatrixXd J_world(6, m.nv);
  Eigen::MatrixXd J_local(6, m.nv);
  model::frameJacobian(m, data, frame, model::Reference::kLocalWorldAligned, J_world);
  model::frameJacobian(m, data, frame, model::Reference::kLocal, J_local);
  const Eigen::VectorXd velocity =
      model::frameVelocity(m, data, frame, model::Reference::kLocalWorldAligned);
  json out;
  out["placement"] = rowsOf(placement);
  out["velocity"] = rowsOf(velocity.transpose());
  out["jacobian_local_world_aligned"] = rowsOf(J_world);
  out["jacobian_local"] = rowsOf(J_local);
  out["M"] = rowsOf(data.M);
  out["nle"] = rowsOf(data.nle.transpose());
  out["com"] = rowsOf(data.p_world_com.transpose());
  out["J_com"] = rowsOf(data.J_com);
  model::rnea(m, data, q, v, a);
  out["rnea"] = rowsOf(data.tau.transpose());
  std::cout << out.dump() << "\n";
  return 0;
} catch (const std::exception& error) {
  std::cerr << error.what() << "\n";
  return 1;
}
