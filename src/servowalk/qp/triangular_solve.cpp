#include "servowalk/qp/triangular_solve.hpp"

#include <algorithm>
#include <array>

#include "servowalk/qp/padding.hpp"

namespace servowalk::qp {
namespace {

using Eigen::Index;

// S(r, c) of the triangle solved with: T(r, c), or T(c, r) when it is T's transpose.
template <bool kTransposed>
double entry(const double* T, Index stride, Index r, Index c) {
  return kTransposed ? T[r * stride + c] : T[c * stride + r];
}

// x(lo : lo+kPaddedRows) ← S⁻¹ x(lo : lo+kPaddedRows) for S's diagonal block there, lower
// (kForward) or upper: the loops unrolled, the block's entries in registers.
template <bool kTransposed, bool kForward>
void solveWholeBlock(const double* T, Index stride, Index lo, const double* d, double* x) {
  std::array<double, kPaddedRows> t{};
#pragma GCC unroll 8
  for (Index r = 0; r < kPaddedRows; ++r) {
    t[r] = x[lo + r];
  }
#pragma GCC unroll 8
  for (Index step = 0; step < kPaddedRows; ++step) {
    const Index i = kForward ? step : kPaddedRows - 1 - step;
    // Row i of S as a dot with the entries solved before it when it is T's column i (S = Tᵀ),
    // else column i of S subtracted from the entries still to solve: either way T is read
    // down its columns.
    const double* column = T + (lo + i) * stride + lo;
    if constexpr (kTransposed) {
#pragma GCC unroll 8
      for (Index r = 0; r < kPaddedRows; ++r) {
        if (kForward ? r < i : r > i) {
          t[i] -= column[r] * t[r];
        }
      }
      t[i] *= d[lo + i];
    } else {
      t[i] *= d[lo + i];
#pragma GCC unroll 8
      for (Index r = 0; r < kPaddedRows; ++r) {
        if (kForward ? r > i : r < i) {
          t[r] -= column[r] * t[i];
        }
      }
    }
  }
#pragma GCC unroll 8
  for (Index r = 0; r < kPaddedRows; ++r) {
    x[lo + r] = t[r];
  }
}

// The same for a block of size < kPaddedRows.
template <bool kTransposed, bool kForward>
void solveShortBlock(const double* T, Index stride, Index lo, Index size, const double* d,
                     double* x) {
  for (Index step = 0; step < size; ++step) {
    const Index i = lo + (kForward ? step : size - 1 - step);
    x[i] *= d[i];
    const Index begin = kForward ? i + 1 : lo;
    const Index end = kForward ? lo + size : i;
    for (Index r = begin; r < end; ++r) {
      x[r] -= entry<kTransposed>(T, stride, r, i) * x[i];
    }
  }
}

using Chunk = Eigen::Matrix<double, kPaddedRows, 1>;
using ConstChunkMap = Eigen::Map<const Chunk>;

// x(a:e) −= T(a:e, lo : lo+size) x(lo : lo+size), e − a a multiple of kPaddedRows: each
// chunk of kPaddedRows rows summed in two chains of multiply-adds.
void subtractColumns(const double* T, Index stride, Index a, Index e, Index lo, Index size,
                     double* x) {
  for (Index p = a; p < e; p += kPaddedRows) {
    Chunk even = ConstChunkMap(x + p);
    Chunk odd = Chunk::Zero();
    Index i = lo;
    for (; i + 1 < lo + size; i += 2) {
      even -= x[i] * ConstChunkMap(T + i * stride + p);
      odd -= x[i + 1] * ConstChunkMap(T + (i + 1) * stride + p);
    }
    if (i < lo + size) {
      even -= x[i] * ConstChunkMap(T + i * stride + p);
    }
    Eigen::Map<Chunk>(x + p) = even + odd;
  }
}

// x(i) −= T(a:e, i)ᵀ x(a:e) for lo ≤ i < lo + size.
void subtractDots(const double* T, Index stride, Index a, Index e, Index lo, Index size,
                  double* x) {
  if (a == e) {
    return;
  }
  const Eigen::Map<const Eigen::VectorXd> solved(x + a, e - a);
  for (Index i = lo; i < lo + size; ++i) {
    x[i] -= Eigen::Map<const Eigen::VectorXd>(T + i * stride + a, e - a).dot(solved);
  }
}

// The blocks start at multiples of kPaddedRows from the side the rest of the triangle lies
// on (the top rows for an upper T, the bottom ones for a lower T), so that the rows outside a
// block that meet it are whole chunks: the first block of a lower T is the short one.
template <bool kLower, bool kTransposed>
void substitute(const double* T, Index stride, Index q, const double* d, double* x) {
  constexpr bool kForward = kLower != kTransposed;
  const Index head = kLower && q % kPaddedRows != 0 ? q % kPaddedRows : kPaddedRows;
  const Index blocks = q <= head ? 1 : 1 + (q - head + kPaddedRows - 1) / kPaddedRows;
  for (Index k = 0; k < blocks; ++k) {
    const Index block = kForward ? k : blocks - 1 - k;
    const Index lo = block == 0 ? 0 : head + (block - 1) * kPaddedRows;
    const Index size = std::min<Index>(block == 0 ? head : kPaddedRows, q - lo);
    // The rows of T outside the block that its columns reach.
    const Index a = kLower ? lo + size : 0;
    const Index e = kLower ? q : lo;
    if constexpr (kTransposed) {
      subtractDots(T, stride, a, e, lo, size, x);
    }
    if (size == kPaddedRows) {
      solveWholeBlock<kTransposed, kForward>(T, stride, lo, d, x);
    } else {
      solveShortBlock<kTransposed, kForward>(T, stride, lo, size, d, x);
    }
    if constexpr (!kTransposed) {
      subtractColumns(T, stride, a, e, lo, size, x);
    }
  }
}

}  // namespace

void solveTriangularVector(const Eigen::Ref<const Eigen::MatrixXd>& T, Triangle triangle,
                           bool transpose,
                           const Eigen::Ref<const Eigen::VectorXd>& inverse_diagonal,
                           Eigen::Ref<Eigen::VectorXd> z) {
  const Index q = T.rows();
  if (q == 0) {
    return;
  }
  const double* t = T.data();
  const Index stride = T.outerStride();
  const double* d = inverse_diagonal.data();
  double* x = z.data();
  if (triangle == Triangle::kLower) {
    transpose ? substitute<true, true>(t, stride, q, d, x)
              : substitute<true, false>(t, stride, q, d, x);
  } else {
    transpose ? substitute<false, true>(t, stride, q, d, x)
              : substitute<false, false>(t, stride, q, d, x);
  }
}

}  // namespace servowalk::qp
