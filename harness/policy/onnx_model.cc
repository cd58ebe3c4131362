#include "harness/policy/onnx_model.h"

#include <onnx/onnx_pb.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace solobench::policy {

namespace {

using Shape = std::vector<int64_t>;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

const char* const kSupportedOps =
    "Gemm, MatMul, Add, Sub, Mul, Div, Relu, Elu, LeakyRelu, Tanh, Sigmoid, Clip, Identity, "
    "Constant, Flatten, Reshape, Concat, Unsqueeze, Squeeze";

int64_t NumElements(const Shape& s) {
  int64_t n = 1;
  for (int64_t d : s) n *= d;
  return n;
}

std::string ShapeText(const Shape& s) {
  std::string out = "[";
  for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + "]";
}

// Where a step reads an operand: a runtime slot or a constant.
struct Operand {
  int slot = -1;
  int constant = -1;
};

enum class Kind { kMatMul, kBinary, kUnary, kConcat };
enum class BinaryOp { kAdd, kSub, kMul, kDiv };
enum class UnaryOp { kRelu, kElu, kLeakyRelu, kTanh, kSigmoid, kClip };
// How the operands of a binary op line up with its output.
enum class Broadcast { kSame, kAScalar, kBScalar, kIndexed };

}  // namespace

struct OnnxModel::Step {
  Kind kind = Kind::kUnary;
  std::vector<Operand> in;
  int out = -1;  // output slot
  int size = 0;  // output elements
  // matmul: Y(m x n) = alpha · op(A)(m x k) · op(B)(k x n)
  int64_t m = 0, k = 0, n = 0;
  bool trans_a = false, trans_b = false;
  double alpha = 1;
  // binary
  BinaryOp binary = BinaryOp::kAdd;
  Broadcast broadcast = Broadcast::kSame;
  bool a_full = true, b_full = true;  // kSame / scalar cases: operand has the output's size
  std::vector<int> index_a, index_b;  // kIndexed: operand element per output element
  // unary
  UnaryOp unary = UnaryOp::kRelu;
  double lo = -INFINITY, hi = INFINITY;  // Clip bounds
  // concat: per output block, per input, `chunk[i]` elements
  int64_t outer = 1;
  std::vector<int64_t> chunk;
};

namespace {

// Runs one step; `in(i)` gives the data of input i.
template <class Resolve>
void Exec(const OnnxModel::Step& s, Resolve&& in, double* out) {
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
          std::memcpy(y, in(static_cast<int>(i)) + o * s.chunk[i], s.chunk[i] * sizeof(double));
          y += s.chunk[i];
        }
      }
      return;
    }
  }
}

// A tensor while planning: its shape and where its data lives.
struct Value {
  Shape shape;
  int slot = -1;      // runtime
  int constant = -1;  // known at load
  bool is_constant() const { return constant >= 0; }
};

}  // namespace

