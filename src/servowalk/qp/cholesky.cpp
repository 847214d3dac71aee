#include "servowalk/qp/cholesky.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/triangular_solve.hpp"

namespace servowalk::qp {
namespace {

// A = L Lᵀ in place on the lower triangle, left-looking (Golub & Van Loan 2013, §4.2, the
// gaxpy Cholesky): column j is A(j:n, j) − L(j:n, 0:j) L(j, 0:j)ᵀ, one matrix-vector product,
// scaled by the reciprocal of its first entry's square root. At n ≤ 70 it is about twice as
// fast as Eigen's blocked LLT. False if a pivot is not positive (or NaN).
bool factorDenseInPlace(Eigen::Ref<Eigen::MatrixXd> A) {
  const Eigen::Index n = A.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    auto column = A.col(j).tail(n - j);
    if (j > 0) {
      column.noalias() -= A.block(j, 0, n - j, j) * A.row(j).head(j).transpose();
    }
    const double pivot = column(0);
    if (!(pivot > 0.0)) {
      return false;
    }
    column *= 1.0 / std::sqrt(pivot);
  }
  return true;
}

using Square = Eigen::Matrix<double, kPaddedRows, kPaddedRows>;
using Column = Eigen::Matrix<double, kPaddedRows, 1>;
using AlignedColumn = Eigen::Map<Column, Eigen::AlignedMax>;
using ConstAlignedColumn = Eigen::Map<const Column, Eigen::AlignedMax>;

// The inverse of L's diagonal block of b ≤ kPaddedRows rows from row k, as a lower triangular
// kPaddedRows-square matrix padded with the identity: forward substitution on the identity's
// columns, which at this size costs less than Eigen's general triangular solve sets up.
Square inverseOfLowerBlock(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index k,
                           Eigen::Index b) {
  Square inverse;
  inverse.setIdentity();
  for (Eigen::Index c = 0; c < b; ++c) {
    for (Eigen::Index i = c; i < b; ++i) {
      double sum = i == c ? 1.0 : 0.0;
      for (Eigen::Index m = c; m < i; ++m) {
        sum -= L(k + i, k + m) * inverse(m, c);
      }
      inverse(i, c) = sum / L(k + i, k + i);
    }
  }
  return inverse;
}

// Columns solved together by solveLowerInPlace: their chains of multiply-adds are independent,
// so that the core overlaps them (one column's chain of 8 waits on each step's latency).
constexpr int kColumnsInFlight = 8;

// Columns j…j+kCount−1 of X: rows k…k+7 ← inverse · themselves, then the `rows` rows after
// them less panel · (those rows), all kCount columns at once.
template <int kCount>
void solveBlockRows(const Square& inverse, const Eigen::MatrixXd& panel, Eigen::Index rows,
                    Eigen::MatrixXd& X, Eigen::Index k, Eigen::Index j) {
  std::array<Column, kCount> y;
  for (int c = 0; c < kCount; ++c) {
    AlignedColumn x(&X(k, j + c));
    y[c] = inverse.lazyProduct(x);
    x = y[c];
  }
  for (Eigen::Index r = 0; r < rows; r += kPaddedRows) {
    std::array<Column, kCount> sum;
    for (int c = 0; c < kCount; ++c) {
      sum[c] = AlignedColumn(&X(k + kPaddedRows + r, j + c));
    }
    for (int m = 0; m < kPaddedRows; ++m) {
      const Column p = ConstAlignedColumn(&panel(r, m));
      for (int c = 0; c < kCount; ++c) {
        sum[c] -= y[c](m) * p;
      }
    }
    for (int c = 0; c < kCount; ++c) {
      AlignedColumn(&X(k + kPaddedRows + r, j + c)) = sum[c];
    }
  }
}

// choleskyInPlace on a leading block of the given size.
bool factorWithDiagonalTail(Eigen::Ref<Eigen::MatrixXd>& H, Eigen::Index dense) {
  const Eigen::Index n = H.rows();
  auto tail = H.diagonal().tail(n - dense);
  if (!(tail.array() > 0.0).all()) {
    return false;
  }
  tail = tail.cwiseSqrt();
  return factorDenseInPlace(H.topLeftCorner(dense, dense));
}

// Whether some row i of H in [begin, end) has a nonzero (or NaN) H(i, j), j < i.
bool hasEntryLeftOfDiagonal(const Eigen::Ref<const Eigen::MatrixXd>& H, Eigen::Index begin,
                            Eigen::Index end) {
  double sum = 0.0;
  if (end - begin == kPaddedRows) {
    Column packets = Column::Zero();
    for (Eigen::Index j = 0; j < begin; ++j) {
      packets += H.col(j).segment<kPaddedRows>(begin).cwiseAbs();
    }
    sum = packets.sum();
  } else {
    sum = H.block(begin, 0, end - begin, begin).cwiseAbs().sum();
  }
  for (Eigen::Index i = begin + 1; i < end; ++i) {
    sum += H.row(i).segment(begin, i - begin).cwiseAbs().sum();
  }
  return sum != 0.0;
}

}  // namespace

