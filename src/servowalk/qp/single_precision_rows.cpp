#include "servowalk/qp/single_precision_rows.hpp"

#include <algorithm>

namespace servowalk::qp {
namespace {

namespace internal = Eigen::internal;

// Rows up to this many packets long get a kernel with x in registers; longer ones a run-time
// length.
constexpr int kMaxPackets = 12;

// y[j] = a_jᵀx for the `rows` rows a_j = A + j·stride of h entries, h a multiple of the packet
// size: one row at a time, for rows too long for a kernel of their own.
void dotsOfRowsInTurn(const float* A, Eigen::Index stride, Eigen::Index rows, Eigen::Index h,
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

// The rows in groups of kSinglePacketSize (dotsOfGroup), then one at a time, x being K packets
// held in registers.
template <int K>
void dotsOfRows(const float* A, Eigen::Index stride, Eigen::Index rows, const float* x, float* y) {
  SinglePackets<K> x_packets;
  for (Eigen::Index k = 0; k < K; ++k) {
    x_packets.packet[k] = internal::pload<SinglePacket>(x + k * kSinglePacketSize);
  }
  Eigen::Index j = 0;
  for (; j + kSinglePacketSize <= rows; j += kSinglePacketSize) {
    internal::pstoreu(y + j, dotsOfGroup(A + j * stride, stride, x_packets));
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

// Calls dotsOfRows<K> for K = h / kSinglePacketSize up to kMaxPackets, else dotsOfRowsInTurn.
template <int K = 1>
void dispatch(const float* A, Eigen::Index stride, Eigen::Index rows, Eigen::Index h,
              const float* x, float* y) {
  if constexpr (K > kMaxPackets) {
    dotsOfRowsInTurn(A, stride, rows, h, x, y);
  } else if (h == Eigen::Index{kSinglePacketSize} * K) {
    dotsOfRows<K>(A, stride, rows, x, y);
  } else {
    dispatch<K + 1>(A, stride, rows, h, x, y);
  }
}

}  // namespace

void roundRows(const RowMajorMatrix& M, Eigen::Index first, Eigen::Index rows, NonzeroSpan span,
               SingleRowMajorMatrix& F) {
  const Eigen::Index width = span.end - span.begin;
  F.block(first, span.begin, rows, width) = M.block(first, span.begin, rows, width).cast<float>();
}

void multiplySingleRows(const SingleRowMajorMatrix& F, Eigen::Index first, Eigen::Index rows,
                        NonzeroSpan span, const float* x, float* y) {
  if (span.end == span.begin) {
    std::fill(y, y + rows, 0.0F);
    return;
  }
  dispatch(&F(first, span.begin), F.outerStride(), rows, span.end - span.begin, x + span.begin, y);
}

}  // namespace servowalk::qp