// Turns the graph into steps; one per Load.
class OnnxPlanner {
 public:
  OnnxPlanner(OnnxModel& m, std::string file) : m_(m), file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(file_ + ": " + what);
  }

  void Plan(const onnx::ModelProto& model, int input_width) {
    for (const auto& op : model.opset_import()) {
      if (op.domain().empty() || op.domain() == "ai.onnx") m_.opset_ = op.version();
    }
    if (m_.opset_ == 0) Fail("no opset_import for the default ONNX domain");
    m_.producer_ = model.producer_name() +
                   (model.producer_version().empty() ? "" : " " + model.producer_version());
    if (!model.has_graph() || model.graph().node_size() == 0) Fail("the model has no graph nodes");
    const onnx::GraphProto& g = model.graph();
    for (const auto& t : g.initializer()) {
      Value v;
      v.shape.assign(t.dims().begin(), t.dims().end());
      v.constant = AddConstant(ReadTensor(t, "initializer '" + t.name() + "'"));
      values_[t.name()] = v;
    }
    Input(g, input_width);
    for (int i = 0; i < g.node_size(); ++i) Node(g.node(i), i);
    if (g.output_size() != 1)
      Fail("expected one graph output (\"actions\"), got " + std::to_string(g.output_size()));
    m_.output_name_ = g.output(0).name();
    const Value& out = Get(m_.output_name_, "graph output");
    m_.output_shape_ = out.shape;
    m_.output_width_ = static_cast<int>(NumElements(out.shape));
    m_.output_slot_ = out.slot;
    m_.output_constant_ = out.constant;
  }

 private:
  int AddConstant(Eigen::VectorXd data) {
    m_.constants_.push_back(std::move(data));
    return static_cast<int>(m_.constants_.size()) - 1;
  }

  int AddSlot(int64_t size) {
    m_.slot_sizes_.push_back(static_cast<int>(size));
    return static_cast<int>(m_.slot_sizes_.size()) - 1;
  }

  Eigen::VectorXd ReadTensor(const onnx::TensorProto& t, const std::string& what) const {
    if (t.data_location() == onnx::TensorProto::EXTERNAL)
      Fail(what + ": external tensor data is not supported");
    int64_t n = 1;
    for (int64_t d : t.dims()) {
      if (d < 0) Fail(what + ": negative dimension");
      n *= d;
    }
    Eigen::VectorXd out(n);
    const std::string& raw = t.raw_data();
    auto from_raw = [&](auto sample) {
      using T = decltype(sample);
      if (raw.size() != static_cast<size_t>(n) * sizeof(T))
        Fail(what + ": raw_data holds " + std::to_string(raw.size()) + " bytes, its dims " +
             "need " + std::to_string(n * sizeof(T)));
      for (int64_t i = 0; i < n; ++i) {
        T x;
        std::memcpy(&x, raw.data() + i * sizeof(T), sizeof(T));
        out[i] = static_cast<double>(x);
      }
    };
    auto from_field = [&](const auto& field) {
      if (field.size() != n)
        Fail(what + ": holds " + std::to_string(field.size()) + " values, its dims need " +
             std::to_string(n));
      for (int64_t i = 0; i < n; ++i) out[i] = static_cast<double>(field.Get(i));
    };
    const bool has_raw = t.has_raw_data();
    switch (t.data_type()) {
      case onnx::TensorProto::FLOAT:
        has_raw ? from_raw(float{}) : from_field(t.float_data());
        break;
      case onnx::TensorProto::DOUBLE:
        has_raw ? from_raw(double{}) : from_field(t.double_data());
        break;
      case onnx::TensorProto::INT64:
        has_raw ? from_raw(int64_t{}) : from_field(t.int64_data());
        break;
      case onnx::TensorProto::INT32:
        has_raw ? from_raw(int32_t{}) : from_field(t.int32_data());
        break;
      default:
        Fail(what + ": data type " + std::to_string(t.data_type()) +
             " is not supported (FLOAT, DOUBLE, INT32, INT64)");
    }
    return out;
  }

  void Input(const onnx::GraphProto& g, int input_width) {
    std::vector<const onnx::ValueInfoProto*> inputs;
    for (const auto& in : g.input()) {
      if (!values_.count(in.name())) inputs.push_back(&in);
    }
    if (inputs.size() != 1)
      Fail("expected one graph input (\"obs\") besides the initializers, got " +
           std::to_string(inputs.size()));
    const onnx::ValueInfoProto& in = *inputs[0];
    m_.input_name_ = in.name();
    const auto& type = in.type().tensor_type();
    if (type.elem_type() != onnx::TensorProto::FLOAT &&
        type.elem_type() != onnx::TensorProto::DOUBLE && type.elem_type() != 0)
      Fail("input '" + in.name() + "': expected element type float or double, got type " +
           std::to_string(type.elem_type()));
    Shape shape;
    for (const auto& d : type.shape().dim())
      shape.push_back(d.has_dim_value() ? d.dim_value() : -1);
    if (!type.has_shape()) shape = {-1, -1};
    if (shape.empty() || shape.size() > 2 || (shape.size() == 2 && shape[0] > 1) || shape[0] == 0)
      Fail("input '" + in.name() + "': expected shape [n] or [1, n] (or a symbolic batch), got " +
           ShapeText(shape));
    if (shape.size() == 2) shape[0] = 1;
    int64_t& width = shape.back();
    if (width < 0) {
      if (input_width <= 0) Fail("input '" + in.name() + "': width is symbolic and not given");
      width = input_width;
    } else if (input_width > 0 && width != input_width) {
      Fail("input '" + in.name() + "' has width " + std::to_string(width) +
           ", the observation has " + std::to_string(input_width));
    }
    m_.input_width_ = static_cast<int>(width);
    Value v;
    v.shape = shape;
    v.slot = AddSlot(width);
    values_[in.name()] = v;
  }

  const Value& Get(const std::string& name, const std::string& who) const {
    const auto it = values_.find(name);
    if (it == values_.end())
      Fail(who + ": tensor '" + name + "' is not a graph input, initializer or earlier output");
    return it->second;
  }

  // ----- one node -----

  struct NodeContext {
    const onnx::NodeProto& node;
    std::string who;               // "node 'fc1' (Gemm)"
    std::vector<const Value*> in;  // nullptr for an omitted optional input
  };

  const onnx::AttributeProto* Attr(const NodeContext& c, const std::string& name) const {
    for (const auto& a : c.node.attribute()) {
      if (a.name() == name) return &a;
    }
    return nullptr;
  }
  double FloatAttr(const NodeContext& c, const std::string& name, double fallback) const {
    const auto* a = Attr(c, name);
    return a ? a->f() : fallback;
  }
  int64_t IntAttr(const NodeContext& c, const std::string& name, int64_t fallback) const {
    const auto* a = Attr(c, name);
    return a ? a->i() : fallback;
  }

  const Value& In(const NodeContext& c, size_t i) const {
    if (i >= c.in.size() || !c.in[i])
      Fail(c.who + ": expected input " + std::to_string(i) + ", it is missing");
    return *c.in[i];
  }

  // A constant input's values (axes, shape, bounds).
  const Eigen::VectorXd& ConstIn(const NodeContext& c, size_t i, const std::string& what) const {
    const Value& v = In(c, i);
    if (!v.is_constant()) Fail(c.who + ": " + what + " must be a constant, got a runtime tensor");
    return m_.constants_[v.constant];
  }

  std::vector<int64_t> Axes(const NodeContext& c, int64_t rank, bool from_input) const {
    std::vector<int64_t> axes;
    if (from_input) {
      if (c.in.size() > 1 && c.in[1]) {
        for (double a : ConstIn(c, 1, "axes")) axes.push_back(static_cast<int64_t>(a));
      }
    } else if (const auto* a = Attr(c, "axes")) {
      axes.assign(a->ints().begin(), a->ints().end());
    }
    for (int64_t& a : axes) {
      if (a < -rank || a >= rank)
        Fail(c.who + ": axis " + std::to_string(a) + " out of range for rank " +
             std::to_string(rank));
      if (a < 0) a += rank;
    }
    return axes;
  }

  // Binds `name` to a value with `shape` produced by `step` (folded when all inputs are constant).
  void Emit(const NodeContext& c, OnnxModel::Step step, const Shape& shape,
            const std::string& detail) {
    step.size = static_cast<int>(NumElements(shape));
    bool all_constant = true;
    for (const Value* v : c.in) {
      if (v) {
        step.in.push_back({v->slot, v->constant});
        all_constant = all_constant && v->is_constant();
      }
    }
    Value out;
    out.shape = shape;
    if (all_constant) {
      Eigen::VectorXd data(step.size);
      Exec(
          step, [&](int i) { return m_.constants_[step.in[i].constant].data(); }, data.data());
      out.constant = AddConstant(std::move(data));
    } else {
      out.slot = step.out = AddSlot(step.size);
      m_.steps_.push_back(std::move(step));
    }
    Bind(c, out, detail, all_constant);
  }

  // Binds the node's output to `v` without computing anything (reshapes, Identity, Constant).
  void Bind(const NodeContext& c, const Value& v, const std::string& detail, bool folded) {
    if (c.node.output_size() < 1) Fail(c.who + ": has no output");
    values_[c.node.output(0)] = v;
    m_.layers_.push_back(
        {c.node.name().empty() ? c.who.substr(5, c.who.find(' ', 5) - 5) : c.node.name(),
         c.node.op_type(), detail, v.shape, folded});
  }

  void Alias(const NodeContext& c, const Value& from, const Shape& shape) {
    if (NumElements(shape) != NumElements(from.shape))
      Fail(c.who + ": cannot reshape " + ShapeText(from.shape) + " to " + ShapeText(shape));
    Value v = from;
    v.shape = shape;
    Bind(c, v, "", from.is_constant());
  }

  void Node(const onnx::NodeProto& node, int index) {
    const std::string label = node.name().empty() ? "#" + std::to_string(index) : node.name();
    NodeContext c{
        node,
        "node " + (node.name().empty() ? label : "'" + label + "'") + " (" + node.op_type() + ")",
        {}};
    if (!node.domain().empty() && node.domain() != "ai.onnx")
      Fail(c.who + ": operator domain '" + node.domain() + "' is not supported");
    for (const auto& name : node.input())
      c.in.push_back(name.empty() ? nullptr : &Get(name, c.who));
    const std::string& op = node.op_type();
    if (op == "Gemm") return Gemm(c);
    if (op == "MatMul") return MatMul(c);
    if (op == "Add") return Binary(c, BinaryOp::kAdd);
    if (op == "Sub") return Binary(c, BinaryOp::kSub);
    if (op == "Mul") return Binary(c, BinaryOp::kMul);
    if (op == "Div") return Binary(c, BinaryOp::kDiv);
    if (op == "Relu") return Unary(c, UnaryOp::kRelu, 0, "");
    if (op == "Elu") {
      const double alpha = FloatAttr(c, "alpha", 1.0);
      return Unary(c, UnaryOp::kElu, alpha, "alpha=" + Num(alpha));
    }
    if (op == "LeakyRelu") {
      const double alpha = FloatAttr(c, "alpha", 0.01);
      return Unary(c, UnaryOp::kLeakyRelu, alpha, "alpha=" + Num(alpha));
    }
    if (op == "Tanh") return Unary(c, UnaryOp::kTanh, 0, "");
    if (op == "Sigmoid") return Unary(c, UnaryOp::kSigmoid, 0, "");
    if (op == "Clip") return Clip(c);
    if (op == "Identity") return Alias(c, In(c, 0), In(c, 0).shape);
    if (op == "Constant") return Constant(c);
    if (op == "Flatten") return Flatten(c);
    if (op == "Reshape") return Reshape(c);
    if (op == "Concat") return Concat(c);
    if (op == "Unsqueeze") return Unsqueeze(c);
    if (op == "Squeeze") return Squeeze(c);
    Fail(c.who + ": operator " + op + " is not supported (supported: " + kSupportedOps + ")");
  }

  static std::string Num(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  }

  void Gemm(const NodeContext& c) {
    const Value& a = In(c, 0);
    const Value& b = In(c, 1);
    OnnxModel::Step s;
    s.kind = Kind::kMatMul;
    s.trans_a = IntAttr(c, "transA", 0) != 0;
    s.trans_b = IntAttr(c, "transB", 0) != 0;
    s.alpha = FloatAttr(c, "alpha", 1.0);
    const double beta = FloatAttr(c, "beta", 1.0);
    if (a.shape.size() != 2 || b.shape.size() != 2)
      Fail(c.who + ": expected A and B of rank 2, got " + ShapeText(a.shape) + " and " +
           ShapeText(b.shape));
    s.m = a.shape[s.trans_a ? 1 : 0];
    s.k = a.shape[s.trans_a ? 0 : 1];
    s.n = b.shape[s.trans_b ? 0 : 1];
    if (b.shape[s.trans_b ? 1 : 0] != s.k)
      Fail(c.who + ": A " + ShapeText(a.shape) + (s.trans_a ? "ᵀ" : "") + " and B " +
           ShapeText(b.shape) + (s.trans_b ? "ᵀ" : "") + " do not multiply");
    std::string detail = std::to_string(s.k) + " -> " + std::to_string(s.n);
    if (s.alpha != 1) detail += ", alpha=" + Num(s.alpha);
    if (beta != 1) detail += ", beta=" + Num(beta);
    const Shape shape{s.m, s.n};
    const Value* bias = c.in.size() > 2 ? c.in[2] : nullptr;
    if (!bias || beta == 0) {
      NodeContext product{c.node, c.who, {&a, &b}};
      return Emit(product, s, shape, detail);
    }
    // Y = product + beta · C, C broadcast to [m, n]: two steps under the node's output name.
    NodeContext product{c.node, c.who, {&a, &b}};
    Emit(product, s, shape, detail);
    m_.layers_.pop_back();
    const Value product_value = values_[c.node.output(0)];
    Value scaled_bias = *bias;
    if (beta != 1) {
      if (!bias->is_constant()) Fail(c.who + ": beta != 1 with a runtime C is not supported");
      scaled_bias.constant = AddConstant(beta * m_.constants_[bias->constant]);
    }
    NodeContext add{c.node, c.who, {&product_value, &scaled_bias}};
    BinaryStep(add, BinaryOp::kAdd, detail, /*unidirectional=*/true);
  }

  void MatMul(const NodeContext& c) {
    const Value& a = In(c, 0);
    const Value& b = In(c, 1);
    if (a.shape.empty() || b.shape.empty() || b.shape.size() > 2)
      Fail(c.who + ": expected A of rank >= 1 and B of rank 1 or 2, got " + ShapeText(a.shape) +
           " and " + ShapeText(b.shape));
    OnnxModel::Step s;
    s.kind = Kind::kMatMul;
    s.k = a.shape.back();
    s.m = NumElements(a.shape) / std::max<int64_t>(s.k, 1);
    s.n = b.shape.size() == 2 ? b.shape[1] : 1;
    if (b.shape[0] != s.k)
      Fail(c.who + ": A " + ShapeText(a.shape) + " and B " + ShapeText(b.shape) +
           " do not multiply");
    Shape shape(a.shape.begin(), a.shape.end() - 1);
    if (b.shape.size() == 2) shape.push_back(s.n);
    Emit(c, s, shape, std::to_string(s.k) + " -> " + std::to_string(s.n));
  }

  void Binary(const NodeContext& c, BinaryOp op) {
    const Value& a = In(c, 0);
    const Value& b = In(c, 1);
    std::string detail;
    if (a.is_constant() != b.is_constant())
      detail = "constant " + ShapeText(a.is_constant() ? a.shape : b.shape);
    BinaryStep(c, op, detail, false);
  }

  // Numpy broadcasting of c.in[0] and c.in[1]; `unidirectional`: the output keeps A's shape.
  void BinaryStep(const NodeContext& c, BinaryOp op, const std::string& detail,
                  bool unidirectional) {
    const Shape& sa = In(c, 0).shape;
    const Shape& sb = In(c, 1).shape;
    const size_t rank = std::max(sa.size(), sb.size());
    Shape out(rank), pa(rank, 1), pb(rank, 1);  // padded on the left
    std::copy(sa.begin(), sa.end(), pa.begin() + (rank - sa.size()));
    std::copy(sb.begin(), sb.end(), pb.begin() + (rank - sb.size()));
    for (size_t d = 0; d < rank; ++d) {
      if (pa[d] != pb[d] && pa[d] != 1 && pb[d] != 1)
        Fail(c.who + ": shapes " + ShapeText(sa) + " and " + ShapeText(sb) + " do not broadcast");
      out[d] = pa[d] == 1 ? pb[d] : pa[d];
    }
    if (unidirectional && out != pa)
      Fail(c.who + ": C " + ShapeText(sb) + " does not broadcast to " + ShapeText(sa));
    OnnxModel::Step s;
    s.kind = Kind::kBinary;
    s.binary = op;
    const int64_t na = NumElements(sa), nb = NumElements(sb), n = NumElements(out);
    if (na == n && nb == n) {
      s.broadcast = Broadcast::kSame;
    } else if (na == 1 && nb == n) {
      s.broadcast = Broadcast::kAScalar;
      s.a_full = false;
    } else if (nb == 1 && na == n) {
      s.broadcast = Broadcast::kBScalar;
      s.b_full = false;
    } else {
      // general case: element index of each operand per output element
      s.broadcast = Broadcast::kIndexed;
      s.index_a.resize(n);
      s.index_b.resize(n);
      std::vector<int64_t> idx(rank, 0);
      for (int64_t i = 0; i < n; ++i) {
        int64_t ia = 0, ib = 0;
        for (size_t d = 0; d < rank; ++d) {
          ia = ia * pa[d] + (pa[d] == 1 ? 0 : idx[d]);
          ib = ib * pb[d] + (pb[d] == 1 ? 0 : idx[d]);
        }
        s.index_a[i] = static_cast<int>(ia);
        s.index_b[i] = static_cast<int>(ib);
        for (size_t d = rank; d-- > 0;) {
          if (++idx[d] < out[d]) break;
          idx[d] = 0;
        }
      }
    }
    Emit(c, s, out, detail);
  }

  void Unary(const NodeContext& c, UnaryOp op, double alpha, const std::string& detail) {
    OnnxModel::Step s;
    s.kind = Kind::kUnary;
    s.unary = op;
    s.alpha = alpha;
    const Value& x = In(c, 0);
    NodeContext one{c.node, c.who, {&x}};
    Emit(one, s, x.shape, detail);
  }

  void Clip(const NodeContext& c) {
    OnnxModel::Step s;
    s.kind = Kind::kUnary;
    s.unary = UnaryOp::kClip;
    if (m_.opset_ < 11) {
      s.lo = FloatAttr(c, "min", -std::numeric_limits<float>::max());
      s.hi = FloatAttr(c, "max", std::numeric_limits<float>::max());
    } else {
      auto bound = [&](size_t i, const char* what, double fallback) {
        if (i >= c.in.size() || !c.in[i]) return fallback;
        const Eigen::VectorXd& v = ConstIn(c, i, what);
        if (v.size() != 1) Fail(c.who + ": " + what + " must be a scalar");
        return v[0];
      };
      s.lo = bound(1, "min", -INFINITY);
      s.hi = bound(2, "max", INFINITY);
    }
    const Value& x = In(c, 0);
    NodeContext one{c.node, c.who, {&x}};
    Emit(one, s, x.shape, "[" + Num(s.lo) + ", " + Num(s.hi) + "]");
  }

  void Constant(const NodeContext& c) {
    Value v;
    if (const auto* a = Attr(c, "value")) {
      v.shape.assign(a->t().dims().begin(), a->t().dims().end());
      v.constant = AddConstant(ReadTensor(a->t(), c.who));
    } else if (const auto* a = Attr(c, "value_float")) {
      v.constant = AddConstant(Eigen::VectorXd::Constant(1, a->f()));
    } else if (const auto* a = Attr(c, "value_int")) {
      v.constant = AddConstant(Eigen::VectorXd::Constant(1, static_cast<double>(a->i())));
    } else if (const auto* a = Attr(c, "value_floats")) {
      v.shape = {a->floats_size()};
      Eigen::VectorXd d(a->floats_size());
      for (int i = 0; i < d.size(); ++i) d[i] = a->floats(i);
      v.constant = AddConstant(d);
    } else if (const auto* a = Attr(c, "value_ints")) {
      v.shape = {a->ints_size()};
      Eigen::VectorXd d(a->ints_size());
      for (int i = 0; i < d.size(); ++i) d[i] = static_cast<double>(a->ints(i));
      v.constant = AddConstant(d);
    } else {
      Fail(c.who + ": expected a value, value_float(s) or value_int(s) attribute");
    }
    Bind(c, v, "", true);
  }

  void Flatten(const NodeContext& c) {
    const Value& x = In(c, 0);
    const int64_t rank = static_cast<int64_t>(x.shape.size());
    int64_t axis = IntAttr(c, "axis", 1);
    if (axis < -rank || axis > rank) Fail(c.who + ": axis out of range");
    if (axis < 0) axis += rank;
    int64_t outer = 1;
    for (int64_t d = 0; d < axis; ++d) outer *= x.shape[d];
    Alias(c, x, {outer, NumElements(x.shape) / std::max<int64_t>(outer, 1)});
  }

  void Reshape(const NodeContext& c) {
    const Value& x = In(c, 0);
    const Eigen::VectorXd& target = ConstIn(c, 1, "shape");
    const bool allow_zero = IntAttr(c, "allowzero", 0) != 0;
    Shape shape;
    int infer = -1;
    int64_t known = 1;
    for (int i = 0; i < target.size(); ++i) {
      int64_t d = static_cast<int64_t>(target[i]);
      if (d == 0 && !allow_zero) {
        if (i >= static_cast<int>(x.shape.size())) Fail(c.who + ": 0 copies a missing dimension");
        d = x.shape[i];
      }
      if (d == -1) {
        if (infer >= 0) Fail(c.who + ": more than one -1 in the shape");
        infer = i;
      } else if (d < 0) {
        Fail(c.who + ": negative dimension " + std::to_string(d));
      } else {
        known *= d;
      }
      shape.push_back(d);
    }
    if (infer >= 0) shape[infer] = known ? NumElements(x.shape) / known : 0;
    Alias(c, x, shape);
  }

  void Concat(const NodeContext& c) {
    if (c.in.empty()) Fail(c.who + ": no inputs");
    const Shape& first = In(c, 0).shape;
    const int64_t rank = static_cast<int64_t>(first.size());
    int64_t axis = IntAttr(c, "axis", 0);
    if (axis < -rank || axis >= rank) Fail(c.who + ": axis out of range");
    if (axis < 0) axis += rank;
    OnnxModel::Step s;
    s.kind = Kind::kConcat;
    Shape out = first;
    out[axis] = 0;
    for (size_t i = 0; i < c.in.size(); ++i) {
      const Shape& si = In(c, i).shape;
      bool ok = static_cast<int64_t>(si.size()) == rank;
      for (int64_t d = 0; ok && d < rank; ++d) ok = d == axis || si[d] == first[d];
      if (!ok)
        Fail(c.who + ": input shapes " + ShapeText(first) + " and " + ShapeText(si) +
             " do not concatenate on axis " + std::to_string(axis));
      out[axis] += si[axis];
      int64_t chunk = 1;
      for (int64_t d = axis; d < rank; ++d) chunk *= si[d];
      s.chunk.push_back(chunk);
    }
    for (int64_t d = 0; d < axis; ++d) s.outer *= first[d];
    Emit(c, s, out, "axis=" + std::to_string(axis));
  }

  void Unsqueeze(const NodeContext& c) {
    const Value& x = In(c, 0);
    const int64_t rank = static_cast<int64_t>(x.shape.size());
    const bool from_input = m_.opset_ >= 13;
    int64_t count = 0;
    if (from_input && c.in.size() > 1 && c.in[1]) count = ConstIn(c, 1, "axes").size();
    if (!from_input && Attr(c, "axes")) count = Attr(c, "axes")->ints_size();
    const std::vector<int64_t> axes = Axes(c, rank + count, from_input);
    std::set<int64_t> at(axes.begin(), axes.end());
    if (at.size() != axes.size() || axes.empty()) Fail(c.who + ": expected distinct axes");
    Shape shape;
    size_t next = 0;
    for (int64_t d = 0; d < rank + static_cast<int64_t>(axes.size()); ++d)
      shape.push_back(at.count(d) ? 1 : x.shape[next++]);
    Alias(c, x, shape);
  }

  void Squeeze(const NodeContext& c) {
    const Value& x = In(c, 0);
    const int64_t rank = static_cast<int64_t>(x.shape.size());
    std::vector<int64_t> axes = Axes(c, rank, m_.opset_ >= 13);
    std::set<int64_t> at(axes.begin(), axes.end());
    Shape shape;
    for (int64_t d = 0; d < rank; ++d) {
      const bool drop = axes.empty() ? x.shape[d] == 1 : at.count(d) > 0;
      if (drop && x.shape[d] != 1)
        Fail(c.who + ": cannot squeeze axis " + std::to_string(d) + " of " + ShapeText(x.shape));
      if (!drop) shape.push_back(x.shape[d]);
    }
    Alias(c, x, shape);
  }

  OnnxModel& m_;
  std::string file_;
  std::map<std::string, Value> values_;
};

