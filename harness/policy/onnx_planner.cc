// The graph-level half of OnnxPlanner (onnx_planner.h): opset and initializers, the runtime
// input, tensor data, node inputs and attributes, folding and binding of node outputs, and the
// dispatch on the operator. Each operator is planned in onnx_planner_ops.cc.
#include "harness/policy/onnx_planner.h"

#include <onnx/onnx_pb.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "harness/policy/onnx_graph.h"

namespace solobench::policy {

using onnx_graph::BinaryOp;
using onnx_graph::Exec;
using onnx_graph::NumElements;
using onnx_graph::Shape;
using onnx_graph::ShapeText;
using onnx_graph::UnaryOp;
using onnx_graph::Value;

namespace {

const char* const kSupportedOps =
    "Gemm, MatMul, Add, Sub, Mul, Div, Max, Min, Relu, Elu, LeakyRelu, Tanh, Sigmoid, Softplus, "
    "Exp, Log, Neg, Abs, Sqrt, Clip, Identity, Constant, Flatten, Reshape, Concat, Unsqueeze, "
    "Squeeze, Slice, Gather, Split, Transpose, LSTM, GRU";

}  // namespace

void OnnxPlanner::Plan(const onnx::ModelProto& model, int input_width,
                       const std::vector<std::pair<std::string, std::string>>& state) {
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
  Input(g, input_width, state);
  for (int i = 0; i < g.node_size(); ++i) Node(g.node(i), i);
  Outputs(g, state);
}

void OnnxPlanner::ExpectOne(size_t got, const std::string& what, const std::string& with_state,
                            bool stateful) const {
  if (got == 1) return;
  // more than one without a declared state is what an undeclared recurrent export looks like
  Fail("expected one " + what + (stateful ? with_state : "") + ", got " + std::to_string(got) +
       (got > 1 && !stateful ? " (a recurrent model's manifest names its state in \"recurrent\")"
                             : ""));
}

void OnnxPlanner::Outputs(const onnx::GraphProto& g,
                          const std::vector<std::pair<std::string, std::string>>& state) {
  for (const auto& pair : state) {  // not a structured binding: clang 14 cannot capture one
    const std::string& out_name = pair.second;
    if (std::none_of(g.output().begin(), g.output().end(),
                     [&](const auto& o) { return o.name() == out_name; }))
      Fail("recurrent state output '" + out_name + "' is not a graph output");
  }
  std::vector<std::string> actions;
  for (const auto& o : g.output()) {
    if (std::none_of(state.begin(), state.end(),
                     [&](const auto& p) { return p.second == o.name(); }))
      actions.push_back(o.name());
  }
  ExpectOne(actions.size(), "graph output (\"actions\")", " besides the recurrent state's",
            !state.empty());
  m_.output_name_ = actions[0];
  const Value& out = Get(m_.output_name_, "graph output");
  m_.output_shape_ = out.shape;
  m_.output_width_ = static_cast<int>(NumElements(out.shape));
  m_.output_slot_ = out.slot;
  m_.output_constant_ = out.constant;
  for (const auto& [in_name, out_name] : state) {
    const Value& in = values_.at(in_name);
    const Value& next = Get(out_name, "recurrent state output");
    if (NumElements(next.shape) != NumElements(in.shape))
      Fail("recurrent state output '" + out_name + "' " + ShapeText(next.shape) +
           " does not match its input '" + in_name + "' " + ShapeText(in.shape));
    m_.state_.push_back(
        {in.slot, next.slot, next.constant, static_cast<int>(NumElements(in.shape))});
    m_.state_names_.push_back({in_name, out_name});
  }
}

int OnnxPlanner::AddConstant(Eigen::VectorXd data) {
  Hold(data.size());
  m_.constants_.push_back(std::move(data));
  return static_cast<int>(m_.constants_.size()) - 1;
}

int OnnxPlanner::AddSlot(int64_t size) {
  Hold(size);
  m_.slot_sizes_.push_back(static_cast<int>(size));
  return static_cast<int>(m_.slot_sizes_.size()) - 1;
}

int64_t OnnxPlanner::Elements(const Shape& s, const std::string& who) const {
  int64_t n = 1;
  for (int64_t d : s) {
    if (d < 0) Fail(who + ": negative dimension in " + ShapeText(s));
    // d <= kMaxValues and n <= kMaxValues, so the product cannot overflow
    if (d > kMaxValues || (n *= d) > kMaxValues)
      Fail(who + ": shape " + ShapeText(s) + " holds more than " + std::to_string(kMaxValues) +
           " values");
  }
  return n;
}

void OnnxPlanner::Hold(int64_t values) {
  if ((held_values_ += values) > kMaxValues)
    Fail("the model's tensors hold more than " + std::to_string(kMaxValues) + " values in all");
}

int64_t OnnxPlanner::Whole(double v, const std::string& who, const std::string& what) const {
  // beyond 2^53 a double holds no odd numbers; and NaN or a huge value has no int64_t
  if (!(std::abs(v) <= 9007199254740992.0) || v != std::trunc(v))
    Fail(who + ": " + what + " " + Num(v) + " is not a whole number");
  return static_cast<int64_t>(v);
}

Eigen::VectorXd OnnxPlanner::ReadTensor(const onnx::TensorProto& t, const std::string& what) const {
  if (t.data_location() == onnx::TensorProto::EXTERNAL)
    Fail(what + ": external tensor data is not supported");
  const int64_t n = Elements(Shape(t.dims().begin(), t.dims().end()), what);
  Eigen::VectorXd out;  // sized once the data is known to fill it
  const std::string& raw = t.raw_data();
  auto from_raw = [&](auto sample) {
    using T = decltype(sample);
    if (raw.size() != static_cast<size_t>(n) * sizeof(T))
      Fail(what + ": raw_data holds " + std::to_string(raw.size()) + " bytes, its dims " + "need " +
           std::to_string(n * sizeof(T)));
    out.resize(n);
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
    out.resize(n);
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

void OnnxPlanner::Input(const onnx::GraphProto& g, int input_width,
                        const std::vector<std::pair<std::string, std::string>>& state) {
  std::vector<const onnx::ValueInfoProto*> inputs, state_inputs(state.size(), nullptr);
  for (const auto& in : g.input()) {
    if (values_.count(in.name())) continue;
    const auto it = std::find_if(state.begin(), state.end(),
                                 [&](const auto& p) { return p.first == in.name(); });
    if (it == state.end()) {
      inputs.push_back(&in);
    } else {
      state_inputs[it - state.begin()] = &in;
    }
  }
  ExpectOne(inputs.size(), "graph input (\"obs\") besides the initializers",
            " and the recurrent state", !state.empty());
  const onnx::ValueInfoProto& in = *inputs[0];
  m_.input_name_ = in.name();
  const auto& type = in.type().tensor_type();
  if (type.elem_type() != onnx::TensorProto::FLOAT &&
      type.elem_type() != onnx::TensorProto::DOUBLE && type.elem_type() != 0)
    Fail("input '" + in.name() + "': expected element type float or double, got type " +
         std::to_string(type.elem_type()));
  Shape shape;
  for (const auto& d : type.shape().dim()) shape.push_back(d.has_dim_value() ? d.dim_value() : -1);
  if (!type.has_shape()) shape = {-1, -1};
  if (shape.empty() || shape.size() > 2 || (shape.size() == 2 && shape[0] > 1) || shape[0] == 0)
    Fail("input '" + in.name() + "': expected shape [n] or [1, n] (or a symbolic batch), got " +
         ShapeText(shape));
  if (shape.size() == 2) shape[0] = 1;
  int64_t& width = shape.back();
  if (width > kMaxValues)
    Fail("input '" + in.name() + "': width " + std::to_string(width) + " is more than " +
         std::to_string(kMaxValues) + " values");
  if (width < 0) {
    if (input_width <= 0) Fail("input '" + in.name() + "': width is symbolic and not given");
    width = input_width;
  } else if (input_width > 0 && width != input_width) {
    Fail("input '" + in.name() + "' has width " + std::to_string(width) + ", the observation has " +
         std::to_string(input_width));
  }
  m_.input_width_ = static_cast<int>(width);
  Value v;
  v.shape = shape;
  v.slot = AddSlot(width);
  values_[in.name()] = v;
  // the recurrent state: fixed shapes, a symbolic batch taken as 1
  for (size_t i = 0; i < state.size(); ++i) {
    if (!state_inputs[i])
      Fail("recurrent state input '" + state[i].first + "' is not a graph input");
    Shape sshape;
    for (const auto& d : state_inputs[i]->type().tensor_type().shape().dim())
      sshape.push_back(d.has_dim_value() ? d.dim_value() : 1);
    Value sv;
    sv.shape = sshape;
    sv.slot = AddSlot(Elements(sshape, "recurrent state input '" + state[i].first + "'"));
    values_[state[i].first] = sv;
  }
}

const Value& OnnxPlanner::Get(const std::string& name, const std::string& who) const {
  const auto it = values_.find(name);
  if (it == values_.end())
    Fail(who + ": tensor '" + name + "' is not a graph input, initializer or earlier output");
  return it->second;
}

const onnx::AttributeProto* OnnxPlanner::Attr(const NodeContext& c, const std::string& name) const {
  for (const auto& a : c.node.attribute()) {
    if (a.name() == name) return &a;
  }
  return nullptr;
}

double OnnxPlanner::FloatAttr(const NodeContext& c, const std::string& name,
                              double fallback) const {
  const auto* a = Attr(c, name);
  return a ? a->f() : fallback;
}

int64_t OnnxPlanner::IntAttr(const NodeContext& c, const std::string& name,
                             int64_t fallback) const {
  const auto* a = Attr(c, name);
  return a ? a->i() : fallback;
}

const Value& OnnxPlanner::In(const NodeContext& c, size_t i) const {
  if (i >= c.in.size() || !c.in[i])
    Fail(c.who + ": expected input " + std::to_string(i) + ", it is missing");
  return *c.in[i];
}

const Eigen::VectorXd& OnnxPlanner::ConstIn(const NodeContext& c, size_t i,
                                            const std::string& what) const {
  const Value& v = In(c, i);
  if (!v.is_constant()) Fail(c.who + ": " + what + " must be a constant, got a runtime tensor");
  return m_.constants_[v.constant];
}

std::vector<int64_t> OnnxPlanner::Axes(const NodeContext& c, int64_t rank, bool from_input) const {
  std::vector<int64_t> axes;
  if (from_input) {
    if (c.in.size() > 1 && c.in[1]) {
      for (double a : ConstIn(c, 1, "axes")) axes.push_back(Whole(a, c.who, "axis"));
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

void OnnxPlanner::Emit(const NodeContext& c, OnnxModel::Step step, const Shape& shape,
                       const std::string& detail, int output) {
  const Value out = EmitValue(c, std::move(step), shape);
  Bind(c, out, detail, out.is_constant(), output);
}

Value OnnxPlanner::EmitValue(const NodeContext& c, OnnxModel::Step step, const Shape& shape) {
  step.size = static_cast<int>(Elements(shape, c.who));
  // a product reads k values per output value; everything else about one
  int64_t work = step.kind == onnx_graph::Kind::kMatMul ? step.size * step.k : step.size;
  if (step.kind == onnx_graph::Kind::kLstm || step.kind == onnx_graph::Kind::kGru)
    work = step.m * (step.kind == onnx_graph::Kind::kLstm ? 4 : 3) * step.hidden *
           (step.k + step.hidden);
  if ((work_ += work) > kMaxWork)
    Fail(c.who + ": the model needs more than " + std::to_string(kMaxWork) +
         " multiply-adds per evaluation");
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
    Exec(step, /*slots=*/{}, m_.constants_, data.data());  // every input is a constant
    out.constant = AddConstant(std::move(data));
  } else {
    out.slot = step.out = AddSlot(step.size);
    m_.steps_.push_back(std::move(step));
  }
  return out;
}

void OnnxPlanner::Bind(const NodeContext& c, const Value& v, const std::string& detail, bool folded,
                       int output) {
  if (c.node.output_size() <= output) Fail(c.who + ": has no output " + std::to_string(output));
  values_[c.node.output(output)] = v;
  m_.layers_.push_back(
      {c.node.name().empty() ? c.who.substr(5, c.who.find(' ', 5) - 5) : c.node.name(),
       c.node.op_type(), detail, v.shape, folded});
}

void OnnxPlanner::Alias(const NodeContext& c, const Value& from, const Shape& shape) {
  if (Elements(shape, c.who) != NumElements(from.shape))
    Fail(c.who + ": cannot reshape " + ShapeText(from.shape) + " to " + ShapeText(shape));
  Value v = from;
  v.shape = shape;
  Bind(c, v, "", from.is_constant());
}

void OnnxPlanner::Node(const onnx::NodeProto& node, int index) {
  const std::string label = node.name().empty() ? "#" + std::to_string(index) : node.name();
  NodeContext c{
      node,
      "node " + (node.name().empty() ? label : "'" + label + "'") + " (" + node.op_type() + ")",
      {}};
  if (!node.domain().empty() && node.domain() != "ai.onnx")
    Fail(c.who + ": operator domain '" + node.domain() + "' is not supported");
  for (const auto& name : node.input()) c.in.push_back(name.empty() ? nullptr : &Get(name, c.who));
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
  if (op == "Max") return Binary(c, BinaryOp::kMax);
  if (op == "Min") return Binary(c, BinaryOp::kMin);
  if (op == "Softplus") return Unary(c, UnaryOp::kSoftplus, 0, "");
  if (op == "Exp") return Unary(c, UnaryOp::kExp, 0, "");
  if (op == "Log") return Unary(c, UnaryOp::kLog, 0, "");
  if (op == "Neg") return Unary(c, UnaryOp::kNeg, 0, "");
  if (op == "Abs") return Unary(c, UnaryOp::kAbs, 0, "");
  if (op == "Sqrt") return Unary(c, UnaryOp::kSqrt, 0, "");
  if (op == "Slice") return Slice(c);
  if (op == "Gather") return Gather(c);
  if (op == "Split") return Split(c);
  if (op == "Transpose") return Transpose(c);
  if (op == "LSTM") return Recurrent(c, true);
  if (op == "GRU") return Recurrent(c, false);
  Fail(c.who + ": operator " + op + " is not supported (supported: " + kSupportedOps + ")");
}

std::string OnnxPlanner::Num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace solobench::policy
