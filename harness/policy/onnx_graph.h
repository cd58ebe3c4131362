// Internal to solobench_policy, not part of its API (users include onnx_model.h): the planned
// form of an ONNX graph, shared by the planner (onnx_planner.cc, onnx_planner_ops.cc: graph ->
// steps), the evaluator (onnx_exec.cc: runs one step) and OnnxModel (onnx_model.cc).
//
// Conventions: every tensor is stored flattened, row-major (ONNX's element order), as doubles,
// either in a runtime slot (OnnxModel::Workspace::slots, one per runtime tensor; slot 0 is the
// observation) or in a constant (initializers and folded results, known at load). Shapes matter
// only while planning (onnx_planner.h): a step carries the element counts and matrix sizes it
// runs on.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

#include "harness/policy/onnx_model.h"

namespace solobench::policy {

namespace onnx_graph {

// Where a step reads an operand: a runtime slot or a constant.
struct Operand {
  int slot = -1;
  int constant = -1;
};

enum class Kind { kMatMul, kBinary, kUnary, kConcat, kGather, kLstm, kGru };
enum class BinaryOp { kAdd, kSub, kMul, kDiv, kMax, kMin };
enum class UnaryOp {
  kRelu,
  kElu,
  kLeakyRelu,
  kTanh,
  kSigmoid,
  kClip,
  kSoftplus,
  kExp,
  kLog,
  kNeg,
  kAbs,
  kSqrt
};
// How the operands of a binary op line up with its output.
enum class Broadcast { kSame, kAScalar, kBScalar, kIndexed };

}  // namespace onnx_graph

struct OnnxModel::Step {
  onnx_graph::Kind kind = onnx_graph::Kind::kUnary;
  std::vector<onnx_graph::Operand> in;
  int out = -1;  // output slot
  int size = 0;  // output elements
  // matmul: Y(m x n) = alpha · op(A)(m x k) · op(B)(k x n)
  int64_t m = 0, k = 0, n = 0;
  bool trans_a = false, trans_b = false;
  double alpha = 1;
  // binary
  onnx_graph::BinaryOp binary = onnx_graph::BinaryOp::kAdd;
  onnx_graph::Broadcast broadcast = onnx_graph::Broadcast::kSame;
  bool a_full = true, b_full = true;  // kSame / scalar cases: operand has the output's size
  std::vector<int> index_a, index_b;  // kIndexed: operand element per output element
  // unary
  onnx_graph::UnaryOp unary = onnx_graph::UnaryOp::kRelu;
  double lo = -INFINITY, hi = INFINITY;  // Clip bounds
  // concat: per output block, per input, `chunk[i]` elements
  int64_t outer = 1;
  std::vector<int64_t> chunk;
  // gather (Slice, Gather, Split, Transpose): out[i] = in[0][index_a[i]]
  // lstm / gru, one direction, batch 1: in = X [seq, 1, k], W, R, then the optional B, initial
  // h and initial c at the positions below (-1: absent, zeros); out = [Y (seq · hidden), Y_h
  // (hidden), Y_c (hidden, lstm only)]. Gate order as the ONNX spec: lstm i, o, f, c; gru z, r, h.
  int64_t hidden = 0;
  int rnn_bias = -1, rnn_h0 = -1, rnn_c0 = -1;
  bool linear_before_reset = false;  // gru
};

namespace onnx_graph {

// Runs one step, writing its `size` elements to `out`; each input is read from `slots` or
// `constants` as its Operand says (the planner folds a step with no slots at all).
void Exec(const OnnxModel::Step& s, const std::vector<Eigen::VectorXd>& slots,
          const std::vector<Eigen::VectorXd>& constants, double* out);

}  // namespace onnx_graph

}  // namespace solobench::policy
