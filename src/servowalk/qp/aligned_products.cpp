#include "servowalk/qp/aligned_products.hpp"

#include <type_traits>

#include "servowalk/qp/padding.hpp"

namespace servowalk::qp {
namespace {

// Lengths up to kMaxPackets · kPaddedRows get a kernel of their own; longer ones a run-time
// length.
constexpr int kMaxPackets = 20;

// A vector of P · kPaddedRows entries (P > 0), or of run-time length (P = 0).
template <int P, typename Scalar = double>
using Packed = std::conditional_t<P == 0, Eigen::Matrix<Scalar, Eigen::Dynamic, 1>,
                                  Eigen::Matrix<Scalar, kPaddedRows * P, 1>>;

// Double vectors start on a packet boundary; single ones (rows of half the bytes) may not.
template <typename Scalar>
constexpr int kAlignment = std::is_same_v<std::remove_const_t<Scalar>, double>
                               ? static_cast<int>(Eigen::AlignedMax)
                               : static_cast<int>(Eigen::Unaligned);

template <int P, typename Scalar>
auto view(Scalar* data, Eigen::Index h) {
  using Plain = std::remove_const_t<Scalar>;
  using Vector =
      std::conditional_t<std::is_const_v<Scalar>, const Packed<P, Plain>, Packed<P, Plain>>;
  if constexpr (P == 0) {
    return Eigen::Map<Vector, kAlignment<Scalar>>(data, h);
  } else {
    return Eigen::Map<Vector, kAlignment<Scalar>>(data);
  }
}

// A vector read by every column: a copy held in registers when its length is fixed.
template <int P, typename Scalar>
auto shared(const Scalar* data, Eigen::Index h) {
  if constexpr (P == 0) {
    return view<P>(data, h);
  } else {
    return Packed<P, Scalar>(view<P>(data, h));
  }
}

// Calls kernel(std::integral_constant<int, P>) with P = h / kPaddedRows, or P = 0 past
// kMaxPackets.
template <int P = 1, typename Kernel>
void withPackets(Eigen::Index h, Kernel&& kernel) {
  if constexpr (P > kMaxPackets) {
    kernel(std::integral_constant<int, 0>{});
  } else if (h == Eigen::Index{kPaddedRows} * P) {
    kernel(std::integral_constant<int, P>{});
  } else {
    withPackets<P + 1>(h, kernel);
  }
}

// y[j] = s·a_jᵀx for the vectors a_j = A + j·stride, j < count.
template <typename Scalar>
void dots(const Scalar* A, Eigen::Index stride, Eigen::Index count, Eigen::Index h, const Scalar* x,
          Scalar s, Scalar* y) {
  withPackets(h, [&](auto packets) {
    constexpr int P = decltype(packets)::value;
    const auto x_shared = shared<P>(x, h);
    for (Eigen::Index j = 0; j < count; ++j) {
      y[j] = s * view<P>(A + j * stride, h).dot(x_shared);
    }
  });
}

}  // namespace

void subtractAlignedOuterProduct(const Eigen::Ref<const Eigen::VectorXd>& w,
                                 const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::MatrixXd& M,
                                 Eigen::Index r, Eigen::Index c, Eigen::Index h) {
  if (h == 0 || v.size() == 0) {
    return;
  }
  const Eigen::Index stride = M.outerStride();
  double* first = &M(r, c);
  withPackets(h, [&](auto packets) {
    constexpr int P = decltype(packets)::value;
    const auto w_shared = shared<P>(w.data(), h);
    for (Eigen::Index j = 0; j < v.size(); ++j) {
      view<P>(first + j * stride, h) -= v(j) * w_shared;
    }
  });
}

void multiplyAlignedTranspose(const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c,
                              Eigen::Index h, const double* x, double s,
                              Eigen::Ref<Eigen::VectorXd> y) {
  if (h == 0 || y.size() == 0) {
    y.setZero();
    return;
  }
  dots(&M(r, c), M.outerStride(), y.size(), h, x, s, y.data());
}

void multiplyAligned(const Eigen::MatrixXd& M, Eigen::Index r, Eigen::Index c, Eigen::Index h,
                     const Eigen::Ref<const Eigen::VectorXd>& x, double* y) {
  const Eigen::Index stride = M.outerStride();
  const double* first = x.size() > 0 ? &M(r, c) : nullptr;
  withPackets(h, [&](auto packets) {
    constexpr int P = decltype(packets)::value;
    if constexpr (P == 0) {
      auto y_view = view<P>(y, h);
      y_view.setZero();
      for (Eigen::Index j = 0; j < x.size(); ++j) {
        y_view += x(j) * view<P>(first + j * stride, h);
      }
    } else {
      // The sum stays in registers across the columns.
      Packed<P> sum = Packed<P>::Zero();
      for (Eigen::Index j = 0; j < x.size(); ++j) {
        sum += x(j) * view<P>(first + j * stride, h);
      }
      view<P>(y, h) = sum;
    }
  });
}

void multiplyAlignedRows(const RowMajorMatrix& M, Eigen::Index first, Eigen::Index c,
                         Eigen::Index h, const double* x, Eigen::Ref<Eigen::VectorXd> y) {
  if (h == 0 || y.size() == 0) {
    y.setZero();
    return;
  }
  dots(&M(first, c), M.outerStride(), y.size(), h, x, 1.0, y.data());
}

void multiplyAlignedRows(const SingleRowMajorMatrix& F, Eigen::Index first, Eigen::Index c,
                         Eigen::Index h, const float* x, Eigen::Ref<Eigen::VectorXf> y) {
  if (h == 0 || y.size() == 0) {
    y.setZero();
    return;
  }
  dots(&F(first, c), F.outerStride(), y.size(), h, x, 1.0F, y.data());
}

}  // namespace servowalk::qp
