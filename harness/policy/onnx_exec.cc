// Evaluation of one planned step (see onnx_graph.h): Eigen maps over the slot and constant
// buffers, so that a step reads and writes in place.
#include "harness/policy/onnx_graph.h"

#include <Eigen/Core>
#include <algorithm>
#include <vector>

namespace solobench::policy::onnx_graph {

namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

void Exec(const OnnxModel::Step& s, const std::vector<Eigen::VectorXd>& slots,
          const std::vector<Eigen::VectorXd>& constants, double* out) {
  // `in(i)` gives the data of input i.
  auto in = [&](int i) {
    const Operand& o = s.in[i];
    return o.slot >= 0 ? slots[o.slot].data() : constants[o.constant].data();
  };
  switch (s.kind) {
    case Kind::kMatMul: {
      const double* pa = in(0);
      const double* pb = in(1);
      Eigen::Map<const RowMat> a(pa, s.trans_a ? s.k : s.m, s.trans_a ? s.m : s.k);
      Eigen::Map<const RowMat> b(pb, s.trans_b ? s.n : s.k, s.trans_b ? s.k : s.n);
      Eigen::Map<RowMat> y(out, s.m, s.n);
      if (!s.trans_a && !s.trans_b) y.noalias() = a * b;
      if (!s.trans_a && s.trans_b) y.noalias() = a * b.transpose();
      if (s.trans_a && !s.trans_b) y.noalias() = a.transpose() * b;
      if (s.trans_a && s.trans_b) y.noalias() = a.transpose() * b.transpose();
      if (s.alpha != 1) y *= s.alpha;
      return;
    }
    case Kind::kBinary: {
      const double* pa = in(0);
      const double* pb = in(1);
      Eigen::Map<Eigen::ArrayXd> y(out, s.size);
      if (s.broadcast == Broadcast::kIndexed) {
        for (int i = 0; i < s.size; ++i) {
          const double a = pa[s.index_a[i]], b = pb[s.index_b[i]];
          switch (s.binary) {
            case BinaryOp::kAdd:
              y[i] = a + b;
              break;
            case BinaryOp::kSub:
              y[i] = a - b;
              break;
            case BinaryOp::kMul:
              y[i] = a * b;
              break;
            case BinaryOp::kDiv:
              y[i] = a / b;
              break;
          }
        }
        return;
      }
      Eigen::Map<const Eigen::ArrayXd> a(pa, s.a_full ? s.size : 1);
      Eigen::Map<const Eigen::ArrayXd> b(pb, s.b_full ? s.size : 1);
      if (s.broadcast == Broadcast::kSame) {
        switch (s.binary) {
          case BinaryOp::kAdd:
            y = a + b;
            break;
          case BinaryOp::kSub:
            y = a - b;
            break;
          case BinaryOp::kMul:
            y = a * b;
            break;
          case BinaryOp::kDiv:
            y = a / b;
            break;
        }
      } else if (s.broadcast == Broadcast::kAScalar) {
        switch (s.binary) {
          case BinaryOp::kAdd:
            y = pa[0] + b;
            break;
          case BinaryOp::kSub:
            y = pa[0] - b;
            break;
          case BinaryOp::kMul:
            y = pa[0] * b;
            break;
          case BinaryOp::kDiv:
            y = pa[0] / b;
            break;
        }
      } else {
        switch (s.binary) {
          case BinaryOp::kAdd:
            y = a + pb[0];
            break;
          case BinaryOp::kSub:
            y = a - pb[0];
            break;
          case BinaryOp::kMul:
            y = a * pb[0];
            break;
          case BinaryOp::kDiv:
            y = a / pb[0];
            break;
        }
      }
      return;
    }
    case Kind::kUnary: {
      Eigen::Map<const Eigen::ArrayXd> x(in(0), s.size);
      Eigen::Map<Eigen::ArrayXd> y(out, s.size);
      switch (s.unary) {
        case UnaryOp::kRelu:
          y = x.max(0.0);
          break;
        case UnaryOp::kElu:
          y = (x < 0).select(s.alpha * (x.exp() - 1.0), x);
          break;
        case UnaryOp::kLeakyRelu:
          y = (x < 0).select(s.alpha * x, x);
          break;
        case UnaryOp::kTanh:
          y = x.tanh();
          break;
        case UnaryOp::kSigmoid:
          y = 1.0 / (1.0 + (-x).exp());
          break;
        case UnaryOp::kClip:
          y = x.max(s.lo).min(s.hi);
          break;
      }
      return;
    }
    case Kind::kConcat: {
      double* y = out;
      for (int64_t o = 0; o < s.outer; ++o) {
        for (size_t i = 0; i < s.chunk.size(); ++i) {
          // copy_n: an input of no values has no buffer, and memcpy from null is undefined
          std::copy_n(in(static_cast<int>(i)) + o * s.chunk[i], s.chunk[i], y);
          y += s.chunk[i];
        }
      }
      return;
    }
  }
}

}  // namespace solobench::policy::onnx_graph
