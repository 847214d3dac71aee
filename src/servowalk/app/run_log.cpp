#include "servowalk/app/run_log.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace servowalk::app {

namespace {

std::string header(const model::Model& model, const std::vector<std::string>& extra) {
  std::string out = "time";
  for (const char* axis : {"x", "y", "z", "qx", "qy", "qz", "qw"}) {
    out += std::string(",q_base_") + axis;
  }
  for (int body = 1; body < model.nbodies; ++body) {
    out += ",q_" + model.joint_names[body];
  }
  for (const char* axis : {"vx", "vy", "vz", "wx", "wy", "wz"}) {
    out += std::string(",v_base_") + axis;
  }
  for (int body = 1; body < model.nbodies; ++body) {
    out += ",v_" + model.joint_names[body];
  }
  for (int body = 1; body < model.nbodies; ++body) {
    out += ",tau_" + model.joint_names[body];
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
  std::fputs(header(model, extra_columns).c_str(), file_.get());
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

void RunLog::writeVector(const Eigen::Ref<const Eigen::VectorXd>& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    writeNumber(values[i]);
  }
}

void RunLog::write(const LogRow& row) {
  std::fprintf(file_.get(), "%.6f", row.time);
  writeVector(row.q);
  writeVector(row.v);
  writeVector(row.tau);
  writeVector(row.p_world_com);
  if (row.contacts.zmp_valid) {
    writeVector(row.contacts.p_world_zmp);
  } else {
    std::fputs(",,", file_.get());
  }
  if (row.zmp_margin) {
    writeNumber(*row.zmp_margin);
  } else {
    std::fputs(",", file_.get());
  }
  writeVector(row.contacts.left.force_world);
  writeVector(row.contacts.right.force_world);
  writeVector(row.extra);
  std::fputc('\n', file_.get());
}

}  // namespace servowalk::app
