// OnnxPlanner's per-operator planning (onnx_planner_ops.cc): attributes and constant inputs that
// moved between opsets, and the shape operators.
#include "harness/policy/onnx_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>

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

// Slice per the spec: negative positions count from the end, ends beyond the axis clamp (the
// INT64_MAX exporters write), negative steps walk backwards; attributes before opset 10.
TEST(OnnxPlannerOps, SliceClampsAndSteps) {
  const Vec x = ToVec({0, 1, 2, 3, 4, 5, 6, 7});
  OnnxBuilder m(11);
  m.Input("obs", {1, 8}).Output("actions");
  m.InitInt64("s", {-2}).InitInt64("e", {INT64_MAX}).InitInt64("ax", {1});
  m.Node("Slice", {"obs", "s", "e", "ax"}, "tail");  // [6, 7]
  m.InitInt64("s2", {6}).InitInt64("e2", {-9}).InitInt64("st2", {-3});
  m.Node("Slice", {"obs", "s2", "e2", "ax", "st2"}, "back");  // [6, 3, 0]
  OnnxBuilder::AttrI(m.Node("Concat", {"tail", "back"}, "actions"), "axis", 1);
  ExpectNear(Eval(m.Write("slice11.onnx"), x), ToVec({6, 7, 6, 3, 0}));

  OnnxBuilder old(9);
  old.Input("obs", {1, 8}).Output("actions");
  auto& n = old.Node("Slice", {"obs"}, "actions");
  OnnxBuilder::AttrInts(n, "starts", {1});
  OnnxBuilder::AttrInts(n, "ends", {4});
  OnnxBuilder::AttrInts(n, "axes", {1});
  ExpectNear(Eval(old.Write("slice9.onnx"), x), ToVec({1, 2, 3}));
}

// Gather takes constant indices of any shape (negative ones from the end); Transpose permutes.
TEST(OnnxPlannerOps, GatherAndTranspose) {
  const Vec x = ToVec({0, 1, 2, 3, 4, 5});
  OnnxBuilder m(11);
  m.Input("obs", {1, 6}).Output("actions").InitInt64("shape", {2, 3});
  m.Node("Reshape", {"obs", "shape"}, "m23");  // [[0 1 2] [3 4 5]]
  m.InitInt64("idx", {2, -3, 1});
  OnnxBuilder::AttrI(m.Node("Gather", {"m23", "idx"}, "g"), "axis", 1);  // [[2 0 1] [5 3 4]]
  m.Node("Transpose", {"g"}, "t");                                       // [[2 5] [0 3] [1 4]]
  m.InitInt64("flat", {1, -1});
  m.Node("Reshape", {"t", "flat"}, "actions");
  ExpectNear(Eval(m.Write("gather.onnx"), x), ToVec({2, 5, 0, 3, 1, 4}));
}

// Split into given sizes (an attribute before opset 13, an input from 13) or equal parts.
TEST(OnnxPlannerOps, SplitGivesEveryOutput) {
  const Vec x = ToVec({0, 1, 2, 3, 4, 5});
  for (int opset : {11, 13}) {
    OnnxBuilder m(opset);
    m.Input("obs", {1, 6}).Output("actions");
    std::vector<std::string> in = {"obs"};
    if (opset >= 13) {
      m.InitInt64("sizes", {1, 2, 3});
      in.push_back("sizes");
    }
    auto& n = m.Node("Split", in, "a");
    n.add_output("b");
    n.add_output("c");
    OnnxBuilder::AttrI(n, "axis", 1);
    if (opset < 13) OnnxBuilder::AttrInts(n, "split", {1, 2, 3});
    OnnxBuilder::AttrI(m.Node("Concat", {"c", "a", "b"}, "actions"), "axis", 1);
    ExpectNear(Eval(m.Write("split" + std::to_string(opset) + ".onnx"), x),
               ToVec({3, 4, 5, 0, 1, 2}));
  }
  OnnxBuilder eq(11);
  eq.Input("obs", {1, 6}).Output("actions");
  auto& n = eq.Node("Split", {"obs"}, "a");
  n.add_output("b");
  OnnxBuilder::AttrI(n, "axis", 1);
  eq.Node("Sub", {"b", "a"}, "actions");
  ExpectNear(Eval(eq.Write("split_eq.onnx"), x), ToVec({3, 3, 3}));
}

