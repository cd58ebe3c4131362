#include "harness/policy/onnx_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "tests/harness/policy/onnx_builder.h"

namespace solobench::policy {
namespace {

using testing::OnnxBuilder;
using Storage = OnnxBuilder::Storage;
using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

// Values in [-1, 1] that survive a round trip through float, so that stored weights are exact.
std::vector<double> Rand(int n, unsigned seed, double scale = 1.0) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> v(n);
  for (double& x : v) x = static_cast<float>(scale * u(gen));
  return v;
}

// Row-major rows x cols from a flat list, as ONNX stores it.
Mat RowMajor(const std::vector<double>& v, int rows, int cols) {
  Mat m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = v[r * cols + c];
  return m;
}

Vec ToVec(const std::vector<double>& v) { return Eigen::Map<const Vec>(v.data(), v.size()); }

Vec Eval(const std::filesystem::path& file, const Vec& x, int width = -1) {
  const auto model = OnnxModel::Load(file, width);
  auto ws = model->NewWorkspace();
  Vec y;
  model->Evaluate(ws, x, &y);
  return y;
}

void ExpectNear(const Vec& got, const Vec& want, double tol = 1e-6) {
  ASSERT_EQ(got.size(), want.size());
  for (int i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "element " << i;
}

std::string ErrorOf(const std::filesystem::path& file, int width = -1) {
  try {
    OnnxModel::Load(file, width);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(OnnxModel, GemmWithAlphaBetaTransB) {
  const auto w = Rand(12, 1), b = Rand(3, 2), x = Rand(4, 3);
  OnnxBuilder m;
  m.Input("obs", {1, 4}).Output("actions").Init("W", {3, 4}, w).Init("C", {3}, b);
  auto& n = m.Node("Gemm", {"obs", "W", "C"}, "actions");
  OnnxBuilder::AttrF(n, "alpha", 0.5f);
  OnnxBuilder::AttrF(n, "beta", 2.0f);
  OnnxBuilder::AttrI(n, "transB", 1);
  const Vec want = 0.5 * RowMajor(w, 3, 4) * ToVec(x) + 2.0 * ToVec(b);
  ExpectNear(Eval(m.Write("gemm.onnx"), ToVec(x)), want);
}

TEST(OnnxModel, GemmTransAAfterReshape) {
  const auto w = Rand(12, 4), b = Rand(3, 5), x = Rand(4, 6);
  OnnxBuilder m;
  m.Input("obs", {1, 4}).Output("actions").Init("W", {4, 3}, w).Init("C", {1, 3}, b);
  m.InitInt64("shape", {4, 1});
  m.Node("Reshape", {"obs", "shape"}, "col");
  auto& n = m.Node("Gemm", {"col", "W", "C"}, "actions");
  OnnxBuilder::AttrI(n, "transA", 1);
  const Vec want = RowMajor(w, 4, 3).transpose() * ToVec(x) + ToVec(b);
  ExpectNear(Eval(m.Write("gemm_ta.onnx"), ToVec(x)), want);
}

TEST(OnnxModel, MatMulThenAddBroadcastsTheBias) {
  const auto w = Rand(20, 7), b = Rand(5, 8), x = Rand(4, 9);
  OnnxBuilder m;
  m.Input("obs", {-1, 4}).Output("actions").Init("W", {4, 5}, w).Init("b", {5}, b);
  m.Node("MatMul", {"obs", "W"}, "h");
  m.Node("Add", {"h", "b"}, "actions");
  const Vec want = RowMajor(w, 4, 5).transpose() * ToVec(x) + ToVec(b);
  ExpectNear(Eval(m.Write("matmul.onnx"), ToVec(x)), want);
}

TEST(OnnxModel, ArithmeticBroadcastsRowsVectorsAndScalars) {
  const auto x = Rand(4, 10), c = Rand(4, 11), d = Rand(4, 12, 0.5);
  std::vector<double> dpos = d;
  for (double& v : dpos) v = static_cast<float>(v + 1.5);  // away from 0
  OnnxBuilder m;
  m.Input("obs", {1, 4}).Output("actions");
  m.Init("c", {1, 4}, c).Init("d", {4}, dpos).Init("s", {}, {0.75}).Init("one", {1}, {2.5});
  m.Node("Sub", {"obs", "c"}, "a");        // [1,4] - [1,4]
  m.Node("Mul", {"a", "s"}, "b");          // scalar
  m.Node("Div", {"b", "d"}, "e");          // [n]
  m.Node("Add", {"e", "one"}, "f");        // [1]
  m.Node("Sub", {"one", "f"}, "actions");  // scalar on the left
  Vec want(4);
  for (int i = 0; i < 4; ++i) want[i] = 2.5 - ((x[i] - c[i]) * 0.75 / dpos[i] + 2.5);
  ExpectNear(Eval(m.Write("arith.onnx"), ToVec(x)), want);
}

TEST(OnnxModel, OuterBroadcastAndFlatten) {
  const auto x = Rand(4, 13), r = Rand(3, 14);
  OnnxBuilder m;
  m.Input("obs", {1, 4}).Output("actions").Init("r", {1, 3}, r);
  m.InitInt64("shape", {4, 1});
  m.Node("Reshape", {"obs", "shape"}, "col");
  m.Node("Mul", {"col", "r"}, "outer");  // [4,1] * [1,3] -> [4,3]
  m.Node("Flatten", {"outer"}, "actions");
  Vec want(12);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) want[i * 3 + j] = x[i] * r[j];
  ExpectNear(Eval(m.Write("outer.onnx"), ToVec(x)), want);
}

TEST(OnnxModel, Activations) {
  const std::vector<double> x = {-2.0, -0.5, -1e-3, 0.0, 1e-3, 0.5, 3.0};
  const Vec xv = ToVec(x);
  struct Case {
    std::string op;
    float alpha;
    std::function<double(double)> f;
  };
  const std::vector<Case> cases = {
      {"Relu", 0, [](double v) { return v > 0 ? v : 0.0; }},
      {"Elu", 0.7f, [](double v) { return v >= 0 ? v : double(0.7f) * (std::exp(v) - 1); }},
      {"Elu", 0, [](double v) { return v >= 0 ? v : std::exp(v) - 1; }},  // default alpha 1
      {"LeakyRelu", 0.2f, [](double v) { return v >= 0 ? v : double(0.2f) * v; }},
      {"LeakyRelu", 0, [](double v) { return v >= 0 ? v : double(0.01f) * v; }},
      {"Tanh", 0, [](double v) { return std::tanh(v); }},
      {"Sigmoid", 0, [](double v) { return 1 / (1 + std::exp(-v)); }},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.op + " alpha " + std::to_string(c.alpha));
    OnnxBuilder m;
    m.Input("obs", {1, 7}).Output("actions");
    auto& n = m.Node(c.op, {"obs"}, "actions");
    if (c.alpha != 0) OnnxBuilder::AttrF(n, "alpha", c.alpha);
    Vec want(7);
    for (int i = 0; i < 7; ++i) want[i] = c.f(x[i]);
    ExpectNear(Eval(m.Write("act.onnx"), xv), want);
  }
}

TEST(OnnxModel, ClipBoundsAsAttributesBeforeOpset11AndInputsFrom11) {
  const Vec x = ToVec({-3, -0.5, 0.25, 2});
  OnnxBuilder old(6);
  old.Input("obs", {1, 4}).Output("actions");
  auto& n = old.Node("Clip", {"obs"}, "actions");
  OnnxBuilder::AttrF(n, "min", -1.0f);
  OnnxBuilder::AttrF(n, "max", 0.5f);
  ExpectNear(Eval(old.Write("clip6.onnx"), x), ToVec({-1, -0.5, 0.25, 0.5}));

  OnnxBuilder now(11);
  now.Input("obs", {1, 4}).Output("actions").Init("lo", {}, {-0.75}).Init("hi", {}, {1.0});
  now.Node("Clip", {"obs", "lo", "hi"}, "actions");
  ExpectNear(Eval(now.Write("clip11.onnx"), x), ToVec({-0.75, -0.5, 0.25, 1}));

  OnnxBuilder max_only(13);
  max_only.Input("obs", {1, 4}).Output("actions").Init("hi", {}, {0.0});
  max_only.Node("Clip", {"obs", "", "hi"}, "actions");
  ExpectNear(Eval(max_only.Write("clip13.onnx"), x), ToVec({-3, -0.5, 0, 0}));
}

TEST(OnnxModel, ShapeOpsConstantAndConcat) {
  const auto x = Rand(3, 15);
  OnnxBuilder m(11);
  m.Input("obs", {1, 3}).Output("actions");
  auto& k = m.Node("Constant", {}, "k");
  auto* t = k.add_attribute();
  t->set_name("value");
  t->set_type(onnx::AttributeProto::TENSOR);
  OnnxBuilder::Fill(t->mutable_t(), {1, 2}, {4.0, -5.0}, Storage::kFloatData);
  m.Node("Identity", {"obs"}, "id");
  OnnxBuilder::AttrI(m.Node("Concat", {"id", "k"}, "cat"), "axis", -1);      // [1,5]
  OnnxBuilder::AttrInts(m.Node("Squeeze", {"cat"}, "sq"), "axes", {0});      // [5]
  OnnxBuilder::AttrInts(m.Node("Unsqueeze", {"sq"}, "un"), "axes", {0, 2});  // [1,5,1]
  m.Node("Flatten", {"un"}, "actions");                                      // [1,5]
  ExpectNear(Eval(m.Write("shape11.onnx"), ToVec(x)), ToVec({x[0], x[1], x[2], 4.0, -5.0}));

  // opset 13: axes as inputs
  OnnxBuilder n(13);
  n.Input("obs", {1, 3}).Output("actions").InitInt64("ax0", {0}).InitInt64("ax1", {1});
  n.Node("Squeeze", {"obs", "ax0"}, "sq");   // [3]
  n.Node("Unsqueeze", {"sq", "ax1"}, "un");  // [3,1]
  n.Node("Concat", {"un", "un"}, "cat");     // axis 0 default -> [6,1]
  OnnxBuilder::AttrI(n.Node("Concat", {"cat", "cat"}, "cat2"), "axis", 1);  // [6,2]
  n.InitInt64("flat", {1, -1});
  n.Node("Reshape", {"cat2", "flat"}, "actions");
  Vec want(12);
  for (int i = 0; i < 6; ++i) want[2 * i] = want[2 * i + 1] = x[i % 3];
  ExpectNear(Eval(n.Write("shape13.onnx"), ToVec(x)), want);
}

TEST(OnnxModel, InitializersInEveryStorage) {
  const auto w = Rand(6, 16), x = Rand(3, 17);
  const Vec want = RowMajor(w, 2, 3) * ToVec(x);
  for (Storage s :
       {Storage::kFloatData, Storage::kFloatRaw, Storage::kDoubleData, Storage::kDoubleRaw}) {
    SCOPED_TRACE(static_cast<int>(s));
    OnnxBuilder m;
    m.Input("obs", {1, 3}).Output("actions").Init("W", {2, 3}, w, s);
    OnnxBuilder::AttrI(m.Node("Gemm", {"obs", "W"}, "actions"), "transB", 1);
    ExpectNear(Eval(m.Write("storage.onnx"), ToVec(x)), want);
  }
}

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

TEST(OnnxModel, UnsupportedOpNamesTheNodeAndTheOp) {
  OnnxBuilder m;
  m.Input("obs", {1, 4}).Output("actions");
  m.Node("Relu", {"obs"}, "h");
  m.Node("Softmax", {"h"}, "actions", "head");
  const auto path = m.Write("softmax.onnx");
  const std::string e = ErrorOf(path);
  EXPECT_NE(e.find(path.string() + ": node 'head' (Softmax): operator Softmax is not supported"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("supported: Gemm, MatMul"), std::string::npos) << e;
}

TEST(OnnxModel, InputWidthMustMatchTheObservation) {
  OnnxBuilder m;
  m.Input("obs", {1, 30}).Output("actions");
  m.Node("Relu", {"obs"}, "actions");
  const auto path = m.Write("width.onnx");
  EXPECT_EQ(ErrorOf(path, 33),
            path.string() + ": input 'obs' has width 30, the observation has 33");
  EXPECT_EQ(OnnxModel::Load(path, 30)->input_width(), 30);
}

TEST(OnnxModel, ShapeMismatchesAreLoadErrors) {
  OnnxBuilder m;
  m.Input("obs", {1, 4}).Output("actions").Init("W", {3, 5}, Rand(15, 3));
  OnnxBuilder::AttrI(m.Node("Gemm", {"obs", "W"}, "actions", "fc"), "transB", 1);
  const std::string e = ErrorOf(m.Write("mismatch.onnx"));
  EXPECT_NE(e.find("node 'fc' (Gemm): A [1, 4] and B [3, 5]ᵀ do not multiply"), std::string::npos)
      << e;

  OnnxBuilder d;
  d.Input("obs", {1, 4}).Output("actions");
  d.Node("Relu", {"nothing"}, "actions", "r");
  const std::string e2 = ErrorOf(d.Write("dangling.onnx"));
  EXPECT_NE(e2.find("node 'r' (Relu): tensor 'nothing' is not a graph input, initializer or "
                    "earlier output"),
            std::string::npos)
      << e2;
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
  EXPECT_EQ(ErrorOf(missing), missing.string() + ": cannot read the ONNX model");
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
}  // namespace solobench::policy
