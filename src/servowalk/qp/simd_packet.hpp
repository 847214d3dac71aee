#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// Eigen's widest packet of doubles, through its internal packet interface (the one its own
// kernels use), and blocks of such packets: the qp layer's register kernels are written on
// them (aligned_products.cpp, row_scan.cpp, triangular_solve.cpp, single_precision_rows.cpp).
// kSinglePacketSize divides kPaddedRows (the packets have at most Packet's lanes), so that the
// rows' spans (padding.hpp) come in whole packets of either.
using Packet = Eigen::internal::packet_traits<double>::type;
inline constexpr int kPacketSize = Eigen::internal::packet_traits<double>::size;
// A packet of floats with Packet's lanes where there is one (half its bytes: 8 floats with
// AVX-512), so that the single-precision kernels reduce as many sums at once as the double ones.
using SinglePacket = Eigen::internal::find_best_packet<float, kPacketSize>::type;
inline constexpr int kSinglePacketSize = Eigen::internal::unpacket_traits<SinglePacket>::size;
// GCC warns that the SIMD type's may_alias attribute does not carry into a template argument;
// the blocks only hold values loaded and stored through Eigen's intrinsics, and Eigen's own
// headers silence the same warning.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"
template <int K>
using Packets = Eigen::internal::PacketBlock<Packet, K>;
template <int K>
using SinglePackets = Eigen::internal::PacketBlock<SinglePacket, K>;
#pragma GCC diagnostic pop

// The packet whose lane r is the sum of sums.packet[r]'s lanes, for one sum per lane: a
// transpose and size − 1 additions, in place of a horizontal reduction each (whose chain of
// shuffles costs as much as a few packets' multiply-adds). Leaves `sums` transposed.
template <typename P>
P sumEachPacket(Eigen::internal::PacketBlock<P, Eigen::internal::unpacket_traits<P>::size>& sums) {
  Eigen::internal::ptranspose(sums);
  P total = sums.packet[0];
  for (int r = 1; r < Eigen::internal::unpacket_traits<P>::size; ++r) {
    total = Eigen::internal::padd(total, sums.packet[r]);
  }
  return total;
}

// The packet whose lane r is a_rᵀx for the rows a_r = A + r·stride (one per lane), x being K
// packets: each dot accumulated in one packet, the group's sums reduced together
// (sumEachPacket). A and x start on packet boundaries, as do the rows.
template <typename P, int K>
P dotsOfGroup(const typename Eigen::internal::unpacket_traits<P>::type* A, Eigen::Index stride,
              const Eigen::internal::PacketBlock<P, K>& x) {
  namespace internal = Eigen::internal;
  constexpr int kLanes = internal::unpacket_traits<P>::size;
  internal::PacketBlock<P, kLanes> sums;
  for (int r = 0; r < kLanes; ++r) {
    sums.packet[r] = internal::pmul(internal::pload<P>(A + r * stride), x.packet[0]);
  }
  for (Eigen::Index k = 1; k < K; ++k) {
    for (int r = 0; r < kLanes; ++r) {
      sums.packet[r] = internal::pmadd(internal::pload<P>(A + r * stride + k * kLanes), x.packet[k],
                                       sums.packet[r]);
    }
  }
  return sumEachPacket(sums);
}

}  // namespace servowalk::qp
