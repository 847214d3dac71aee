#include "servowalk/qp/row_scan.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/simd_packet.hpp"

namespace servowalk::qp {
namespace {

namespace internal = Eigen::internal;

using RowSums = Packets<kPacketSize>;

// A packet with all bits set in its first `lanes` lanes and clear in the others.
Packet laneMask(int lanes) {
  std::array<double, kPacketSize> mask{};
  for (int k = 0; k < lanes; ++k) {
    mask[k] = std::bit_cast<double>(~std::uint64_t{0});
  }
  return internal::ploadu<Packet>(mask.data());
}

// What one pass over C's rows gathers besides the copy: the bits of every 0·v or-ed together
// (those of ±0 while every v is finite, 0·v being NaN for ±∞ and NaN), and those of every |v|
// outside its row's span (zero while every row keeps its span). Held in registers: no chain
// of additions, and no per-row reduction, for either test.
struct Bits {
  Packet not_finite = internal::pset1<Packet>(0.0);
  Packet outside = internal::pset1<Packet>(0.0);
};

// Row `i` of M: copied to `to` (when not null), its packet k (first entry k) checked and
// squared into the returned sum if in `span`, or-ed into bits.outside otherwise. The last
// partial packet is read whole and masked (`tail`) except on the last row, whose next entries
// are not M's.
class RowReader {
 public:
  explicit RowReader(const RowMajorMatrix& M) : M_(M), columns_(static_cast<int>(M.cols())) {
    whole_ = columns_ / kPacketSize * kPacketSize;
    tail_ = laneMask(columns_ - whole_);
  }

  Packet read(Eigen::Index i, double* to, NonzeroSpan span, Bits& bits) const {
    const double* from = M_.data() + i * columns_;
    Packet sum = internal::pset1<Packet>(0.0);
    const auto take = [&](int k, Packet p) {
      if (to != nullptr) {
        internal::pstoreu(to + k, p);
      }
      bits.not_finite =
          internal::por(bits.not_finite, internal::pmul(p, internal::pset1<Packet>(0.0)));
      if (k >= span.begin && k < span.end) {
        sum = internal::pmadd(p, p, sum);
      } else {
        bits.outside = internal::por(bits.outside, internal::pabs(p));
      }
    };
    for (int k = 0; k < whole_; k += kPacketSize) {
      take(k, internal::ploadu<Packet>(from + k));
    }
    if (whole_ < columns_) {
      take(whole_, tailPacket(from, i + 1 == M_.rows()));
    }
    return sum;
  }

 private:
  Packet tailPacket(const double* row, bool last) const {
    if (!last) {
      return internal::pand(internal::ploadu<Packet>(row + whole_), tail_);
    }
    std::array<double, kPacketSize> entries{};
    std::copy(row + whole_, row + columns_, entries.begin());
    return internal::ploadu<Packet>(entries.data());
  }

  const RowMajorMatrix& M_;
  int columns_;
  int whole_ = 0;
  Packet tail_;
};

// Whether every lane of p is ±0 (`bitwise`: +0 only).
bool isZero(const Packet& p, bool bitwise) {
  std::array<double, kPacketSize> lanes{};
  internal::pstoreu(lanes.data(), p);
  return std::all_of(lanes.begin(), lanes.end(), [&](double lane) {
    return bitwise ? std::bit_cast<std::uint64_t>(lane) == 0 : lane == 0.0;
  });
}

// squared_norm[r] = the sum of sums.packet[r]'s lanes, for r < count.
void storeSums(RowSums& sums, Eigen::Index count, double* squared_norm) {
  if (count < kPacketSize) {
    for (Eigen::Index r = 0; r < count; ++r) {
      squared_norm[r] = internal::predux(sums.packet[r]);
    }
    return;
  }
  internal::pstoreu(squared_norm, sumEachPacket(sums));
}

// Every row's span found again and its norm summed again (the second pass, when some row has
// left its span); whether any span differs from the one it replaces.
bool findSpansAgain(const RowMajorMatrix& M, double* squared_norm,
                    std::vector<NonzeroSpan>& spans) {
  bool changed = false;
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    const NonzeroSpan span = alignedNonzeroSpan(M.row(i));
    if (span.begin != spans[i].begin || span.end != spans[i].end) {
      spans[i] = span;
      changed = true;
    }
    squared_norm[i] = M.row(i).squaredNorm();
  }
  return changed;
}

}  // namespace

RowScan scanRows(const RowMajorMatrix& M, RowMajorMatrix* padded,
                 Eigen::Ref<Eigen::VectorXd> squared_norm, std::vector<NonzeroSpan>& spans) {
  const RowReader reader(M);
  Bits bits;
  RowSums sums;
  for (Eigen::Index first = 0; first < M.rows(); first += kPacketSize) {
    const Eigen::Index count = std::min<Eigen::Index>(kPacketSize, M.rows() - first);
    for (Eigen::Index r = 0; r < count; ++r) {
      const Eigen::Index i = first + r;
      double* to = padded != nullptr ? padded->data() + i * padded->cols() : nullptr;
      sums.packet[r] = reader.read(i, to, spans[i], bits);
    }
    storeSums(sums, count, squared_norm.data() + first);
  }
  RowScan scan;
  scan.finite = isZero(bits.not_finite, false);
  if (scan.finite && !isZero(bits.outside, true)) {
    scan.spans_changed = findSpansAgain(M, squared_norm.data(), spans);
  }
  return scan;
}

}  // namespace servowalk::qp
