// Exec (onnx_exec.cc): the arithmetic of each kind of step, on hand-made steps and on the steps
// that small graphs plan to.
#include "harness/policy/onnx_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "tests/harness/policy/onnx_builder.h"
#include "tests/harness/policy/onnx_test_util.h"

namespace solobench::policy::testing {
namespace {

using onnx_graph::Exec;
using onnx_graph::Kind;

TEST(OnnxExec, ReadsEachOperandFromItsSlotOrItsConstant) {
  const std::vector<Vec> slots = {ToVec({1, 2})};
  const std::vector<Vec> constants = {ToVec({10, 20, 30, 40}), ToVec({-1})};

  OnnxModel::Step matmul;  // slot 0 as [1, 2] times constant 0 as [2, 2]
  matmul.kind = Kind::kMatMul;
  matmul.in = {{0, -1}, {-1, 0}};
  matmul.m = 1;
  matmul.k = 2;
  matmul.n = 2;
  matmul.size = 2;
  Vec y(2);
  Exec(matmul, slots, constants, y.data());
  ExpectNear(y, ToVec({1 * 10 + 2 * 30, 1 * 20 + 2 * 40}));

  OnnxModel::Step sub;  // slot 0 as [2, 1] minus constant 0's first two as [1, 2] -> [2, 2]
  sub.kind = Kind::kBinary;
  sub.binary = onnx_graph::BinaryOp::kSub;
  sub.broadcast = onnx_graph::Broadcast::kIndexed;
  sub.in = {{0, -1}, {-1, 0}};
  sub.index_a = {0, 0, 1, 1};
  sub.index_b = {0, 1, 0, 1};
  sub.size = 4;
  Vec d(4);
  Exec(sub, slots, constants, d.data());
  ExpectNear(d, ToVec({1 - 10, 1 - 20, 2 - 10, 2 - 20}));

  OnnxModel::Step concat;  // constant 1, then slot 0
  concat.kind = Kind::kConcat;
  concat.in = {{-1, 1}, {0, -1}};
  concat.chunk = {1, 2};
  concat.size = 3;
  Vec z(3);
  Exec(concat, slots, constants, z.data());
  ExpectNear(z, ToVec({-1, 1, 2}));
}

TEST(OnnxExec, GemmWithAlphaBetaTransB) {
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

TEST(OnnxExec, GemmTransAAfterReshape) {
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

TEST(OnnxExec, MatMulThenAddBroadcastsTheBias) {
  const auto w = Rand(20, 7), b = Rand(5, 8), x = Rand(4, 9);
  OnnxBuilder m;
  m.Input("obs", {-1, 4}).Output("actions").Init("W", {4, 5}, w).Init("b", {5}, b);
  m.Node("MatMul", {"obs", "W"}, "h");
  m.Node("Add", {"h", "b"}, "actions");
  const Vec want = RowMajor(w, 4, 5).transpose() * ToVec(x) + ToVec(b);
  ExpectNear(Eval(m.Write("matmul.onnx"), ToVec(x)), want);
}

TEST(OnnxExec, ArithmeticBroadcastsRowsVectorsAndScalars) {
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

TEST(OnnxExec, OuterBroadcastAndFlatten) {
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

TEST(OnnxExec, Activations) {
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

}  // namespace
}  // namespace solobench::policy::testing