Eigen::Index denseLeadingSize(const Eigen::Ref<const Eigen::MatrixXd>& H) {
  // 1 + the last row with an entry left of its diagonal, looked for kPaddedRows rows at a
  // time from the bottom: in each block, the |entries| of the columns before it are summed
  // packet by packet (contiguous in memory, no branch per entry), those of the block's own
  // strict lower triangle one by one; the first block found nonzero is searched row by row.
  const Eigen::Index n = H.rows();
  for (Eigen::Index end = n; end > 0; end -= kPaddedRows) {
    const Eigen::Index begin = std::max<Eigen::Index>(end - kPaddedRows, 0);
    if (hasEntryLeftOfDiagonal(H, begin, end)) {
      Eigen::Index i = end - 1;
      while (!hasEntryLeftOfDiagonal(H, i, i + 1)) {
        --i;
      }
      return i + 1;
    }
  }
  return 0;
}

Eigen::Index choleskyInPlace(Eigen::Ref<Eigen::MatrixXd> H) {
  const Eigen::Index dense = denseLeadingSize(H);
  return factorWithDiagonalTail(H, dense) ? dense : -1;
}

bool choleskyInPlace(Eigen::Ref<Eigen::MatrixXd> H, Eigen::Index dense) {
  return factorWithDiagonalTail(H, dense);
}

void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index dense,
                       Eigen::MatrixXd& X, Eigen::Index q, Eigen::MatrixXd& panel) {
  // Block forward substitution (Golub & Van Loan 2013, §3.1): the rows of X of each block of
  // kPaddedRows rows of L are multiplied by the inverse of the block's diagonal triangle, then
  // leave the block's columns of L below it times themselves in the rows below. The inverses'
  // error grows with the condition of an 8 × 8 diagonal block of L, at most cond(H)^½.
  const Eigen::Index end = paddedSize(static_cast<int>(dense));
  for (Eigen::Index k = 0; k < dense; k += kPaddedRows) {
    // A last block short of kPaddedRows rows is padded with the identity, so that X's rows
    // after `dense` (the diagonal tail's) are left as they are; it has no rows below.
    const Eigen::Index b = std::min<Eigen::Index>(kPaddedRows, dense - k);
    const Square inverse = inverseOfLowerBlock(L, k, b);
    const Eigen::Index below = dense - k - b;
    const Eigen::Index rows = below > 0 ? end - k - b : 0;
    if (below > 0) {
      panel.topLeftCorner(below, b) = L.block(k + b, k, below, b);
      panel.middleRows(below, rows - below).setZero();  // to the packet boundary
    }
    Eigen::Index j = 0;
    for (; j + kColumnsInFlight <= q; j += kColumnsInFlight) {
      solveBlockRows<kColumnsInFlight>(inverse, panel, rows, X, k, j);
    }
    for (; j < q; ++j) {
      solveBlockRows<1>(inverse, panel, rows, X, k, j);
    }
  }
  const Eigen::Index n = L.rows();
  X.block(dense, 0, n - dense, q).array().colwise() /= L.diagonal().tail(n - dense).array();
}

void solveLowerVectorInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index dense,
                             const Eigen::Ref<const Eigen::VectorXd>& inverse_diagonal,
                             bool transpose, Eigen::Ref<Eigen::VectorXd> x) {
  const Eigen::Index tail = L.rows() - dense;
  solveTriangularVector(L.topLeftCorner(dense, dense), Triangle::kLower, transpose,
                        inverse_diagonal.head(dense), x.head(dense));
  x.tail(tail).array() *= inverse_diagonal.tail(tail).array();
}

}  // namespace servowalk::qp
