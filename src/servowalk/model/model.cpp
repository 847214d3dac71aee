#include "servowalk/model/model.hpp"

namespace servowalk::model {

std::optional<int> Model::findFrame(std::string_view frame_name) const {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].name == frame_name) {
      return static_cast<int>(i);
    }
  }
  return std::nullopt;
}

std::optional<int> Model::findJoint(std::string_view joint) const {
  for (int j = 0; j < njoints(); ++j) {
    if (jointName(j) == joint) {
      return j;
    }
  }
  return std::nullopt;
}

std::optional<int> Model::findJointBody(std::string_view joint) const {
  for (int i = 1; i < nbodies; ++i) {
    if (joint_names[i] == joint) {
      return i;
    }
  }
  return std::nullopt;
}

double Model::totalMass() const {
  double mass = 0.0;
  for (const auto& inertia : inertias) {
    mass += inertia.mass;
  }
  return mass;
}

}  // namespace servowalk::model
