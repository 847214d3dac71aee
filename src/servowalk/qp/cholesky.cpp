#include "servowalk/qp/cholesky.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/triangular_solve.hpp"

namespace servowalk::qp {
namespace {

// The blocked factorisation's panels are kPaddedRows columns wide, and its rows go by blocks of
// kPaddedRows too (L's storage is padded, padding.hpp): fixed-size Eigen blocks, which stay in
// registers.
constexpr int kPanel = kPaddedRows;

// Rows r…r+Rows−1 of the panel's columns k…k+B−1.
template <int Rows, int B>
using PanelRows = Eigen::Matrix<double, Rows, B>;
template <int Rows, int B>
using PanelMap = Eigen::Map<PanelRows<Rows, B>, Eigen::AlignedMax, Eigen::OuterStride<>>;
template <int Rows>
using ConstColumnMap = Eigen::Map<const Eigen::Matrix<double, Rows, 1>, Eigen::AlignedMax>;

// The panel's rows r… less L(r:, 0:k) L(k:k+B, 0:k)ᵀ, their update by the columns left of
// the panel, summed apart and subtracted once.
template <int Rows, int B>
PanelRows<Rows, B> updatedPanelRows(double* A, Eigen::Index stride, Eigen::Index k,
                                    Eigen::Index r) {
  PanelRows<Rows, B> x = PanelMap<Rows, B>(A + k * stride + r, Eigen::OuterStride<>(stride));
  if (k == 0) {
    return x;
  }
  PanelRows<Rows, B> sum = PanelRows<Rows, B>::Zero();
  for (Eigen::Index m = 0; m < k; ++m) {
    const double* column = A + m * stride;
    sum.noalias() += ConstColumnMap<Rows>(column + r) *
                     Eigen::Map<const Eigen::Matrix<double, 1, B>>(column + k);
  }
  return x - sum;
}

// The factor L_D = L̃ S of a panel's diagonal block: L̃ D L̃ᵀ (Golub & Van Loan 2013, §4.1.2),
// whose chain of pivots holds no square root, and S = D^½.
struct DiagonalFactor {
  std::array<std::array<double, kPanel>, kPanel> minus_unit;  // [c][i] = −L̃(i, c), i > c
  std::array<double, kPanel> root;                            // S
  std::array<double, kPanel> inverse_root;                    // S⁻¹
};

// The updated diagonal block (block(i, c) = A(k + i, k + c), read for i ≥ c) → its factor,
// written to A's lower triangle; false if a pivot is not positive (or NaN).
template <int B>
bool factorDiagonalBlock(PanelRows<kPanel, B>& block, double* A, Eigen::Index stride,
                         Eigen::Index k, DiagonalFactor& f) {
  // Unrolled whole, so that the block stays in registers.
#pragma GCC unroll 8
  for (int c = 0; c < B; ++c) {
    const double pivot = block(c, c);
    if (!(pivot > 0.0)) {
      return false;
    }
    const double inverse = 1.0 / pivot;
    std::array<double, B> a{};
#pragma GCC unroll 8
    for (int j = c + 1; j < B; ++j) {
      a[j] = block(j, c);
      block(j, c) = a[j] * inverse;
    }
#pragma GCC unroll 8
    for (int j = c + 1; j < B; ++j) {
#pragma GCC unroll 8
      for (int i = j; i < B; ++i) {
        block(i, j) -= block(i, c) * a[j];
      }
    }
    f.root[c] = std::sqrt(pivot);
  }
  for (int c = 0; c < B; ++c) {
    f.inverse_root[c] = 1.0 / f.root[c];
    double* column = A + (k + c) * stride + k;
    column[c] = f.root[c];
    for (int i = c + 1; i < B; ++i) {
      f.minus_unit[c][i] = -block(i, c);
      column[i] = block(i, c) * f.root[c];
    }
  }
  return true;
}

// The panel's rows r… (Rows of them) below its diagonal block: updated, then X ← X L_D⁻ᵀ,
// i.e. Y L̃ᵀ = X by columns and X = Y S⁻¹, in registers.
template <int Rows, int B>
void solvePanelRows(double* A, Eigen::Index stride, Eigen::Index k, Eigen::Index r,
                    const DiagonalFactor& f) {
  PanelRows<Rows, B> x = updatedPanelRows<Rows, B>(A, stride, k, r);
#pragma GCC unroll 8
  for (int c = 1; c < B; ++c) {
#pragma GCC unroll 8
    for (int m = 0; m < c; ++m) {
      x.col(c) += f.minus_unit[m][c] * x.col(m);
    }
  }
  PanelMap<Rows, B> stored(A + k * stride + r, Eigen::OuterStride<>(stride));
  for (int c = 0; c < B; ++c) {
    stored.col(c) = f.inverse_root[c] * x.col(c);
  }
}

// Columns k…k+B−1 of the factor (right-looking within the panel, left-looking across panels:
// Golub & Van Loan 2013, §4.2.9), rows up to `end` (a multiple of kPaddedRows).
template <int B>
bool factorPanel(double* A, Eigen::Index stride, Eigen::Index k, Eigen::Index end) {
  PanelRows<kPanel, B> block = updatedPanelRows<kPanel, B>(A, stride, k, k);
  DiagonalFactor f;
  if (!factorDiagonalBlock<B>(block, A, stride, k, f)) {
    return false;
  }
  Eigen::Index r = k + kPanel;
  for (; r + 3 * kPanel <= end; r += 3 * kPanel) {  // three blocks of rows at a time
    solvePanelRows<3 * kPanel, B>(A, stride, k, r, f);
  }
  for (; r < end; r += kPanel) {
    solvePanelRows<kPanel, B>(A, stride, k, r, f);
  }
  return true;
}

template <int B>
bool factorPanelOfWidth(int width, double* A, Eigen::Index stride, Eigen::Index k,
                        Eigen::Index end) {
  if constexpr (B > 1) {
    if (width < B) {
      return factorPanelOfWidth<B - 1>(width, A, stride, k, end);
    }
  }
  return factorPanel<B>(A, stride, k, end);
}

// A = L Lᵀ in place on the lower triangle of L's leading dense×dense block, by panels of
// kPanel columns on whole blocks of rows (L's storage is padded: padding.hpp). Eigen's LLT and
// a left-looking column Cholesky are slower at the solver's sizes, whose factorisation is a
// chain of dependent pivots (BM_Cholesky* in bench/qp/kernel_bench.cpp). False if a pivot is
// not positive (or NaN).
bool factorDenseInPlace(Eigen::MatrixXd& L, Eigen::Index dense) {
  const auto end = static_cast<Eigen::Index>(paddedSize(static_cast<int>(dense)));
  for (Eigen::Index k = 0; k < dense; k += kPanel) {
    const auto width = static_cast<int>(std::min<Eigen::Index>(kPanel, dense - k));
    if (!factorPanelOfWidth<kPanel>(width, L.data(), L.outerStride(), k, end)) {
      return false;
    }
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
Square inverseOfLowerBlock(const Eigen::Ref<const Eigen::MatrixXd>& L,
                           const Eigen::Ref<const Eigen::VectorXd>& inverse_diagonal,
                           Eigen::Index k, Eigen::Index b) {
  Square inverse;
  inverse.setIdentity();
  for (Eigen::Index c = 0; c < b; ++c) {
    for (Eigen::Index i = c; i < b; ++i) {
      double sum = i == c ? 1.0 : 0.0;
      for (Eigen::Index m = c; m < i; ++m) {
        sum -= L(k + i, k + m) * inverse(m, c);
      }
      inverse(i, c) = sum * inverse_diagonal(k + i);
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
bool factorWithDiagonalTail(Eigen::MatrixXd& L, Eigen::Index n, Eigen::Index dense) {
  auto tail = L.diagonal().segment(dense, n - dense);
  if (!(tail.array() > 0.0).all()) {
    return false;
  }
  tail = tail.cwiseSqrt();
  return factorDenseInPlace(L, dense);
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

Eigen::Index choleskyInPlace(Eigen::MatrixXd& L, Eigen::Index n) {
  const Eigen::Index dense = denseLeadingSize(L.topLeftCorner(n, n));
  return factorWithDiagonalTail(L, n, dense) ? dense : -1;
}

bool choleskyInPlace(Eigen::MatrixXd& L, Eigen::Index n, Eigen::Index dense) {
  return factorWithDiagonalTail(L, n, dense);
}

void solveLowerInPlace(const Eigen::Ref<const Eigen::MatrixXd>& L, Eigen::Index dense,
                       const Eigen::Ref<const Eigen::VectorXd>& inverse_diagonal,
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
    const Square inverse = inverseOfLowerBlock(L, inverse_diagonal, k, b);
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
  X.block(dense, 0, n - dense, q).array().colwise() *= inverse_diagonal.tail(n - dense).array();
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
