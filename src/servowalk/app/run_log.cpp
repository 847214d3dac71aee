#include "servowalk/app/run_log.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace servowalk::app {

namespace {

std::string header(const model::Model& model, const std::vector<std::string>& extra) {
  std::string out = "time";
  for (const char* axis : {"x", "y", "z", "qx", "qy", "qz", "qw"}) {
    out += std::string(",q_base_") + axis;
  }
  for (int joint = 0; joint < model.njoints(); ++joint) {
    out += ",q_" + model.jointName(joint);
  }
  for (const char* axis : {"vx", "vy", "vz", "wx", "wy", "wz"}) {
    out += std::string(",v_base_") + axis;
  }
  for (int joint = 0; joint < model.njoints(); ++joint) {
    out += ",v_" + model.jointName(joint);
  }
  for (int joint = 0; joint < model.njoints(); ++joint) {
    out += ",tau_" + model.jointName(joint);
  }
  out += ",com_x,com_y,com_z,zmp_x,zmp_y,zmp_margin";
  for (const char* foot : {"left", "right"}) {
    for (const char* axis : {"x", "y", "z"}) {
      out += std::string(",") + foot + "_f" + axis;
    }
  }
  for (const std::string& name : extra) {
    out += "," + name;
  }
  return out + "\n";
}

}  // namespace

RunLog::RunLog(const std::string& path, const model::Model& model,
               const std::vector<std::string>& extra_columns)
    : file_(std::fopen(path.c_str(), "w")) {
  if (!file_) {
    throw std::runtime_error(path + ": cannot create the log");
  }
  const std::string text = header(model, extra_columns);
  std::fputs(text.c_str(), file_.get());
  width_ = static_cast<std::size_t>(std::count(text.begin(), text.end(), ',')) + 1;
  ring_.assign(kRingRows * width_, 0.0);
  writer_ = std::thread([this] { writerLoop(); });
}

RunLog::~RunLog() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  queued_.notify_one();
  writer_.join();
}

void RunLog::write(const LogRow& row) {
  std::unique_lock<std::mutex> lock(mutex_);
  written_.wait(lock, [this] { return head_ - tail_ < kRingRows; });
  double* out = ring_.data() + (head_ % kRingRows) * width_;
  lock.unlock();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto put = [&out](const Eigen::Ref<const Eigen::VectorXd>& values) {
    out = std::copy(values.data(), values.data() + values.size(), out);
  };
  *out++ = row.time;
  put(row.q);
  put(row.v);
  put(row.tau);
  put(row.p_world_com);
  *out++ = row.contacts.zmp_valid ? row.contacts.p_world_zmp.x() : nan;
  *out++ = row.contacts.zmp_valid ? row.contacts.p_world_zmp.y() : nan;
  *out++ = row.zmp_margin.value_or(nan);
  put(row.contacts.left.force_world);
  put(row.contacts.right.force_world);
  put(row.extra);
  lock.lock();
  const bool batch_ready = ++head_ - tail_ == kBatchRows;
  lock.unlock();
  if (batch_ready) {
    queued_.notify_one();
  }
}

void RunLog::writerLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    queued_.wait(lock, [this] { return head_ - tail_ >= kBatchRows || closing_; });
    if (head_ == tail_) {
      return;  // closing, nothing left
    }
    const std::size_t last = head_;
    lock.unlock();
    for (std::size_t k = tail_; k < last; ++k) {
      formatRow(ring_.data() + (k % kRingRows) * width_);
    }
    lock.lock();
    tail_ = last;
    written_.notify_one();
  }
}

void RunLog::formatRow(const double* numbers) {
  std::fprintf(file_.get(), "%.6f", numbers[0]);
  for (std::size_t i = 1; i < width_; ++i) {
    writeNumber(numbers[i]);
  }
  std::fputc('\n', file_.get());
}

void RunLog::writeNumber(double value) {
  // ",%.9g" through std::to_chars (same text, several times faster than printf); empty when
  // not finite.
  char text[32] = {','};
  std::size_t size = 1;
  if (std::isfinite(value)) {
    const std::to_chars_result result =
        std::to_chars(text + 1, text + sizeof(text), value, std::chars_format::general, 9);
    size = static_cast<std::size_t>(result.ptr - text);
  }
  std::fwrite(text, 1, size, file_.get());
}

}  // namespace servowalk::app
