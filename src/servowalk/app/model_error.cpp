#include "servowalk/app/model_error.hpp"

#include <algorithm>
#include <random>

namespace servowalk::app {

model::RobotModule withModelError(const model::RobotModule& module, const ModelError& error) {
  model::RobotModule out = module;
  std::mt19937_64 rng(error.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (model::Inertia& inertia : out.model.inertias) {
    const double factor = std::max(0.05, error.mass_scale * (1.0 + error.mass_noise * noise(rng)));
    inertia.mass *= factor;
    inertia.I_com *= factor;
  }
  out.model.inertias[0].com += error.com_offset;
  return out;
}

}  // namespace servowalk::app
