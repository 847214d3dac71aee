// The end of a vector's nonzeros, against a scan one by one.
#include "servowalk/qp/nonzero_end.hpp"

#include <gtest/gtest.h>

#include <random>

#include "random_problems.hpp"

namespace servowalk::qp {
namespace {

// The end after the last nonzero, looked for down to every floor, against a scan one by one;
// tiny entries and zero tails of every length, on or off a packet boundary.
TEST(NonzeroEndTest, MatchesTheLastNonzeroEntryAboveTheFloor) {
  std::mt19937 rng(4);
  for (int size = 1; size <= 80; ++size) {
    const RowMajorMatrix M = testing::gaussianInSpans(rng, 8, size);
    for (int i = 0; i < 8; ++i) {
      Eigen::VectorXd v = M.row(i).transpose();
      v(i % size) = i == 3 ? 1e-300 : v(i % size);
      for (int floor = 0; floor <= size; ++floor) {
        int expected = size;
        while (expected > floor && v(expected - 1) == 0.0) {
          --expected;
        }
        EXPECT_EQ(nonzeroEnd(v, floor), expected) << size << " " << i << " " << floor;
      }
    }
  }
}

}  // namespace
}  // namespace servowalk::qp