// The element-wise operators the rsl_rl 3.x heads use, evaluated at runtime, and Max / Min.
TEST(OnnxPlannerOps, ElementWiseOperatorsFollowTheirDefinitions) {
  const Vec x = ToVec({-40, -1.5, 0, 0.5, 2, 40});
  const std::vector<std::pair<std::string, std::function<double(double)>>> ops = {
      {"Softplus", [](double v) { return std::log1p(std::exp(-std::abs(v))) + std::max(v, 0.0); }},
      {"Exp", [](double v) { return std::exp(v); }},
      {"Neg", [](double v) { return -v; }},
      {"Abs", [](double v) { return std::abs(v); }}};
  for (const auto& [op, f] : ops) {
    OnnxBuilder m(11);
    m.Input("obs", {1, 6}).Output("actions");
    m.Node(op, {"obs"}, "actions");
    Vec want(6);
    for (int i = 0; i < 6; ++i) want[i] = f(x[i]);
    SCOPED_TRACE(op);
    ExpectNear(Eval(m.Write(op + ".onnx"), x), want, 1e-12 * want.cwiseAbs().maxCoeff());
  }
  EXPECT_NEAR(Eval(
                  [] {
                    OnnxBuilder m(11);
                    m.Input("obs", {1, 6}).Output("actions");
                    m.Node("Softplus", {"obs"}, "actions");
                    return m.Write("softplus_big.onnx");
                  }(),
                  x)[5],
              40.0, 1e-12);  // no overflow: log(1 + e^40) = 40 + 4e-18
  const Vec pos = ToVec({0.25, 1, 4, 9, 16, 100});
  for (const auto& [op, f] : std::vector<std::pair<std::string, std::function<double(double)>>>{
           {"Log", [](double v) { return std::log(v); }},
           {"Sqrt", [](double v) { return std::sqrt(v); }}}) {
    OnnxBuilder m(11);
    m.Input("obs", {1, 6}).Output("actions");
    m.Node(op, {"obs"}, "actions");
    Vec want(6);
    for (int i = 0; i < 6; ++i) want[i] = f(pos[i]);
    ExpectNear(Eval(m.Write(op + ".onnx"), pos), want, 1e-12);
  }
  OnnxBuilder mm(11);
  mm.Input("obs", {1, 6}).Output("actions").Init("lo", {1}, {-1.0}).Init("hi", {1}, {1.0});
  mm.Node("Max", {"obs", "lo"}, "up");
  mm.Node("Min", {"up", "hi"}, "actions");
  ExpectNear(Eval(mm.Write("maxmin.onnx"), x), ToVec({-1, -1, 0, 0.5, 1, 1}));
}

double Sig(double v) { return 1.0 / (1.0 + std::exp(-v)); }

// One step of the ONNX spec's LSTM (gates i, o, f, c) and GRU (z, r, h), written out here.
Vec SpecLstm(const Mat& W, const Mat& R, const Vec& Wb, const Vec& Rb, const Vec& x, const Vec& h0,
             const Vec& c0, Vec* c_out) {
  const int h = static_cast<int>(h0.size());
  const Vec g = W * x + R * h0 + Wb + Rb;
  Vec hn(h), cn(h);
  for (int j = 0; j < h; ++j) {
    cn[j] = Sig(g[2 * h + j]) * c0[j] + Sig(g[j]) * std::tanh(g[3 * h + j]);
    hn[j] = Sig(g[h + j]) * std::tanh(cn[j]);
  }
  *c_out = cn;
  return hn;
}

Vec SpecGru(const Mat& W, const Mat& R, const Vec& Wb, const Vec& Rb, const Vec& x, const Vec& h0,
            bool linear_before_reset) {
  const int h = static_cast<int>(h0.size());
  Vec out(h);
  const Vec xw = W * x + Wb;
  Vec z(h), r(h);
  for (int j = 0; j < h; ++j) {
    z[j] = Sig(xw[j] + R.row(j).dot(h0) + Rb[j]);
    r[j] = Sig(xw[h + j] + R.row(h + j).dot(h0) + Rb[h + j]);
  }
  for (int j = 0; j < h; ++j) {
    const double pre =
        linear_before_reset
            ? xw[2 * h + j] + r[j] * (R.row(2 * h + j).dot(h0) + Rb[2 * h + j])
            : xw[2 * h + j] + R.row(2 * h + j).dot(r.cwiseProduct(h0)) + Rb[2 * h + j];
    out[j] = (1 - z[j]) * std::tanh(pre) + z[j] * h0[j];
  }
  return out;
}

