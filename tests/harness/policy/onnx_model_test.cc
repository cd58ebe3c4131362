#include "harness/policy/onnx_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "harness/policy/onnx_policy.h"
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

// Every worked example of docs/examples/policies (fixtures/make_export_fixtures.py: legged_gym,
// its solo8 fork, Isaac Lab, rsl_rl 2.x with its normalizer outside, rsl_rl 3.x-style operators,
// an LSTM actor) and a two-layer GRU: our outputs match PyTorch's, in order, the recurrent
// ones carrying their state from one observation to the next.
TEST(OnnxModel, MatchesPyTorchOnEveryExportedLayout) {
  const std::filesystem::path root(SOLOBENCH_SOURCE_DIR);
  const std::vector<std::string> names = {"legged_gym_solo8", "cassi_fork_solo8", "isaaclab_solo12",
                                          "rsl_rl2_solo9",    "rsl_rl3_solo12",   "lstm_solo9"};
  std::vector<std::pair<std::filesystem::path, std::shared_ptr<const OnnxModel>>> models;
  std::vector<std::optional<ObsNormalizer>> normalizers;
  for (const auto& name : names) {
    const auto dir = root / "docs/examples/policies" / name;
    const PolicyFiles f = LoadPolicyFiles(dir / "policy.json");
    models.emplace_back(dir / "samples.json", f.model);
    normalizers.push_back(f.manifest.normalizer);
  }
  const auto gru = root / "tests/harness/policy/fixtures/gru2";
  models.emplace_back(gru / "samples.json",
                      OnnxModel::Load(gru / "gru2.onnx", 10, {{"h_in", "h_out"}}));
  normalizers.emplace_back();
  EXPECT_EQ(models[5].second->state().size(), 2u);
  for (size_t m = 0; m < models.size(); ++m) {
    SCOPED_TRACE(models[m].first.string());
    std::ifstream in(models[m].first);
    const auto samples = nlohmann::json::parse(in);
    ASSERT_EQ(samples["obs"].size(), samples["actions"].size());
    auto ws = models[m].second->NewWorkspace();
    for (size_t i = 0; i < samples["obs"].size(); ++i) {
      SCOPED_TRACE(i);
      Vec obs = ToVec(samples["obs"][i].get<std::vector<double>>());
      if (const auto& n = normalizers[m]) {
        for (int k = 0; k < obs.size(); ++k)
          obs[k] = (obs[k] - n->mean[k]) / (n->std[k] + n->epsilon);
      }
      Vec y;
      models[m].second->Evaluate(ws, obs, &y);
      ExpectNear(y, ToVec(samples["actions"][i].get<std::vector<double>>()), 1e-5);
    }
  }
}

// A recurrent model's state is the workspace's: a fresh one starts from zeros again, and one
// evaluated before does not give the first output twice.
TEST(OnnxModel, RecurrentStateLivesInTheWorkspace) {
  const auto dir =
      std::filesystem::path(SOLOBENCH_SOURCE_DIR) / "tests/harness/policy/fixtures/gru2";
  const auto model = OnnxModel::Load(dir / "gru2.onnx", 10, {{"h_in", "h_out"}});
  const Vec obs = Vec::Constant(10, 0.5);
  auto a = model->NewWorkspace(), b = model->NewWorkspace();
  Vec first, second, fresh;
  model->Evaluate(a, obs, &first);
  model->Evaluate(a, obs, &second);
  model->Evaluate(b, obs, &fresh);
  EXPECT_EQ(first, fresh);
  EXPECT_GT((first - second).norm(), 1e-6);
}

// Without the manifest's "recurrent", a model with state inputs is refused, saying why.
TEST(OnnxModel, AStateInputNotDeclaredIsRefused) {
  const auto dir =
      std::filesystem::path(SOLOBENCH_SOURCE_DIR) / "tests/harness/policy/fixtures/gru2";
  try {
    OnnxModel::Load(dir / "gru2.onnx", 10);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expected one graph input (\"obs\") besides the "
                                         "initializers, got 2 (a recurrent model's manifest "
                                         "names its state in \"recurrent\")"),
              std::string::npos)
        << e.what();
  }
  try {
    OnnxModel::Load(dir / "gru2.onnx", 10, {{"h_in", "h_next"}});
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("recurrent state output 'h_next' is not a graph output"),
              std::string::npos)
        << e.what();
  }
}
}  // namespace
}  // namespace solobench::policy::testing
