// OnnxPlanner's per-operator planning (onnx_planner_ops.cc): attributes and constant inputs that
// moved between opsets, and the shape operators.
#include "harness/policy/onnx_planner.h"

#include <gtest/gtest.h>

#include "tests/harness/policy/onnx_builder.h"
#include "tests/harness/policy/onnx_test_util.h"

namespace solobench::policy::testing {
namespace {

TEST(OnnxPlannerOps, ClipBoundsAsAttributesBeforeOpset11AndInputsFrom11) {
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

TEST(OnnxPlannerOps, ShapeOpsConstantAndConcat) {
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

}  // namespace
}  // namespace solobench::policy::testing
