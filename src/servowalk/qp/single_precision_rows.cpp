#include "servowalk/qp/single_precision_rows.hpp"

#include <type_traits>

namespace servowalk::qp {
namespace {

namespace internal = Eigen::internal;

// Rows up to this many packets long get a kernel of their own; longer ones Eigen's dot.
constexpr int kMaxPackets = 12;

// y[j] = a_jᵀx for the kSinglePacketSize rows a_j = A + j·stride, x being K packets: each dot
// accumulated in one packet, the group's sums reduced together.
template <int K>
void dotsOfGroup(const float* A, Eigen::Index stride, const SinglePackets<K>& x, float* y) {
  SinglePackets<kSinglePacketSize> sums;
  for (int r = 0; r < kSinglePacketSize; ++r) {
    sums.packet[r] = internal::pmul(internal::pload<SinglePacket>(A + r * stride), x.packet[0]);
  }
  for (Eigen::Index k = 1; k < K; ++k) {
    for (int r = 0; r < kSinglePacketSize; ++r) {
      sums.packet[r] =
          internal::pmadd(internal::pload<SinglePacket>(A + r * stride + k * kSinglePacketSize),
                          x.packet[k], sums.packet[r]);
    }
  }
  internal::pstoreu(y, sumEachPacket(sums));
}

template <int K>
void dotsOfRows(const float* A, Eigen::Index stride, Eigen::Index rows, const float* x, float* y) {
  SinglePackets<K> x_packets;
  for (Eigen::Index k = 0; k < K; ++k) {
    x_packets.packet[k] = internal::pload<SinglePacket>(x + k * kSinglePacketSize);
  }
  Eigen::Index j = 0;
  for (; j + kSinglePacketSize <= rows; j += kSinglePacketSize) {
    dotsOfGroup<K>(A + j * stride, stride, x_packets, y + j);
  }
  for (; j < rows; ++j) {
    SinglePacket sum =
        internal::pmul(internal::pload<SinglePacket>(A + j * stride), x_packets.packet[0]);
    for (Eigen::Index k = 1; k < K; ++k) {
      sum = internal::pmadd(internal::pload<SinglePacket>(A + j * stride + k * kSinglePacketSize),
                            x_packets.packet[k], sum);
    }
    y[j] = internal::predux(sum);
  }
}

// y[j] = a_jᵀx for the `rows` rows a_j = A + j·stride of h entries, h a multiple of the packet
// size: one row at a time, for rows too long for a kernel of their own.
void dotsOfLongRows(const float* A, Eigen::Index stride, Eigen::Index rows, Eigen::Index h,
                    const float* x, float* y) {
  for (Eigen::Index j = 0; j < rows; ++j) {
    SinglePacket sum = internal::pset1<SinglePacket>(0.0F);
    for (Eigen::Index k = 0; k < h; k += kSinglePacketSize) {
      sum = internal::pmadd(internal::pload<SinglePacket>(A + j * stride + k),
                            internal::pload<SinglePacket>(x + k), sum);
    }
    y[j] = internal::predux(sum);
  }
}

// Calls dotsOfRows<K> for K = h / kSinglePacketSize up to kMaxPackets, else dotsOfLongRows.
template <int K = 1>
void dispatch(const float* A, Eigen::Index stride, Eigen::Index rows, Eigen::Index h,
              const float* x, float* y) {
  if constexpr (K > kMaxPackets) {
    dotsOfLongRows(A, stride, rows, h, x, y);
  } else if (h == Eigen::Index{kSinglePacketSize} * K) {
    dotsOfRows<K>(A, stride, rows, x, y);
  } else {
    dispatch<K + 1>(A, stride, rows, h, x, y);
  }
}

}  // namespace

void roundRows(const RowMajorMatrix& M, Eigen::Index first, Eigen::Index rows, NonzeroSpan span,
               SingleRowMajorMatrix& F) {
  const NonzeroSpan s = singleSpan(span);
  const Eigen::Index end = std::min<Eigen::Index>(s.end, M.cols());
  if (end <= s.begin) {
    return;
  }
  // A plain loop, which the compiler vectorises: Eigen 3.4 has no packet conversion from double
  // to float on AVX, and its cast went entry by entry (3 times as long on the controller's C).
  for (Eigen::Index i = first; i < first + rows; ++i) {
    const double* from = &M(i, 0);
    float* to = &F(i, 0);
    for (Eigen::Index j = s.begin; j < end; ++j) {
      to[j] = static_cast<float>(from[j]);
    }
  }
}

void multiplySingleRows(const SingleRowMajorMatrix& F, Eigen::Index first, Eigen::Index rows,
                        NonzeroSpan span, const float* x, float* y) {
  const NonzeroSpan s = singleSpan(span);
  if (s.end == s.begin) {
    std::fill(y, y + rows, 0.0F);
    return;
  }
  dispatch(&F(first, s.begin), F.outerStride(), rows, s.end - s.begin, x + s.begin, y);
}

}  // namespace servowalk::qp
