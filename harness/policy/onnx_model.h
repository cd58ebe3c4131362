// OnnxModel: an ONNX file read with the protobuf types and evaluated with Eigen, for the small
// feed-forward graphs that policy exporters write (rsl_rl / legged_gym `torch.onnx.export` of an
// MLP actor: Gemm + activation chains, with Constant/Sub/Div in front when an observation
// normalizer is folded in).
//
// Supported operators (default domain, any opset; attributes and inputs per the ONNX spec):
//   Gemm (alpha, beta, transA, transB), MatMul (B of rank <= 2), Add, Sub, Mul, Div, Max, Min
//   (two inputs, numpy broadcasting), Relu, Elu (alpha), LeakyRelu (alpha), Tanh, Sigmoid,
//   Softplus, Exp, Log, Neg, Abs, Sqrt, Clip (min/max as attributes before opset 11, as
//   constant inputs from 11), Identity, Constant, Flatten, Reshape (constant shape), Concat,
//   Unsqueeze, Squeeze (axes as attribute before opset 13, as a constant input from 13), Slice
//   (attributes before opset 10, constant inputs from 10, any steps), Gather (constant indices),
//   Split (sizes as attribute before opset 13, as a constant input from 13, or equal parts),
//   Transpose, LSTM and GRU (forward, batch 1, default activations, no clip, no peepholes; GRU
//   either linear_before_reset).
// Initializers and Constant tensors: FLOAT, DOUBLE, INT32, INT64, as raw_data or typed fields.
//
// The graph has one runtime input (a graph input that is not an initializer; exporters call it
// "obs") of shape [n] or [batch, n] with batch 1 or symbolic, and one output ("actions"), besides
// a recurrent model's state inputs and outputs (Load). The model is evaluated one observation at
// a time (batch 1), in double precision.
//
// Load() plans the graph once: shapes are inferred, nodes whose inputs are all constant are
// folded, reshapes become aliases, and every runtime tensor gets a fixed slot. Evaluation then
// allocates nothing. The model is const and shared; each episode (thread) owns a Workspace
// (MuJoCo's mjModel / mjData split).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace solobench::policy {

// One planned node, for `policy info`.
struct OnnxLayerInfo {
  std::string node;    // node name, or "#index" when the exporter left it empty
  std::string op;      // ONNX op type
  std::string detail;  // attributes that matter ("alpha=1", "transB=1", "4 -> 128"), or ""
  std::vector<int64_t> output_shape;
  bool folded = false;  // evaluated once at load (all inputs constant)
};

class OnnxModel {
 public:
  // Per-evaluation buffers, one per runtime tensor. Made by NewWorkspace(); one per thread.
  struct Workspace {
    std::vector<Eigen::VectorXd> slots;
  };

  // Reads and plans `file`. `input_width` (> 0) is the observation width the caller will feed;
  // it fills a symbolic width and must match a fixed one. Throws std::runtime_error starting
  // with the file name: unreadable or unparsable (e.g. truncated) file, an unsupported operator
  // (naming the node and the op), a missing tensor, shapes that do not broadcast or multiply, an
  // input width that differs from `input_width`. The plan is run once on zeros before returning.
  // `state`: a recurrent model's carried state as (graph input, graph output) name pairs, e.g.
  // rsl_rl's ("h_in", "h_out"), ("c_in", "c_out"): each evaluation reads the inputs from the
  // workspace and leaves the outputs there for the next one; a new workspace holds zeros (the
  // state at an episode's start, as rsl_rl resets it). The graph's other input is the
  // observation and its other output the actions.
  static std::shared_ptr<const OnnxModel> Load(
      const std::filesystem::path& file, int input_width = -1,
      const std::vector<std::pair<std::string, std::string>>& state = {});

  int input_width() const { return input_width_; }
  int output_width() const { return output_width_; }
  const std::string& input_name() const { return input_name_; }
  const std::string& output_name() const { return output_name_; }
  const std::vector<int64_t>& output_shape() const { return output_shape_; }
  const std::filesystem::path& file() const { return file_; }
  int64_t opset() const { return opset_; }
  const std::string& producer() const { return producer_; }  // "pytorch 1.13.0", or ""
  const std::vector<OnnxLayerInfo>& layers() const { return layers_; }
  // The recurrent state pairs as loaded (empty for a feed-forward model).
  const std::vector<std::pair<std::string, std::string>>& state() const { return state_names_; }

  Workspace NewWorkspace() const;
  // obs: input_width() values; actions: output_width() values. No allocation, but for the
  // gate vectors of LSTM and GRU steps. A recurrent model's state moves on in `ws`.
  void Evaluate(Workspace& ws, const double* obs, double* actions) const;
  void Evaluate(Workspace& ws, const Eigen::VectorXd& obs, Eigen::VectorXd* actions) const;

  // Planned runtime operation, defined in the internal onnx_graph.h (public so that the planner
  // and the evaluator there can name it).
  struct Step;
  ~OnnxModel();
  OnnxModel();

 private:
  friend class OnnxPlanner;
  std::filesystem::path file_;
  std::string input_name_, output_name_, producer_;
  int64_t opset_ = 0;
  int input_width_ = 0, output_width_ = 0;
  std::vector<int64_t> output_shape_;
  std::vector<Eigen::VectorXd> constants_;  // folded and initializer tensors, flattened
  std::vector<int> slot_sizes_;             // runtime tensor sizes; slot 0 is the input
  std::vector<Step> steps_;
  int output_slot_ = -1;      // runtime slot of the output, or -1 when it is a constant
  int output_constant_ = -1;  // index into constants_ when the output is constant
  std::vector<OnnxLayerInfo> layers_;
  // recurrent state: after the steps, `size` values of the output (slot or constant) are
  // copied into the input slot
  struct StateCopy {
    int input_slot, output_slot, output_constant, size;
  };
  std::vector<StateCopy> state_;
  std::vector<std::pair<std::string, std::string>> state_names_;
};

// Wall time of one Evaluate on a fresh workspace, µs: the median of 10 batch means over
// `iterations` calls in all (for `solobench bench`; not a test).
double MicrosecondsPerAction(const OnnxModel& model, int iterations);

}  // namespace solobench::policy
