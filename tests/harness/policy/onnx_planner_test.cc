// OnnxPlanner's graph-level planning (onnx_planner.cc): tensor data, the runtime input, folding,
// and the load errors that name the file and the node.
#include "harness/policy/onnx_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "harness/policy/onnx_model.h"
#include "tests/harness/policy/onnx_builder.h"
#include "tests/harness/policy/onnx_test_util.h"

namespace solobench::policy::testing {
namespace {

TEST(OnnxPlanner, InitializersInEveryStorage) {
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

TEST(OnnxPlanner, UnsupportedOpNamesTheNodeAndTheOp) {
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

TEST(OnnxPlanner, InputWidthMustMatchTheObservation) {
  OnnxBuilder m;
  m.Input("obs", {1, 30}).Output("actions");
  m.Node("Relu", {"obs"}, "actions");
  const auto path = m.Write("width.onnx");
  EXPECT_EQ(ErrorOf(path, 33),
            path.string() + ": input 'obs' has width 30, the observation has 33");
  EXPECT_EQ(OnnxModel::Load(path, 30)->input_width(), 30);
}

TEST(OnnxPlanner, ShapeMismatchesAreLoadErrors) {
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

// A node whose inputs are all constant runs once at load, and the model keeps only its result.
TEST(OnnxPlanner, NodesWithOnlyConstantInputsAreFolded) {
  const auto x = Rand(3, 18), a = Rand(3, 19), b = Rand(3, 20);
  OnnxBuilder m;
  m.Input("obs", {1, 3}).Output("actions").Init("a", {3}, a).Init("b", {1, 3}, b);
  m.Node("Mul", {"a", "b"}, "ab");
  m.Node("Relu", {"ab"}, "r");
  m.Node("Add", {"obs", "r"}, "actions");
  const auto model = OnnxModel::Load(m.Write("folded.onnx"));
  ASSERT_EQ(model->layers().size(), 3u);
  EXPECT_TRUE(model->layers()[0].folded);
  EXPECT_TRUE(model->layers()[1].folded);
  EXPECT_FALSE(model->layers()[2].folded);
  EXPECT_EQ(model->layers()[1].output_shape, (std::vector<int64_t>{1, 3}));
  auto ws = model->NewWorkspace();
  Vec y;
  model->Evaluate(ws, ToVec(x), &y);
  Vec want(3);
  for (int i = 0; i < 3; ++i) want[i] = x[i] + std::max(a[i] * b[i], 0.0);
  ExpectNear(y, want);
}

// Dims that ask for more values than the bound are refused before anything is allocated or
// multiplied, even where their product overflows int64_t.
TEST(OnnxPlanner, TensorsOfTooManyValuesAreRefusedBeforeTheyAreAllocated) {
  for (const std::vector<int64_t>& dims :
       {std::vector<int64_t>{int64_t{1} << 40}, {int64_t{1} << 32, int64_t{1} << 32, 8}}) {
    OnnxBuilder m;
    m.Input("obs", {1, 4}).Output("actions").Init("W", dims, {}, Storage::kFloatData);
    m.Node("Add", {"obs", "W"}, "actions");
    const std::string e = ErrorOf(m.Write("huge.onnx"));
    EXPECT_NE(e.find("initializer 'W': shape [" + std::to_string(dims[0])), std::string::npos) << e;
    EXPECT_NE(e.find("holds more than 8388608 values"), std::string::npos) << e;
  }
}

// A few kilobytes of constants can broadcast to more values, or multiply to more work, than a
// policy needs; both are load errors naming the node.
TEST(OnnxPlanner, BroadcastsAndProductsBeyondTheBoundsAreRefused) {
  OnnxBuilder wide;
  wide.Input("obs", {1, 4}).Output("actions");
  wide.Init("a", {4096, 1}, std::vector<double>(4096, 0.5));
  wide.Init("b", {1, 4096}, std::vector<double>(4096, 0.25));
  wide.Node("Add", {"a", "b"}, "ab", "outer");
  wide.Node("Add", {"obs", "ab"}, "actions");
  const std::string e = ErrorOf(wide.Write("wide.onnx"));
  EXPECT_NE(e.find("node 'outer' (Add): shape [4096, 4096] holds more than"), std::string::npos)
      << e;

  OnnxBuilder work;
  work.Input("obs", {1, 4}).Output("actions");
  work.Init("a", {1024, 1}, std::vector<double>(1024, 0.5));
  work.Init("b", {1, 1024}, std::vector<double>(1024, 0.25));
  work.Node("Add", {"a", "b"}, "ab");  // 1024 x 1024 values: within the bound
  work.Node("MatMul", {"ab", "ab"}, "square", "square");
  work.Node("Add", {"obs", "square"}, "actions");
  const std::string e2 = ErrorOf(work.Write("work.onnx"));
  EXPECT_NE(e2.find("node 'square' (MatMul): the model needs more than 67108864 multiply-adds"),
            std::string::npos)
      << e2;
}

TEST(OnnxPlanner, AShapeThatIsNotWholeNumbersIsRefused) {
  OnnxBuilder m;
  m.Input("obs", {1, 4}).Output("actions");
  m.Init("shape", {2}, {std::nan(""), 4}, Storage::kDoubleData);
  m.Node("Reshape", {"obs", "shape"}, "actions", "r");
  const std::string e = ErrorOf(m.Write("nan_shape.onnx"));
  EXPECT_NE(e.find("node 'r' (Reshape): shape value nan is not a whole number"), std::string::npos)
      << e;
}

// A tensor of no values has no buffer; evaluating a model whose output is one copies nothing.
TEST(OnnxPlanner, AnEmptyOutputEvaluatesToNoValues) {
  OnnxBuilder m;
  m.Input("obs", {1, 4}).Output("actions").Init("none", {0}, {}, Storage::kFloatData);
  m.Node("Identity", {"none"}, "actions");
  EXPECT_EQ(Eval(m.Write("empty.onnx"), Vec::Zero(4)).size(), 0);
}

}  // namespace
}  // namespace solobench::policy::testing
