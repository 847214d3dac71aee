#include "servowalk/app/log_columns.hpp"

#include <stdexcept>
#include <utility>

namespace servowalk::app {

void LogColumns::add(std::vector<std::string> names, Filler filler) {
  if (names.empty() || !filler) {
    throw std::invalid_argument("LogColumns::add: a group needs names and a filler");
  }
  groups_.push_back({names_.size(), names.size(), std::move(filler)});
  for (std::string& name : names) {
    names_.push_back(std::move(name));
  }
}

void LogColumns::add(std::string name, std::function<double()> value) {
  add(std::vector<std::string>{std::move(name)},
      [value = std::move(value)](std::span<double> out) { out[0] = value(); });
}

void LogColumns::addXyz(const std::string& name, std::function<Eigen::Vector3d()> value) {
  add({name + "_x", name + "_y", name + "_z"}, [value = std::move(value)](std::span<double> out) {
    Eigen::Map<Eigen::Vector3d>(out.data()) = value();
  });
}

void LogColumns::fill(Eigen::Ref<Eigen::VectorXd> row) const {
  if (row.size() != static_cast<Eigen::Index>(names_.size())) {
    throw std::invalid_argument("LogColumns::fill: the row does not have one value per column");
  }
  for (const Group& group : groups_) {
    group.filler(std::span<double>(row.data() + group.first, group.size));
  }
}

}  // namespace servowalk::app
