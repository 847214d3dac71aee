#pragma once

namespace servowalk::qp {

// The factors of the active set store their columns padded with zero rows to a multiple of
// kPaddedRows doubles (the widest SIMD packet, 64 bytes), so that every column starts on a
// packet boundary (Eigen aligns its allocations to its largest packet) and a column operation
// runs on whole packets, with no scalar head or tail.
inline constexpr int kPaddedRows = 8;

// n rounded up to a multiple of kPaddedRows.
[[nodiscard]] constexpr int paddedSize(int n) {
  return (n + kPaddedRows - 1) / kPaddedRows * kPaddedRows;
}

// The multiple of kPaddedRows at or below row i.
[[nodiscard]] constexpr int alignedStart(int i) {
  return i / kPaddedRows * kPaddedRows;
}

}  // namespace servowalk::qp
