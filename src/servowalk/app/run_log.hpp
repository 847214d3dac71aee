#pragma once

#include <Eigen/Core>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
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
// the air, a non-finite extra value) are empty. write() only copies the row's numbers into a
// preallocated ring; a writer thread formats and writes them, so the control loop does not
// spend its time on text (formatting the several hundred numbers of a row costs a sizeable
// share of a control tick).
class RunLog {
 public:
  // Creates the file, writes the header and starts the writer; throws std::runtime_error
  // naming the path.
  RunLog(const std::string& path, const model::Model& model,
         const std::vector<std::string>& extra_columns);
  // Writes the rows still queued, then closes the file.
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;

  // Queues one row (waits while the ring is full); allocates nothing.
  void write(const LogRow& row);

 private:
  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  static constexpr std::size_t kRingRows = 256;
  static constexpr std::size_t kBatchRows = 32;  // rows the writer wakes up for

  void writerLoop();
  void formatRow(const double* numbers);
  void writeNumber(double value);

  std::unique_ptr<std::FILE, FileCloser> file_;
  std::size_t width_;         // numbers per row, the header's column count
  std::vector<double> ring_;  // kRingRows rows of width_ numbers
  std::size_t head_ = 0;      // rows queued so far
  std::size_t tail_ = 0;      // rows written so far
  bool closing_ = false;
  std::mutex mutex_;
  std::condition_variable queued_;
  std::condition_variable written_;
  std::thread writer_;  // last: started once everything above exists
};

}  // namespace servowalk::app
