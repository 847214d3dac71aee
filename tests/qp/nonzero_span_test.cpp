// The spans of a row's nonzeros and the scan of C's rows, against brute force.
#include "servowalk/qp/nonzero_span.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "random_problems.hpp"
#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/row_scan.hpp"

namespace servowalk::qp {
namespace {

// The span from the first to the last nonzero entry, one by one, widened to packets.
NonzeroSpan bruteForceSpan(const Eigen::RowVectorXd& v) {
  int first = -1;
  int last = -1;
  for (int j = 0; j < v.size(); ++j) {
    if (v(j) != 0.0) {
      first = first < 0 ? j : first;
      last = j;
    }
  }
  return first < 0 ? NonzeroSpan{} : NonzeroSpan{alignedStart(first), paddedSize(last + 1)};
}

// Rows with their spans, of a width that is a multiple of kPaddedRows (as the solver's C).
RowMajorMatrix spannedRows(std::mt19937& rng, int rows, int cols) {
  RowMajorMatrix M = testing::gaussianInSpans(rng, rows, cols);
  M.row(rows / 2).setZero();       // a zero row too
  M(rows - 1, cols - 1) = 1e-300;  // tiny is not zero
  return M;
}

TEST(NonzeroSpanTest, MatchesTheFirstAndLastNonzeroEntryWidenedToPackets) {
  std::mt19937 rng(3);
  for (int size = 1; size <= 150; ++size) {
    const RowMajorMatrix M = testing::gaussianInSpans(rng, 8, size);
    for (int i = 0; i < 8; ++i) {
      const NonzeroSpan span = alignedNonzeroSpan(M.row(i));
      const NonzeroSpan expected = bruteForceSpan(M.row(i));
      EXPECT_EQ(span.begin, expected.begin) << size << " " << i;
      EXPECT_EQ(span.end, expected.end) << size << " " << i;
    }
    const NonzeroSpan zero = alignedNonzeroSpan(Eigen::RowVectorXd::Zero(size));
    EXPECT_EQ(zero.end, 0) << size;
  }
}

// The end after the last nonzero, looked for down to every floor, against a scan one by one;
// tiny entries and zero tails of every length, on or off a packet boundary.
TEST(NonzeroSpanTest, EndMatchesTheLastNonzeroEntryAboveTheFloor) {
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

// The squared norms of M's rows, one sum per row in another order than Eigen's: within 1e-15
// of the largest.
void expectSquaredNorms(const RowMajorMatrix& M, const Eigen::VectorXd& squared_norm, int cols) {
  const Eigen::VectorXd expected = M.rowwise().squaredNorm();
  EXPECT_LE((squared_norm - expected).lpNorm<Eigen::Infinity>(),
            1e-15 * expected.lpNorm<Eigen::Infinity>())
      << cols;
}

// The squared norms and the spans found on a first scan, against brute force, on rows padded
// as the solver's C (every width a multiple of kPaddedRows up to 152).
TEST(RowScanTest, FindsTheSpansAndTheSquaredNorms) {
  std::mt19937 rng(6);
  for (int cols = 8; cols <= 152; cols += 8) {
    const RowMajorMatrix M = spannedRows(rng, 30, cols);
    Eigen::VectorXd squared_norm = Eigen::VectorXd::Constant(30, -1.0);
    std::vector<NonzeroSpan> spans(30);
    EXPECT_TRUE(scanRows(M, nullptr, squared_norm, spans).spans_changed) << cols;
    expectSquaredNorms(M, squared_norm, cols);
    for (int i = 0; i < 30; ++i) {
      EXPECT_EQ(spans[i].begin, bruteForceSpan(M.row(i)).begin) << cols << " " << i;
      EXPECT_EQ(spans[i].end, bruteForceSpan(M.row(i)).end) << cols << " " << i;
    }
  }
}

// Spans are kept while every row stays inside its own; a row outside its span has it found
// again.
TEST(RowScanTest, KeepsSpansThatStillHoldAndFindsTheOthersAgain) {
  std::mt19937 rng(5);
  for (int cols = 8; cols <= 152; cols += 8) {
    RowMajorMatrix M = spannedRows(rng, 30, cols);
    std::vector<NonzeroSpan> spans(30);
    Eigen::VectorXd squared_norm(30);
    EXPECT_TRUE(scanRows(M, nullptr, squared_norm, spans).spans_changed);
    // The same pattern, new values: every span still holds and is kept.
    M = (M.array() != 0.0).select(testing::gaussian(rng, 30, cols), 0.0);
    EXPECT_FALSE(scanRows(M, nullptr, squared_norm, spans).spans_changed) << cols;
    // A span widened by hand is kept as it is (it still holds); a nonzero outside a span is
    // found.
    spans[0] = {0, cols};
    EXPECT_FALSE(scanRows(M, nullptr, squared_norm, spans).spans_changed) << cols;
    EXPECT_EQ(spans[0].end, cols);
    if (cols > kPaddedRows) {
      M.row(3).setZero();
      M(3, cols - 1) = -2.0;
      spans[3] = {0, kPaddedRows};
      EXPECT_TRUE(scanRows(M, nullptr, squared_norm, spans).spans_changed) << cols;
      EXPECT_EQ(spans[3].begin, alignedStart(cols - 1));
      EXPECT_EQ(spans[3].end, cols);
      // The norms are those of the rows as they are now.
      expectSquaredNorms(M, squared_norm, cols);
    }
  }
}

// With a padded copy (every width 1…75, so whole packets, a partial one, or both): the copy
// holds the rows followed by the zeros it had, and the spans and norms are those of the rows.
TEST(RowScanTest, CopiesTheRowsIntoThePaddedMatrixAndScansTheCopy) {
  std::mt19937 rng(12);
  for (int cols = 1; cols <= 75; ++cols) {
    const RowMajorMatrix M = spannedRows(rng, 20, cols);
    RowMajorMatrix padded = RowMajorMatrix::Zero(20, paddedSize(cols));
    Eigen::VectorXd squared_norm(20);
    std::vector<NonzeroSpan> spans(20);
    const RowScan scan = scanRows(M, &padded, squared_norm, spans);
    EXPECT_TRUE(scan.finite) << cols;
    EXPECT_EQ(padded.leftCols(cols), M) << cols;
    EXPECT_TRUE(padded.rightCols(paddedSize(cols) - cols).isZero(0.0)) << cols;
    expectSquaredNorms(M, squared_norm, cols);
    for (int i = 0; i < 20; ++i) {
      EXPECT_EQ(spans[i].end, bruteForceSpan(M.row(i)).end) << cols << " " << i;
    }
  }
}

// A NaN, +∞ or −∞ at any entry (in a whole packet or in the partial one) makes the rows not
// finite; −0 and the largest finite values do not.
TEST(RowScanTest, FindsANonFiniteEntryAnywhere) {
  std::mt19937 rng(13);
  const int cols = 70;
  RowMajorMatrix M = spannedRows(rng, 5, cols);
  M(1, 3) = -0.0;
  M(2, 69) = std::numeric_limits<double>::max();
  M(3, 0) = -std::numeric_limits<double>::max();
  RowMajorMatrix padded = RowMajorMatrix::Zero(5, paddedSize(cols));
  Eigen::VectorXd squared_norm(5);
  std::vector<NonzeroSpan> spans(5);
  EXPECT_TRUE(scanRows(M, &padded, squared_norm, spans).finite);
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < cols; ++j) {
        RowMajorMatrix N = M;
        N(i, j) = bad;
        EXPECT_FALSE(scanRows(N, &padded, squared_norm, spans).finite)
            << bad << " " << i << " " << j;
      }
    }
  }
}

}  // namespace
}  // namespace servowalk::qp
