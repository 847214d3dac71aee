#include "servowalk/qp/aligned_products.hpp"

#include <algorithm>
#include <array>
#include <type_traits>

#include "servowalk/qp/padding.hpp"
#include "servowalk/qp/simd_packet.hpp"

namespace servowalk::qp {
namespace {

// Lengths up to kMaxPackets packets get a kernel of their own; longer ones a run-time length.
constexpr int kMaxPackets = 20;

// A vector of P packets (P > 0), or of run-time length (P = 0).
template <int P>
using Packed =
    std::conditional_t<P == 0, Eigen::VectorXd, Eigen::Matrix<double, kPaddedRows * P, 1>>;

template <int P>
auto view(const double* data, Eigen::Index h) {
  if constexpr (P == 0) {
    return Eigen::Map<const Packed<P>, Eigen::AlignedMax>(data, h);
  } else {
    return Eigen::Map<const Packed<P>, Eigen::AlignedMax>(data);
  }
}

template <int P>
auto view(double* data, Eigen::Index h) {
  if constexpr (P == 0) {
    return Eigen::Map<Packed<P>, Eigen::AlignedMax>(data, h);
  } else {
    return Eigen::Map<Packed<P>, Eigen::AlignedMax>(data);
  }
}

// A vector read by every column, held in registers when its length is fixed.
template <int P>
auto shared(const double* data, Eigen::Index h) {
  if constexpr (P == 0) {
    return view<P>(data, h);
  } else {
    return Packed<P>(view<P>(data, h));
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

// Vectors up to this many packets (64 entries) have their dots taken kPacketSize at a time:
// each dot accumulated in one packet, and the group's sums reduced together (a transpose and
// kPacketSize − 1 additions) instead of one horizontal reduction per vector, whose chain of
// shuffles costs as much as a few packets' multiply-adds. Faster by 13–55 % from 1 to 8
// packets and the same at 9 and 10, on 64 vectors in a one-off sweep (docs/qp.md, session
// 10); BM_RowDots/118/40 in bench/qp/kernel_bench.cpp is the 5-packet case.
constexpr int kMaxGroupedPackets = 8;

// y[j] = s·a_jᵀx for the vectors a_j = A + j·stride, j < count.
void dots(const double* A, Eigen::Index stride, Eigen::Index count, Eigen::Index h, const double* x,
          double s, double* y) {
  withPackets(h, [&](auto packets) {
    constexpr int P = decltype(packets)::value;
    Eigen::Index j = 0;
    if constexpr (P > 0 && P <= kMaxGroupedPackets && kPacketSize > 1) {
      constexpr int K = P * kPaddedRows / kPacketSize;
      Packets<K> x_packets;
      for (Eigen::Index k = 0; k < K; ++k) {
        x_packets.packet[k] = Eigen::internal::pload<Packet>(x + k * kPacketSize);
      }
      for (; j + kPacketSize <= count; j += kPacketSize) {
        Eigen::internal::pstoreu(
            y + j, Eigen::internal::pmul(Eigen::internal::pset1<Packet>(s),
                                         dotsOfGroup(A + j * stride, stride, x_packets)));
      }
    }
    const auto x_shared = shared<P>(x, h);
    for (; j < count; ++j) {
      y[j] = s * view<P>(A + j * stride, h).dot(x_shared);
    }
  });
}

// Column `column` ← column − v·w, then s·columnᵀx, for w and x of K packets each: the updated
// packets go into the dot as they are stored.
template <int K>
Packet updateThenDot(double* column, double v, const Packets<K>& w, const Packets<K>& x) {
  namespace internal = Eigen::internal;
  const Packet scale = internal::pset1<Packet>(v);
  Packet sum = internal::pset1<Packet>(0.0);
  for (Eigen::Index k = 0; k < K; ++k) {
    const Packet updated = internal::psub(internal::pload<Packet>(column + k * kPacketSize),
                                          internal::pmul(scale, w.packet[k]));
    internal::pstore(column + k * kPacketSize, updated);
    sum = internal::pmadd(updated, x.packet[k], sum);
  }
  return sum;
}

template <int K>
void updateThenDots(const double* w, const double* v, double* first, Eigen::Index stride,
                    Eigen::Index count, const double* x, double s, double* y) {
  namespace internal = Eigen::internal;
  Packets<K> w_packets;
  Packets<K> x_packets;
  for (Eigen::Index k = 0; k < K; ++k) {
    w_packets.packet[k] = internal::pload<Packet>(w + k * kPacketSize);
    x_packets.packet[k] = internal::pload<Packet>(x + k * kPacketSize);
  }
  Eigen::Index j = 0;
  for (; j + kPacketSize <= count; j += kPacketSize) {
    Packets<kPacketSize> sums;
    for (int r = 0; r < kPacketSize; ++r) {
      sums.packet[r] = updateThenDot<K>(first + (j + r) * stride, v[j + r], w_packets, x_packets);
    }
    internal::pstoreu(y + j, internal::pmul(internal::pset1<Packet>(s), sumEachPacket(sums)));
  }
  for (; j < count; ++j) {
    y[j] = s * internal::predux(updateThenDot<K>(first + j * stride, v[j], w_packets, x_packets));
  }
}

// The sum of packets first…first+count−1 of `terms` as a balanced tree (depth log₂ count),
// written out at compile time so that the packets stay in registers.
template <int First, int Count, int K>
Packet treeSum(const Packets<K>& terms) {
  if constexpr (Count == 1) {
    return terms.packet[First];
  } else {
    constexpr int kHalf = Count / 2;
    return Eigen::internal::padd(treeSum<First, kHalf>(terms),
                                 treeSum<First + kHalf, Count - kHalf>(terms));
  }
}

// applyAlignedReflections on V vectors of K packets (v + i·v_stride, i < V) held in registers:
// each vector's dots and updates are those of one vector on its own, and the V chains of a
// reflection's dot, update and next dot are independent, so that the core overlaps them.
template <int K, int V>
void applyReflectionsInRegisters(const double* M, Eigen::Index stride, Eigen::Index count,
                                 const double* tau, bool reverse, double* v,
                                 Eigen::Index v_stride) {
  namespace internal = Eigen::internal;
  std::array<Packets<K>, V> x;
  for (int i = 0; i < V; ++i) {
    for (Eigen::Index k = 0; k < K; ++k) {
      x[i].packet[k] = internal::pload<Packet>(v + i * v_stride + k * kPacketSize);
    }
  }
  for (Eigen::Index r = 0; r < count; ++r) {
    const Eigen::Index j = reverse ? count - 1 - r : r;
    const double* m = M + j * stride;
    Packets<V> s;
    for (int i = 0; i < V; ++i) {
      Packets<K> terms;
      for (Eigen::Index k = 0; k < K; ++k) {
        terms.packet[k] =
            internal::pmul(internal::pload<Packet>(m + k * kPacketSize), x[i].packet[k]);
      }
      s.packet[i] = internal::pset1<Packet>(tau[j] * internal::predux(treeSum<0, K>(terms)));
    }
    for (int i = 0; i < V; ++i) {
      for (Eigen::Index k = 0; k < K; ++k) {
        x[i].packet[k] = internal::psub(
            x[i].packet[k],
            internal::pmul(s.packet[i], internal::pload<Packet>(m + k * kPacketSize)));
      }
    }
  }
  for (int i = 0; i < V; ++i) {
    for (Eigen::Index k = 0; k < K; ++k) {
      internal::pstore(v + i * v_stride + k * kPacketSize, x[i].packet[k]);
    }
  }
}

// mᵀx for x of K packets in registers, summed in three partial sums: a chain of multiply-adds
// a third as long as one sum's, with fewer registers than a tree of K products.
template <int K>
EIGEN_ALWAYS_INLINE double dotInRegisters(const double* m, const Packets<K>& x) {
  namespace internal = Eigen::internal;
  constexpr int kSums = std::min(K, 3);
  Packets<kSums> sums;
  for (Eigen::Index k = 0; k < kSums; ++k) {
    sums.packet[k] = internal::pmul(internal::pload<Packet>(m + k * kPacketSize), x.packet[k]);
  }
  for (Eigen::Index k = kSums; k < K; ++k) {
    sums.packet[k % kSums] = internal::pmadd(internal::pload<Packet>(m + k * kPacketSize),
                                             x.packet[k], sums.packet[k % kSums]);
  }
  return internal::predux(treeSum<0, kSums>(sums));
}

// x ← x − a·m on K packets.
template <int K>
EIGEN_ALWAYS_INLINE void subtractMultiple(double a, const double* m, Packets<K>& x) {
  namespace internal = Eigen::internal;
  const Packet minus_a = internal::pset1<Packet>(-a);
  for (Eigen::Index k = 0; k < K; ++k) {
    x.packet[k] =
        internal::pmadd(minus_a, internal::pload<Packet>(m + k * kPacketSize), x.packet[k]);
  }
}

// applyAlignedReflections on one vector of K packets held in registers, two reflections at a
// time: P_{j+1} P_j v = v − α m_j − β m_{j+1} with α = τ_j m_jᵀv and β = τ_{j+1}(m_{j+1}ᵀv −
// α m_jᵀm_{j+1}) (the compact WY form of a pair, Golub & Van Loan 2013, §5.1.7), the other
// order mirrored; pair_dots[j] = m_jᵀm_{j+1}. The two dots are independent, so that a pair
// waits on one dot's chain: 44 reflections of 72 entries take 0.41–0.46 µs against 0.66 one at
// a time (a probe, docs/qp.md, session 18).
template <int K>
void applyReflectionPairsInRegisters(const double* M, Eigen::Index stride, Eigen::Index count,
                                     const double* tau, const double* pair_dots, bool reverse,
                                     double* v) {
  namespace internal = Eigen::internal;
  Packets<K> x;
  for (Eigen::Index k = 0; k < K; ++k) {
    x.packet[k] = internal::pload<Packet>(v + k * kPacketSize);
  }
  Eigen::Index r = 0;
  for (; r + 2 <= count; r += 2) {
    const Eigen::Index j = reverse ? count - 2 - r : r;
    const double* m = M + j * stride;
    const double* m_next = m + stride;
    const double dot = dotInRegisters<K>(m, x);
    const double dot_next = dotInRegisters<K>(m_next, x);
    double a = 0.0;
    double b = 0.0;
    if (reverse) {
      b = tau[j + 1] * dot_next;
      a = tau[j] * (dot - b * pair_dots[j]);
    } else {
      a = tau[j] * dot;
      b = tau[j + 1] * (dot_next - a * pair_dots[j]);
    }
    subtractMultiple<K>(a, m, x);
    subtractMultiple<K>(b, m_next, x);
  }
  if (r < count) {
    const Eigen::Index j = reverse ? 0 : count - 1;
    const double* m = M + j * stride;
    subtractMultiple<K>(tau[j] * dotInRegisters<K>(m, x), m, x);
  }
  for (Eigen::Index k = 0; k < K; ++k) {
    internal::pstore(v + k * kPacketSize, x.packet[k]);
  }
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

void subtractAlignedOuterProductThenMultiply(const Eigen::Ref<const Eigen::VectorXd>& w,
                                             const Eigen::Ref<const Eigen::VectorXd>& v,
                                             Eigen::MatrixXd& M, Eigen::Index c, Eigen::Index h,
                                             const double* x, double s, double* y) {
  const Eigen::Index count = v.size();
  if (h == 0 || count == 0) {
    std::fill(y, y + count, 0.0);
    return;
  }
  const Eigen::Index stride = M.outerStride();
  withPackets(h, [&](auto packets) {
    constexpr int P = decltype(packets)::value;
    if constexpr (P > 0) {
      constexpr int K = P * kPaddedRows / kPacketSize;
      updateThenDots<K>(w.data(), v.data(), &M(0, c), stride, count, x, s, y);
    } else {
      subtractAlignedOuterProduct(w, v, M, 0, c, h);
      dots(&M(0, c), stride, count, h, x, s, y);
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
  if (x.size() == 0) {
    Eigen::Map<Eigen::VectorXd>(y, h).setZero();
    return;
  }
  const Eigen::Index stride = M.outerStride();
  const double* first = &M(r, c);
  withPackets(h, [&](auto packets) {
    constexpr int P = decltype(packets)::value;
    auto y_view = view<P>(y, h);
    if constexpr (P == 0) {
      y_view.setZero();
      for (Eigen::Index j = 0; j < x.size(); ++j) {
        y_view += x(j) * view<P>(first + j * stride, h);
      }
    } else {
      Packed<P> sum = Packed<P>::Zero();
      for (Eigen::Index j = 0; j < x.size(); ++j) {
        sum += x(j) * view<P>(first + j * stride, h);
      }
      y_view = sum;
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

void multiplyConsecutiveColumns(const Eigen::MatrixXd& M, Eigen::Index c, Eigen::Index count,
                                Eigen::Index h, double* y) {
  if (h == 0) {
    std::fill(y, y + count, 0.0);
    return;
  }
  const Eigen::Index stride = M.outerStride();
  const double* first = &M(0, c);
  withPackets(h, [&](auto packets) {
    constexpr int P = decltype(packets)::value;
    for (Eigen::Index j = 0; j < count; ++j) {
      y[j] = view<P>(first + j * stride, h).dot(view<P>(first + (j + 1) * stride, h));
    }
  });
}

void applyAlignedReflections(const Eigen::MatrixXd& M, Eigen::Index c, Eigen::Index count,
                             Eigen::Index h, const double* tau, bool reverse, double* v,
                             Eigen::Index vectors, Eigen::Index v_stride, const double* pair_dots) {
  if (h == 0 || count == 0) {
    return;
  }
  const Eigen::Index stride = M.outerStride();
  const double* first = &M(0, c);
  withPackets(h, [&](auto packets) {
    constexpr int P = decltype(packets)::value;
    Eigen::Index i = 0;
    if constexpr (P > 0) {
      constexpr int K = P * kPaddedRows / kPacketSize;
      if (vectors == 1 && pair_dots != nullptr) {
        applyReflectionPairsInRegisters<K>(first, stride, count, tau, pair_dots, reverse, v);
        return;
      }
      for (; i + 3 <= vectors; i += 3) {
        applyReflectionsInRegisters<K, 3>(first, stride, count, tau, reverse, v + i * v_stride,
                                          v_stride);
      }
      for (; i + 2 <= vectors; i += 2) {
        applyReflectionsInRegisters<K, 2>(first, stride, count, tau, reverse, v + i * v_stride,
                                          v_stride);
      }
      if (i < vectors) {
        applyReflectionsInRegisters<K, 1>(first, stride, count, tau, reverse, v + i * v_stride,
                                          v_stride);
      }
    } else {
      for (; i < vectors; ++i) {
        auto x = view<P>(v + i * v_stride, h);
        for (Eigen::Index r = 0; r < count; ++r) {
          const Eigen::Index j = reverse ? count - 1 - r : r;
          const auto m = view<P>(first + j * stride, h);
          x -= (tau[j] * m.dot(x)) * m;
        }
      }
    }
  });
}

}  // namespace servowalk::qp
