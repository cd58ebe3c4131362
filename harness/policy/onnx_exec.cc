// Evaluation of one planned step (see onnx_graph.h): Eigen maps over the slot and constant
// buffers, so that a step reads and writes in place.
#include <Eigen/Core>
#include <algorithm>
#include <functional>
#include <vector>

#include "harness/policy/onnx_graph.h"

namespace solobench::policy::onnx_graph {

namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Step = OnnxModel::Step;

void MatMul(const Step& s, const double* pa, const double* pb, double* out) {
  Eigen::Map<const RowMat> a(pa, s.trans_a ? s.k : s.m, s.trans_a ? s.m : s.k);
  Eigen::Map<const RowMat> b(pb, s.trans_b ? s.n : s.k, s.trans_b ? s.k : s.n);
  Eigen::Map<RowMat> y(out, s.m, s.n);
  if (!s.trans_a && !s.trans_b) y.noalias() = a * b;
  if (!s.trans_a && s.trans_b) y.noalias() = a * b.transpose();
  if (s.trans_a && !s.trans_b) y.noalias() = a.transpose() * b;
  if (s.trans_a && s.trans_b) y.noalias() = a.transpose() * b.transpose();
  if (s.alpha != 1) y *= s.alpha;
}

// y = op(a, b) element by element, a and b broadcast as the planner decided.
template <class Op>
void Broadcasting(const Step& s, const double* pa, const double* pb, double* out, Op op) {
  Eigen::Map<Eigen::ArrayXd> y(out, s.size);
  switch (s.broadcast) {
    case Broadcast::kIndexed:
      for (int i = 0; i < s.size; ++i) y[i] = op(pa[s.index_a[i]], pb[s.index_b[i]]);
      return;
    case Broadcast::kSame:
      y = Eigen::Map<const Eigen::ArrayXd>(pa, s.size)
              .binaryExpr(Eigen::Map<const Eigen::ArrayXd>(pb, s.size), op);
      return;
    case Broadcast::kAScalar:
      y = Eigen::Map<const Eigen::ArrayXd>(pb, s.size).unaryExpr([&](double b) {
        return op(pa[0], b);
      });
      return;
    case Broadcast::kBScalar:
      y = Eigen::Map<const Eigen::ArrayXd>(pa, s.size).unaryExpr([&](double a) {
        return op(a, pb[0]);
      });
      return;
  }
}

void Binary(const Step& s, const double* pa, const double* pb, double* out) {
  switch (s.binary) {
    case BinaryOp::kAdd:
      return Broadcasting(s, pa, pb, out, std::plus<double>());
    case BinaryOp::kSub:
      return Broadcasting(s, pa, pb, out, std::minus<double>());
    case BinaryOp::kMul:
      return Broadcasting(s, pa, pb, out, std::multiplies<double>());
    case BinaryOp::kDiv:
      return Broadcasting(s, pa, pb, out, std::divides<double>());
  }
}

void Unary(const Step& s, const double* px, double* out) {
  Eigen::Map<const Eigen::ArrayXd> x(px, s.size);
  Eigen::Map<Eigen::ArrayXd> y(out, s.size);
  switch (s.unary) {
    case UnaryOp::kRelu:
      y = x.max(0.0);
      return;
    case UnaryOp::kElu:
      y = (x < 0).select(s.alpha * (x.exp() - 1.0), x);
      return;
    case UnaryOp::kLeakyRelu:
      y = (x < 0).select(s.alpha * x, x);
      return;
    case UnaryOp::kTanh:
      y = x.tanh();
      return;
    case UnaryOp::kSigmoid:
      y = 1.0 / (1.0 + (-x).exp());
      return;
    case UnaryOp::kClip:
      y = x.max(s.lo).min(s.hi);
      return;
  }
}

}  // namespace

void Exec(const Step& s, const std::vector<Eigen::VectorXd>& slots,
          const std::vector<Eigen::VectorXd>& constants, double* out) {
  // `in(i)` gives the data of input i.
  auto in = [&](int i) {
    const Operand& o = s.in[i];
    return o.slot >= 0 ? slots[o.slot].data() : constants[o.constant].data();
  };
  switch (s.kind) {
    case Kind::kMatMul:
      return MatMul(s, in(0), in(1), out);
    case Kind::kBinary:
      return Binary(s, in(0), in(1), out);
    case Kind::kUnary:
      return Unary(s, in(0), out);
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
