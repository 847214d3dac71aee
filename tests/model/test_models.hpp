#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "random_urdf.hpp"
#include "servowalk/model/configuration.hpp"
#include "servowalk/model/urdf_loader.hpp"

namespace servowalk::testing {

// A named model for parameterised tests: the shipped robots and random trees.
struct NamedModel {
  std::string name;
  model::Model model;
};

inline std::string robotPath(const std::string& relative) {
  return std::string(SERVOWALK_SOURCE_DIR) + "/robots/" + relative;
}

inline std::vector<NamedModel> testModels() {
  std::vector<NamedModel> models;
  models.push_back({"hrp4like", model::loadUrdf(robotPath("hrp4like/hrp4like.urdf"))});
  models.push_back({"biped12", model::loadUrdf(robotPath("biped12/biped12.urdf"))});
  for (std::uint32_t seed : {1U, 2U, 3U}) {
    models.push_back({"random_tree_" + std::to_string(seed),
                      model::parseUrdf(randomTreeUrdf(seed, 18), "random")});
  }
  for (std::uint32_t seed : {4U, 5U}) {
    models.push_back({"random_mimic_tree_" + std::to_string(seed),
                      model::parseUrdf(randomTreeUrdf(seed, 18, true), "random")});
  }
  return models;
}

// n independent standard normal samples.
inline Eigen::VectorXd gaussianVector(int n, std::mt19937& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    v[i] = gauss(rng);
  }
  return v;
}

// q ⊕ t v: the configuration after moving at the constant velocity v for time t.
inline Eigen::VectorXd stepped(const model::Model& model, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v, double t) {
  Eigen::VectorXd out(model.nq);
  model::integrate(model, q, t * v, out);
  return out;
}

// A test parameterised by the index of a model of testModels(), loaded once per suite.
class ModelsTest : public ::testing::TestWithParam<int> {
 protected:
  static void SetUpTestSuite() { models_ = new std::vector<NamedModel>(testModels()); }
  static void TearDownTestSuite() {
    delete models_;
    models_ = nullptr;
  }
  const NamedModel& named() const { return (*models_)[GetParam()]; }

 private:
  static inline std::vector<NamedModel>* models_ = nullptr;
};

// The test name suffix of a ModelsTest instance: the model's name.
inline std::string modelName(const ::testing::TestParamInfo<int>& info) {
  return testModels()[info.param].name;
}

}  // namespace servowalk::testing
