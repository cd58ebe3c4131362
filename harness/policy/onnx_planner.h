// Internal to solobench_policy, not part of its API (see onnx_graph.h): OnnxPlanner, which turns
// an onnx::ModelProto into OnnxModel's constants, slots and steps, and makes every load-time check
// (opset, the one runtime input and its width, tensor data, supported operators, tensors that
// exist, shapes that broadcast, multiply or reshape). onnx_planner.cc does the graph-level work
// and the dispatch on the operator; onnx_planner_ops.cc plans each operator.
//
// Shapes are ONNX dims, outermost first; [] is a scalar. The batch dimension of the input is
// fixed to 1 (one observation at a time), so every shape is known at load.
#pragma once

#include <onnx/onnx_pb.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "harness/policy/onnx_graph.h"
#include "harness/policy/onnx_model.h"

namespace solobench::policy {

namespace onnx_graph {

using Shape = std::vector<int64_t>;

inline int64_t NumElements(const Shape& s) {
  int64_t n = 1;
  for (int64_t d : s) n *= d;
  return n;
}

inline std::string ShapeText(const Shape& s) {
  std::string out = "[";
  for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + "]";
}

// A tensor while planning: its shape and where its data lives.
struct Value {
  Shape shape;
  int slot = -1;      // runtime
  int constant = -1;  // known at load
  bool is_constant() const { return constant >= 0; }
};

}  // namespace onnx_graph

// What one model may ask of the loader, so that a file of a few kilobytes cannot make it allocate
// or compute without end (two constants of 4096 values broadcast to 16 M): every shape at most
// kMaxValues values, all tensors together (initializers, folded constants, runtime slots,
// broadcast indexes) at most kMaxValues, and the steps, folded ones included, at most kMaxWork
// multiply-adds in all. A legged_gym actor (33 -> 128 -> 128 -> 128 -> 9) holds 38 k values and
// does 38 k multiply-adds; a policy a thousand times that size still fits.
inline constexpr int64_t kMaxValues = int64_t{1} << 23;  // 8 M values, 64 MiB as doubles
inline constexpr int64_t kMaxWork = int64_t{1} << 26;    // 67 M multiply-adds

// Turns the graph into steps; one per Load.
class OnnxPlanner {
 public:
  OnnxPlanner(OnnxModel& m, std::string file) : m_(m), file_(std::move(file)) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(file_ + ": " + what);
  }

  // `state`: (input, output) name pairs of a recurrent model's carried state (onnx_model.h).
  void Plan(const onnx::ModelProto& model, int input_width,
            const std::vector<std::pair<std::string, std::string>>& state = {});

 private:
  int AddConstant(Eigen::VectorXd data);
  int AddSlot(int64_t size);
  // The values of a tensor of shape `s`; fails, naming `who`, for a negative dimension or more
  // than kMaxValues values (before the product can overflow).
  int64_t Elements(const onnx_graph::Shape& s, const std::string& who) const;
  // Counts `values` more against kMaxValues for the whole model.
  void Hold(int64_t values);
  // A constant's value that must be a whole number (an axis, a dimension), as an integer.
  int64_t Whole(double v, const std::string& who, const std::string& what) const;
  Eigen::VectorXd ReadTensor(const onnx::TensorProto& t, const std::string& what) const;
  void Input(const onnx::GraphProto& g, int input_width,
             const std::vector<std::pair<std::string, std::string>>& state);
  // Fails unless `got` is 1, for the observation input and the actions output.
  void ExpectOne(size_t got, const std::string& what, const std::string& with_state,
                 bool stateful) const;
  void Outputs(const onnx::GraphProto& g,
               const std::vector<std::pair<std::string, std::string>>& state);
  const onnx_graph::Value& Get(const std::string& name, const std::string& who) const;

  // ----- one node -----

  struct NodeContext {
    const onnx::NodeProto& node;
    std::string who;                           // "node 'fc1' (Gemm)"
    std::vector<const onnx_graph::Value*> in;  // nullptr for an omitted optional input
  };

  const onnx::AttributeProto* Attr(const NodeContext& c, const std::string& name) const;
  double FloatAttr(const NodeContext& c, const std::string& name, double fallback) const;
  int64_t IntAttr(const NodeContext& c, const std::string& name, int64_t fallback) const;

  const onnx_graph::Value& In(const NodeContext& c, size_t i) const;
  // A constant input's values (axes, shape, bounds).
  const Eigen::VectorXd& ConstIn(const NodeContext& c, size_t i, const std::string& what) const;
  std::vector<int64_t> Axes(const NodeContext& c, int64_t rank, bool from_input) const;

  // Binds the node's output `output` to a value with `shape` produced by `step` (folded when
  // all inputs are constant).
  void Emit(const NodeContext& c, OnnxModel::Step step, const onnx_graph::Shape& shape,
            const std::string& detail, int output = 0);
  // The value `step` produces, not bound to a name (EmitValue of Emit).
  onnx_graph::Value EmitValue(const NodeContext& c, OnnxModel::Step step,
                              const onnx_graph::Shape& shape);
  // Binds the node's output `output` to `v` without computing anything (reshapes, Identity,
  // Constant).
  void Bind(const NodeContext& c, const onnx_graph::Value& v, const std::string& detail,
            bool folded, int output = 0);
  // Binds output `output` to the elements of `x` at `index` (row-major), shaped `shape`.
  void GatherStep(const NodeContext& c, const onnx_graph::Value& x, std::vector<int> index,
                  const onnx_graph::Shape& shape, const std::string& detail, int output = 0);
  void Alias(const NodeContext& c, const onnx_graph::Value& from, const onnx_graph::Shape& shape);

  void Node(const onnx::NodeProto& node, int index);
  static std::string Num(double x);

  // ----- one operator each (onnx_planner_ops.cc) -----

  void Gemm(const NodeContext& c);
  void MatMul(const NodeContext& c);
  void Binary(const NodeContext& c, onnx_graph::BinaryOp op);
  // Numpy broadcasting of c.in[0] and c.in[1]; `unidirectional`: the output keeps A's shape.
  void BinaryStep(const NodeContext& c, onnx_graph::BinaryOp op, const std::string& detail,
                  bool unidirectional);
  void Unary(const NodeContext& c, onnx_graph::UnaryOp op, double alpha, const std::string& detail);
  void Clip(const NodeContext& c);
  void Constant(const NodeContext& c);
  void Flatten(const NodeContext& c);
  void Reshape(const NodeContext& c);
  void Concat(const NodeContext& c);
  void Unsqueeze(const NodeContext& c);
  void Squeeze(const NodeContext& c);
  void Slice(const NodeContext& c);
  void Gather(const NodeContext& c);
  void Split(const NodeContext& c);
  void Transpose(const NodeContext& c);
  void Recurrent(const NodeContext& c, bool lstm);

  OnnxModel& m_;
  std::string file_;
  std::map<std::string, onnx_graph::Value> values_;
  int64_t held_values_ = 0;  // against kMaxValues
  int64_t work_ = 0;         // against kMaxWork
};

}  // namespace solobench::policy
