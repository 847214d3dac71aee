// log.csv's run columns: each group's names registered with the function that fills them.
#include "servowalk/app/log_columns.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace servowalk::app {
namespace {

TEST(LogColumns, ValuesFillTheirOwnNamesInRegistrationOrder) {
  LogColumns columns;
  double a = 1.0;
  Eigen::Vector3d p(2.0, 3.0, 4.0);
  columns.add("a", [&a] { return a; });
  columns.addXyz("p", [&p] { return p; });
  columns.add({"b", "c"}, [](std::span<double> out) {
    ASSERT_EQ(out.size(), 2U);
    out[0] = 5.0;
    out[1] = 6.0;
  });
  const std::vector<std::string> expected{"a", "p_x", "p_y", "p_z", "b", "c"};
  EXPECT_EQ(columns.names(), expected);
  Eigen::VectorXd row = Eigen::VectorXd::Zero(6);
  columns.fill(row);
  EXPECT_EQ(row, (Eigen::VectorXd(6) << 1, 2, 3, 4, 5, 6).finished());
  a = -1.0;
  p.y() = 7.0;
  columns.fill(row);  // the values of now, not of registration
  EXPECT_EQ(row, (Eigen::VectorXd(6) << -1, 2, 7, 4, 5, 6).finished());
}

TEST(LogColumns, AGroupNeedsNamesAndAFillerAndARowItsSize) {
  LogColumns columns;
  EXPECT_THROW(columns.add(std::vector<std::string>{}, [](std::span<double>) {}),
               std::invalid_argument);
  EXPECT_THROW(columns.add({"x"}, LogColumns::Filler{}), std::invalid_argument);
  columns.add("x", [] { return 0.0; });
  Eigen::VectorXd wrong = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(columns.fill(wrong), std::invalid_argument);
}

}  // namespace
}  // namespace servowalk::app
