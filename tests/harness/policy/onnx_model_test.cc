#include "harness/policy/onnx_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/harness/policy/onnx_builder.h"
#include "tests/harness/policy/onnx_test_util.h"

namespace solobench::policy::testing {
namespace {

// The graph torch.onnx.export writes for a legged_gym actor with a folded normalizer:
// Sub/Div by constants, then Gemm + Elu per hidden layer, Gemm out.
OnnxBuilder MlpModel(int in, const std::vector<int>& hidden, int out, Vec* mean, Vec* std_dev,
                     std::vector<Mat>* w, std::vector<Vec>* b) {
  OnnxBuilder m;
  m.Input("obs", {-1, in}).Output("actions");
  const auto mu = Rand(in, 100, 0.2);
  auto sd = Rand(in, 101, 0.4);
  for (double& v : sd) v = static_cast<float>(v + 1.0);
  *mean = ToVec(mu);
  *std_dev = ToVec(sd);
  for (const auto& [name, v] : {std::pair{"mean", mu}, std::pair{"std", sd}}) {
    auto& k = m.Node("Constant", {}, name);
    auto* t = k.add_attribute();
    t->set_name("value");
    t->set_type(onnx::AttributeProto::TENSOR);
    OnnxBuilder::Fill(t->mutable_t(), {in}, v, Storage::kFloatRaw);
  }
  m.Node("Sub", {"obs", "mean"}, "centred");
  m.Node("Div", {"centred", "std"}, "x0");
  std::vector<int> widths = hidden;
  widths.push_back(out);
  int prev = in;
  std::string x = "x0";
  for (size_t l = 0; l < widths.size(); ++l) {
    const int n = widths[l];
    const auto wl = Rand(n * prev, 200 + l, 1.0 / std::sqrt(prev));
    const auto bl = Rand(n, 300 + l, 0.1);
    w->push_back(RowMajor(wl, n, prev));
    b->push_back(ToVec(bl));
    const std::string id = std::to_string(l);
    m.Init("W" + id, {n, prev}, wl).Init("b" + id, {n}, bl);
    const bool last = l + 1 == widths.size();
    auto& g = m.Node("Gemm", {x, "W" + id, "b" + id}, last ? "actions" : "g" + id);
    OnnxBuilder::AttrI(g, "transB", 1);
    if (!last) m.Node("Elu", {"g" + id}, "h" + id);
    x = "h" + id;
    prev = n;
  }
  return m;
}

Vec MlpReference(const Vec& obs, const Vec& mean, const Vec& sd, const std::vector<Mat>& w,
                 const std::vector<Vec>& b) {
  Vec x = (obs - mean).cwiseQuotient(sd);
  for (size_t l = 0; l < w.size(); ++l) {
    x = w[l] * x + b[l];
    if (l + 1 < w.size())
      for (int i = 0; i < x.size(); ++i) x[i] = x[i] > 0 ? x[i] : std::exp(x[i]) - 1;
  }
  return x;
}

TEST(OnnxModel, EluMlpWithFoldedNormalizerMatchesEigen) {
  Vec mean, sd;
  std::vector<Mat> w;
  std::vector<Vec> b;
  const auto path = MlpModel(33, {128, 128, 128}, 9, &mean, &sd, &w, &b).Write("mlp.onnx");
  const auto model = OnnxModel::Load(path);
  EXPECT_EQ(model->input_width(), 33);
  EXPECT_EQ(model->output_width(), 9);
  EXPECT_EQ(model->input_name(), "obs");
  EXPECT_EQ(model->output_name(), "actions");
  auto ws = model->NewWorkspace();
  for (unsigned seed = 0; seed < 5; ++seed) {
    const Vec obs = 3.0 * ToVec(Rand(33, 500 + seed));
    Vec y;
    model->Evaluate(ws, obs, &y);
    ExpectNear(y, MlpReference(obs, mean, sd, w, b));
  }
  // layers: 2 folded Constants, Sub, Div, 4 Gemm, 3 Elu
  ASSERT_EQ(model->layers().size(), 11u);
  EXPECT_EQ(model->layers()[4].op, "Gemm");
  EXPECT_EQ(model->layers()[4].detail, "33 -> 128");
  EXPECT_EQ(model->layers()[5].detail, "alpha=1");
  EXPECT_EQ(model->layers()[4].output_shape, (std::vector<int64_t>{1, 128}));
}

TEST(OnnxModel, WorkspacesAreIndependentAcrossThreads) {
  Vec mean, sd;
  std::vector<Mat> w;
  std::vector<Vec> b;
  const auto model =
      OnnxModel::Load(MlpModel(8, {16, 16}, 4, &mean, &sd, &w, &b).Write("mlp_threads.onnx"));
  std::vector<double> worst(2, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      auto ws = model->NewWorkspace();
      for (int i = 0; i < 200; ++i) {
        const Vec obs = ToVec(Rand(8, 1000 * t + i));
        Vec y;
        model->Evaluate(ws, obs, &y);
        worst[t] =
            std::max(worst[t], (y - MlpReference(obs, mean, sd, w, b)).cwiseAbs().maxCoeff());
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_LT(worst[0], 1e-9);
  EXPECT_LT(worst[1], 1e-9);
}

TEST(OnnxModel, BenchmarkFigure) {
  Vec mean, sd;
  std::vector<Mat> w;
  std::vector<Vec> b;
  const auto model =
      OnnxModel::Load(MlpModel(33, {128, 128, 128}, 9, &mean, &sd, &w, &b).Write("mlp_bench.onnx"));
  const double us = MicrosecondsPerAction(*model, 2000);
  std::cout << "[128,128,128] ELU, 33 inputs: " << us << " us per action\n";
  EXPECT_GT(us, 0);
}

TEST(OnnxModel, TruncatedOrMissingFileNamesTheFile) {
  Vec mean, sd;
  std::vector<Mat> w;
  std::vector<Vec> b;
  const auto good = MlpModel(8, {16}, 4, &mean, &sd, &w, &b).Write("whole.onnx");
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto cut = good.parent_path() / "truncated.onnx";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  EXPECT_EQ(ErrorOf(cut), cut.string() +
                              ": not a valid ONNX model (protobuf parse failed: truncated or not "
                              "an .onnx file)");
  const auto missing = good.parent_path() / "missing.onnx";
  EXPECT_EQ(ErrorOf(missing), missing.string() + ": cannot read the ONNX model (no such file)");
  const auto empty = good.parent_path() / "empty.onnx";
  std::ofstream(empty, std::ios::binary).flush();
  EXPECT_EQ(ErrorOf(empty), empty.string() + ": expected an ONNX model, got an empty file");
  EXPECT_EQ(ErrorOf("/dev/zero"), "/dev/zero: cannot read the ONNX model (not a regular file)");
}

// A real torch.onnx.export (fixtures/make_fixtures.py): our outputs match PyTorch's.
TEST(OnnxModel, MatchesPyTorchOnTheExportedFixture) {
  const std::filesystem::path dir =
      std::filesystem::path(SOLOBENCH_SOURCE_DIR) / "tests/harness/policy/fixtures";
  const auto model = OnnxModel::Load(dir / "solo9_actor.onnx");
  EXPECT_EQ(model->input_width(), 33);
  EXPECT_EQ(model->output_width(), 9);
  EXPECT_EQ(model->opset(), 11);
  std::ifstream in(dir / "solo9_samples.json");
  const auto samples = nlohmann::json::parse(in);
  ASSERT_EQ(samples["obs"].size(), samples["actions"].size());
  auto ws = model->NewWorkspace();
  for (size_t i = 0; i < samples["obs"].size(); ++i) {
    SCOPED_TRACE(i);
    const Vec obs = ToVec(samples["obs"][i].get<std::vector<double>>());
    Vec y;
    model->Evaluate(ws, obs, &y);
    ExpectNear(y, ToVec(samples["actions"][i].get<std::vector<double>>()), 1e-5);
  }
}

}  // namespace
}  // namespace solobench::policy::testing
