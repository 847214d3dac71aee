#pragma once

#include <Eigen/Core>
#include <vector>

#include "servowalk/qp/aligned_products.hpp"
#include "servowalk/qp/nonzero_span.hpp"
#include "servowalk/qp/problem.hpp"

namespace servowalk::qp {

// The rows of a row-major matrix in consecutive blocks, each with the columns its rows can be
// nonzero in, so that a product with the matrix reads only those. Constraint rows come in
// runs of one kind (friction cones on the forces, limits on the accelerations): a run of rows
// with the same span is one block, and a short run joins its neighbour when reading the
// neighbour's wider span costs less than one more product. Sized once; partition() and
// multiply() do not allocate.
class RowBlocks {
 public:
  void resize(int rows);
  // Blocks for rows whose spans are `spans` (one per row, in order).
  void partition(const std::vector<NonzeroSpan>& spans);
  // y = M x, for M zero outside the spans given to partition(); M's columns and x may extend
  // past the last span's end (up to the padded size). M's column count is a multiple of
  // kPaddedRows, so that its rows start on packet boundaries (aligned_products.hpp).
  void multiply(const RowMajorMatrix& M, const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  // F = M rounded to single precision on every block's span, for M as above and F of M's
  // shape.
  void round(const RowMajorMatrix& M, SingleRowMajorMatrix& F) const;
  // y = F x summed in single precision, for F from round() and x of F's column count.
  void multiply(const SingleRowMajorMatrix& F, const Eigen::VectorXf& x, Eigen::VectorXf& y) const;

 private:
  struct Block {
    int first_row = 0;
    int rows = 0;
    NonzeroSpan span;
  };
  std::vector<Block> blocks_;
};

}  // namespace servowalk::qp
