// OnnxModel's public methods (onnx_model.h): Load (the planning is onnx_planner.cc's), workspaces,
// evaluation (each step runs in onnx_exec.cc) and the benchmark figure.
#include "harness/policy/onnx_model.h"

#include <onnx/onnx_pb.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness/core/json_reader.h"
#include "harness/policy/onnx_graph.h"
#include "harness/policy/onnx_planner.h"

namespace solobench::policy {

OnnxModel::OnnxModel() = default;
OnnxModel::~OnnxModel() = default;

std::shared_ptr<const OnnxModel> OnnxModel::Load(
    const std::filesystem::path& file, int input_width,
    const std::vector<std::pair<std::string, std::string>>& state) {
  // exported actor networks are kilobytes to a few megabytes; 256 MB bounds a hostile file
  constexpr std::uintmax_t kMaxModelBytes = 256u << 20;
  std::string error;
  const std::string bytes = core::ReadText(file.string(), &error, kMaxModelBytes);
  if (!error.empty())
    throw std::runtime_error(file.string() + ": cannot read the ONNX model (" + error + ")");
  // an empty protobuf message parses, as a model with nothing in it: say what it is
  if (bytes.empty())
    throw std::runtime_error(file.string() + ": expected an ONNX model, got an empty file");
  onnx::ModelProto proto;
  if (!proto.ParseFromString(bytes))
    throw std::runtime_error(file.string() +
                             ": not a valid ONNX model (protobuf parse failed: truncated or not "
                             "an .onnx file)");
  auto model = std::make_shared<OnnxModel>();
  model->file_ = file;
  OnnxPlanner(*model, file.string()).Plan(proto, input_width, state);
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
  // copy_n, not memcpy: a tensor of no values has no buffer, and memcpy from null is undefined
  std::copy_n(obs, input_width_, ws.slots[0].data());
  for (const Step& s : steps_) onnx_graph::Exec(s, ws.slots, constants_, ws.slots[s.out].data());
  const double* out =
      output_slot_ >= 0 ? ws.slots[output_slot_].data() : constants_[output_constant_].data();
  std::copy_n(out, output_width_, actions);
  // after every step: the state outputs were computed from the previous state
  for (const StateCopy& c : state_) {
    const double* next =
        c.output_slot >= 0 ? ws.slots[c.output_slot].data() : constants_[c.output_constant].data();
    std::copy_n(next, c.size, ws.slots[c.input_slot].data());
  }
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
