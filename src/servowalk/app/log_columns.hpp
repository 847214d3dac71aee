#pragma once

#include <Eigen/Core>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace servowalk::app {

// The columns a run adds to log.csv beyond the state and the contacts, each group's names
// registered together with the function that fills its values, so that a name and its value
// cannot drift apart. fill() writes one row in registration order and allocates nothing.
class LogColumns {
 public:
  // Fills exactly as many values as the group has names (a non-finite value logs empty).
  using Filler = std::function<void(std::span<double> values)>;

  // Appends a group of columns.
  void add(std::vector<std::string> names, Filler filler);
  // Appends one column.
  void add(std::string name, std::function<double()> value);
  // Appends three columns NAME_x, NAME_y, NAME_z.
  void addXyz(const std::string& name, std::function<Eigen::Vector3d()> value);

  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  // One row; `row` has names().size() entries.
  void fill(Eigen::Ref<Eigen::VectorXd> row) const;

 private:
  struct Group {
    std::size_t first;
    std::size_t size;
    Filler filler;
  };
  std::vector<std::string> names_;
  std::vector<Group> groups_;
};

}  // namespace servowalk::app