// LSTM and GRU with bias and initial states given, one step of batch 1: Y_h (and Y_c) as the
// spec's equations give them.
TEST(OnnxPlannerOps, LstmAndGruFollowTheSpec) {
  const int k = 3, h = 2;
  const Vec x = ToVec({0.3, -0.7, 1.1});
  const Vec h0 = ToVec({0.2, -0.4}), c0 = ToVec({-0.5, 0.6});
  for (const std::string op : {"LSTM", "GRU", "GRU-lbr"}) {
    SCOPED_TRACE(op);
    const bool lstm = op == "LSTM";
    const int G = lstm ? 4 : 3;
    const auto w = Rand(G * h * k, 11), r = Rand(G * h * h, 12), b = Rand(2 * G * h, 13);
    OnnxBuilder m(11);
    m.Input("obs", {1, k}).Output("actions");
    m.Init("W", {1, G * h, k}, w).Init("R", {1, G * h, h}, r).Init("B", {1, 2 * G * h}, b);
    m.Init("h0", {1, 1, h}, {h0[0], h0[1]}).Init("c0", {1, 1, h}, {c0[0], c0[1]});
    OnnxBuilder::AttrInts(m.Node("Unsqueeze", {"obs"}, "x3"), "axes", {0});  // [1, 1, k]
    std::vector<std::string> in = {"x3", "W", "R", "B", "", "h0"};
    if (lstm) in.push_back("c0");
    auto& n = m.Node(lstm ? "LSTM" : "GRU", in, "Y");
    n.add_output("Y_h");
    if (lstm) n.add_output("Y_c");
    OnnxBuilder::AttrI(n, "hidden_size", h);
    if (op == "GRU-lbr") OnnxBuilder::AttrI(n, "linear_before_reset", 1);
    if (lstm) {
      OnnxBuilder::AttrI(m.Node("Concat", {"Y_h", "Y_c"}, "both"), "axis", 2);
      m.Node("Flatten", {"both"}, "actions");
    } else {
      m.Node("Flatten", {"Y_h"}, "actions");
    }
    auto f = [](const std::vector<double>& v) {  // the stored float32 values
      std::vector<double> out;
      for (double d : v) out.push_back(static_cast<float>(d));
      return out;
    };
    const Mat W = RowMajor(f(w), G * h, k), R = RowMajor(f(r), G * h, h);
    const Vec B = ToVec(f(b)), Wb = B.head(G * h), Rb = B.tail(G * h);
    Vec want;
    if (lstm) {
      Vec c1;
      const Vec h1 =
          SpecLstm(W, R, Wb, Rb, x, ToVec(f({h0[0], h0[1]})), ToVec(f({c0[0], c0[1]})), &c1);
      want = ToVec({h1[0], h1[1], c1[0], c1[1]});
    } else {
      want = SpecGru(W, R, Wb, Rb, x, ToVec(f({h0[0], h0[1]})), op == "GRU-lbr");
    }
    ExpectNear(Eval(m.Write(op + ".onnx"), x), want, 1e-12);
  }
}

// What the recurrent planner refuses, naming the node.
TEST(OnnxPlannerOps, RecurrentOptionsOutsideTheSubsetAreRefused) {
  auto model = [](const std::function<void(onnx::NodeProto&)>& edit) {
    OnnxBuilder m(11);
    m.Input("obs", {1, 3}).Output("actions");
    m.Init("W", {1, 8, 3}, Rand(24, 1)).Init("R", {1, 8, 4}, Rand(32, 2));
    OnnxBuilder::AttrInts(m.Node("Unsqueeze", {"obs"}, "x3"), "axes", {0});
    auto& n = m.Node("LSTM", {"x3", "W", "R"}, "Y");
    n.add_output("actions");
    OnnxBuilder::AttrI(n, "hidden_size", 2);
    edit(n);
    return m;
  };
  auto error = [&](const std::function<void(onnx::NodeProto&)>& edit, const std::string& name) {
    try {
      OnnxModel::Load(model(edit).Write(name), 3);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error([](auto& n) { OnnxBuilder::AttrF(n, "clip", 3.0f); }, "clip.onnx")
                .find("(LSTM): a cell clip is not supported"),
            std::string::npos);
  EXPECT_NE(error([](auto& n) { OnnxBuilder::AttrI(n, "layout", 1); }, "layout.onnx")
                .find("layout 1 (batch first) is not supported"),
            std::string::npos);
  EXPECT_NE(error(
                [](auto& n) {
                  auto* a = n.add_attribute();
                  a->set_name("direction");
                  a->set_type(onnx::AttributeProto::STRING);
                  a->set_s("bidirectional");
                },
                "bidi.onnx")
                .find("direction bidirectional is not supported (forward only)"),
            std::string::npos);
}
}  // namespace
}  // namespace solobench::policy::testing
