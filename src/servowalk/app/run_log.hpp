#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "servowalk/model/model.hpp"
#include "servowalk/sim/foot_contacts.hpp"

namespace servowalk::app {

// One control tick as logged: the measured state, the applied torques and the contact figures.
struct LogRow {
  double time = 0.0;                      // s
  Eigen::Ref<const Eigen::VectorXd> q;    // nq, our convention
  Eigen::Ref<const Eigen::VectorXd> v;    // nv, our convention
  Eigen::Ref<const Eigen::VectorXd> tau;  // applied joint torques, N m
  const Eigen::Vector3d& p_world_com;     // m
  const sim::FloorContacts& contacts;     // ZMP (m), foot forces (N)
  std::optional<double> zmp_margin;       // m, inside the support polygon
  // The controller's columns, in the order of the names given to RunLog (RunLog's comment).
  Eigen::Ref<const Eigen::VectorXd> extra;
};

// log.csv: a header naming every column (q_*, v_*, tau_*, com_*, zmp_*, the measured contact
// forces left_f*/right_f*, then the caller's `extra` columns: the controller's references,
// task errors and QP forces), then one row per control tick. Columns with no value (the ZMP in
// the air, a non-finite extra value) are empty.
class RunLog {
 public:
  // Creates the file and writes the header; throws std::runtime_error naming the path.
  RunLog(const std::string& path, const model::Model& model,
         const std::vector<std::string>& extra_columns);

  void write(const LogRow& row);

 private:
  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  void writeNumber(double value);
  void writeVector(const Eigen::Ref<const Eigen::VectorXd>& values);

  std::unique_ptr<std::FILE, FileCloser> file_;
};

}  // namespace servowalk::app
