#pragma once

#include <Eigen/Core>

namespace servowalk::qp {

// Eigen's widest packet of doubles, through its internal packet interface (the one its own
// kernels use), and blocks of such packets: the qp layer's register kernels are written on
// them (aligned_products.cpp, row_scan.cpp, triangular_solve.cpp).
using Packet = Eigen::internal::packet_traits<double>::type;
inline constexpr int kPacketSize = Eigen::internal::packet_traits<double>::size;
// GCC warns that the SIMD type's may_alias attribute does not carry into a template argument;
// the blocks only hold values loaded and stored through Eigen's intrinsics, and Eigen's own
// headers silence the same warning.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wignored-attributes"
template <int K>
using Packets = Eigen::internal::PacketBlock<Packet, K>;
#pragma GCC diagnostic pop

// The packet whose lane r is the sum of sums.packet[r]'s lanes: a transpose and
// kPacketSize − 1 additions for kPacketSize sums, in place of a horizontal reduction each
// (whose chain of shuffles costs as much as a few packets' multiply-adds). Leaves `sums`
// transposed.
inline Packet sumEachPacket(Packets<kPacketSize>& sums) {
  Eigen::internal::ptranspose(sums);
  Packet total = sums.packet[0];
  for (int r = 1; r < kPacketSize; ++r) {
    total = Eigen::internal::padd(total, sums.packet[r]);
  }
  return total;
}

}  // namespace servowalk::qp
