#include "servowalk/qp/row_blocks.hpp"

#include <algorithm>

#include "servowalk/qp/aligned_products.hpp"

namespace servowalk::qp {
namespace {

// What one more matrix-vector product costs beyond its multiply-adds (the call, its set-up
// and a reduction per row), in multiply-adds: an estimate of its order, not a fit (128 and
// 512 gave the same times within noise on the benchmarks, docs/qp.md).
constexpr int kProductOverhead = 512;

NonzeroSpan join(NonzeroSpan a, NonzeroSpan b) {
  return {std::min(a.begin, b.begin), std::max(a.end, b.end)};
}

int cost(int rows, NonzeroSpan span) {
  return rows * (span.end - span.begin) + kProductOverhead;
}

}  // namespace

void RowBlocks::resize(int rows) {
  blocks_.clear();
  blocks_.reserve(rows);
}

void RowBlocks::partition(const std::vector<NonzeroSpan>& spans) {
  blocks_.clear();
  const int rows = static_cast<int>(spans.size());
  for (int i = 0; i < rows;) {
    // The run of rows with the same span as row i.
    int end = i + 1;
    while (end < rows && spans[end].begin == spans[i].begin && spans[end].end == spans[i].end) {
      ++end;
    }
    const Block run{i, end - i, spans[i]};
    if (!blocks_.empty()) {
      Block& last = blocks_.back();
      const NonzeroSpan joined = join(last.span, run.span);
      if (cost(last.rows + run.rows, joined) <=
          cost(last.rows, last.span) + cost(run.rows, run.span)) {
        last.rows += run.rows;
        last.span = joined;
        i = end;
        continue;
      }
    }
    blocks_.push_back(run);
    i = end;
  }
}

void RowBlocks::multiply(const RowMajorMatrix& M, const Eigen::VectorXd& x,
                         Eigen::VectorXd& y) const {
  for (const Block& b : blocks_) {
    multiplyAlignedRows(M, b.first_row, b.span.begin, b.span.end - b.span.begin, &x(b.span.begin),
                        y.segment(b.first_row, b.rows));
  }
}

void RowBlocks::round(const RowMajorMatrix& M, SingleRowMajorMatrix& F) const {
  for (const Block& b : blocks_) {
    const int width = b.span.end - b.span.begin;
    F.block(b.first_row, b.span.begin, b.rows, width) =
        M.block(b.first_row, b.span.begin, b.rows, width).cast<float>();
  }
}

void RowBlocks::multiply(const SingleRowMajorMatrix& F, const Eigen::VectorXf& x,
                         Eigen::VectorXf& y) const {
  for (const Block& b : blocks_) {
    multiplyAlignedRows(F, b.first_row, b.span.begin, b.span.end - b.span.begin, &x(b.span.begin),
                        y.segment(b.first_row, b.rows));
  }
}

}  // namespace servowalk::qp