OnnxModel::OnnxModel() = default;
OnnxModel::~OnnxModel() = default;

std::shared_ptr<const OnnxModel> OnnxModel::Load(const std::filesystem::path& file,
                                                 int input_width) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(file, ec))
    throw std::runtime_error(file.string() + ": cannot read the ONNX model");
  onnx::ModelProto proto;
  if (!proto.ParseFromIstream(&in))
    throw std::runtime_error(file.string() +
                             ": not a valid ONNX model (protobuf parse failed: truncated or not "
                             "an .onnx file)");
  auto model = std::make_shared<OnnxModel>();
  model->file_ = file;
  OnnxPlanner(*model, file.string()).Plan(proto, input_width);
  // run once on zeros so that a bad plan fails here, not in the first episode
  Workspace ws = model->NewWorkspace();
  Eigen::VectorXd zeros = Eigen::VectorXd::Zero(model->input_width_), out;
  model->Evaluate(ws, zeros, &out);
  return model;
}

OnnxModel::Workspace OnnxModel::NewWorkspace() const {
  Workspace ws;
  for (int n : slot_sizes_) ws.slots.push_back(Eigen::VectorXd::Zero(n));
  return ws;
}

void OnnxModel::Evaluate(Workspace& ws, const double* obs, double* actions) const {
  std::memcpy(ws.slots[0].data(), obs, input_width_ * sizeof(double));
  for (const Step& s : steps_) {
    Exec(
        s,
        [&](int i) {
          const Operand& o = s.in[i];
          return o.slot >= 0 ? ws.slots[o.slot].data() : constants_[o.constant].data();
        },
        ws.slots[s.out].data());
  }
  const double* out =
      output_slot_ >= 0 ? ws.slots[output_slot_].data() : constants_[output_constant_].data();
  std::memcpy(actions, out, output_width_ * sizeof(double));
}

