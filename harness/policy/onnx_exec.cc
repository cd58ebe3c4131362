// Evaluation of one planned step (see onnx_graph.h): Eigen maps over the slot and constant
// buffers, so that a step reads and writes in place.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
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
    case BinaryOp::kMax:
      return Broadcasting(s, pa, pb, out, [](double a, double b) { return std::max(a, b); });
    case BinaryOp::kMin:
      return Broadcasting(s, pa, pb, out, [](double a, double b) { return std::min(a, b); });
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
    case UnaryOp::kSoftplus:
      // log(1 + e^x) without overflow: max(x, 0) + log1p(e^-|x|)
      y = x.max(0.0) + (-x.abs()).exp().log1p();
      return;
    case UnaryOp::kExp:
      y = x.exp();
      return;
    case UnaryOp::kLog:
      y = x.log();
      return;
    case UnaryOp::kNeg:
      y = -x;
      return;
    case UnaryOp::kAbs:
      y = x.abs();
      return;
    case UnaryOp::kSqrt:
      y = x.sqrt();
      return;
  }
}

double Sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// One direction of an ONNX LSTM or GRU over the sequence, batch 1, default activations (the
// planner refuses others). W is [1, G·h, k], R [1, G·h, h], B [1, 2·G·h] (Wb then Rb), row-major.
void Recurrent(const Step& s, const std::function<const double*(int)>& in, double* out) {
  const int64_t h = s.hidden, k = s.k, seq = s.m;
  const bool lstm = s.kind == Kind::kLstm;
  const int64_t gates = lstm ? 4 : 3;
  Eigen::Map<const RowMat> W(in(1), gates * h, k), R(in(2), gates * h, h);
  Eigen::VectorXd wb = Eigen::VectorXd::Zero(gates * h), rb = Eigen::VectorXd::Zero(gates * h);
  if (s.rnn_bias >= 0) {
    wb = Eigen::Map<const Eigen::VectorXd>(in(s.rnn_bias), gates * h);
    rb = Eigen::Map<const Eigen::VectorXd>(in(s.rnn_bias) + gates * h, gates * h);
  }
  Eigen::VectorXd H = Eigen::VectorXd::Zero(h), C = Eigen::VectorXd::Zero(h);
  if (s.rnn_h0 >= 0) H = Eigen::Map<const Eigen::VectorXd>(in(s.rnn_h0), h);
  if (s.rnn_c0 >= 0) C = Eigen::Map<const Eigen::VectorXd>(in(s.rnn_c0), h);
  for (int64_t t = 0; t < seq; ++t) {
    Eigen::Map<const Eigen::VectorXd> x(in(0) + t * k, k);
    const Eigen::VectorXd xw = W * x + wb;
    if (lstm) {
      const Eigen::VectorXd g = xw + R * H + rb;  // i, o, f, c
      Eigen::VectorXd next_c(h);
      for (int64_t j = 0; j < h; ++j) {
        const double i = Sigmoid(g[j]), o = Sigmoid(g[h + j]), f = Sigmoid(g[2 * h + j]);
        next_c[j] = f * C[j] + i * std::tanh(g[3 * h + j]);
        H[j] = o * std::tanh(next_c[j]);
      }
      C = next_c;
    } else {
      const Eigen::VectorXd hr = R * H;  // z, r, h rows times H_{t-1}
      Eigen::VectorXd z(h), r(h);
      for (int64_t j = 0; j < h; ++j) {
        z[j] = Sigmoid(xw[j] + hr[j] + rb[j]);
        r[j] = Sigmoid(xw[h + j] + hr[h + j] + rb[h + j]);
      }
      Eigen::VectorXd cand(h);
      if (s.linear_before_reset) {  // r ⊙ (H Rhᵀ + Rbh), what torch exports
        cand = (xw.segment(2 * h, h).array() +
                r.array() * (hr.segment(2 * h, h) + rb.segment(2 * h, h)).array())
                   .tanh();
      } else {  // (r ⊙ H) Rhᵀ + Rbh: the spec's default
        cand = (xw.segment(2 * h, h) + R.middleRows(2 * h, h) * r.cwiseProduct(H) +
                rb.segment(2 * h, h))
                   .array()
                   .tanh();
      }
      H = (1.0 - z.array()) * cand.array() + z.array() * H.array();
    }
    std::copy_n(H.data(), h, out + t * h);
  }
  std::copy_n(H.data(), h, out + seq * h);
  if (lstm) std::copy_n(C.data(), h, out + seq * h + h);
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
    case Kind::kGather:
      for (int i = 0; i < s.size; ++i) out[i] = in(0)[s.index_a[i]];
      return;
    case Kind::kLstm:
    case Kind::kGru:
      return Recurrent(s, in, out);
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