void OnnxModel::Evaluate(Workspace& ws, const Eigen::VectorXd& obs,
                         Eigen::VectorXd* actions) const {
  if (obs.size() != input_width_)
    throw std::invalid_argument(file_.string() + ": expected an observation of " +
                                std::to_string(input_width_) + " values, got " +
                                std::to_string(obs.size()));
  actions->resize(output_width_);
  Evaluate(ws, obs.data(), actions->data());
}

double MicrosecondsPerAction(const OnnxModel& model, int iterations) {
  OnnxModel::Workspace ws = model.NewWorkspace();
  Eigen::VectorXd obs(model.input_width()), out(model.output_width());
  for (int i = 0; i < obs.size(); ++i) obs[i] = std::sin(0.7 * i);  // both signs for ELU
  for (int i = 0; i < std::max(iterations / 10, 10); ++i)
    model.Evaluate(ws, obs.data(), out.data());
  // median of 10 batch means: robust to other processes on a shared machine
  const int batches = 10, per_batch = std::max(iterations / batches, 1);
  std::vector<double> means;
  for (int b = 0; b < batches; ++b) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < per_batch; ++i) {
      obs[0] = out[0] * 1e-3;  // a data dependency keeps the calls in the loop
      model.Evaluate(ws, obs.data(), out.data());
    }
    const std::chrono::duration<double, std::micro> dt = std::chrono::steady_clock::now() - start;
    means.push_back(dt.count() / per_batch);
  }
  std::nth_element(means.begin(), means.begin() + batches / 2, means.end());
  return means[batches / 2];
}

}  // namespace solobench::policy
