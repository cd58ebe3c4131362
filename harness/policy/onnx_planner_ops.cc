// The per-operator half of OnnxPlanner (onnx_planner.h): each supported operator's attributes,
// shape checks and inferred output shape, and the step (or alias) it becomes.
#include "harness/policy/onnx_planner.h"

#include <onnx/onnx_pb.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "harness/policy/onnx_graph.h"

namespace solobench::policy {

using onnx_graph::BinaryOp;
using onnx_graph::Broadcast;
using onnx_graph::Kind;
using onnx_graph::NumElements;
using onnx_graph::Shape;
using onnx_graph::ShapeText;
using onnx_graph::UnaryOp;
using onnx_graph::Value;

void OnnxPlanner::Gemm(const NodeContext& c) {
  const Value& a = In(c, 0);
  const Value& b = In(c, 1);
  OnnxModel::Step s;
  s.kind = Kind::kMatMul;
  s.trans_a = IntAttr(c, "transA", 0) != 0;
  s.trans_b = IntAttr(c, "transB", 0) != 0;
  s.alpha = FloatAttr(c, "alpha", 1.0);
  const double beta = FloatAttr(c, "beta", 1.0);
  if (a.shape.size() != 2 || b.shape.size() != 2)
    Fail(c.who + ": expected A and B of rank 2, got " + ShapeText(a.shape) + " and " +
         ShapeText(b.shape));
  s.m = a.shape[s.trans_a ? 1 : 0];
  s.k = a.shape[s.trans_a ? 0 : 1];
  s.n = b.shape[s.trans_b ? 0 : 1];
  if (b.shape[s.trans_b ? 1 : 0] != s.k)
    Fail(c.who + ": A " + ShapeText(a.shape) + (s.trans_a ? "ᵀ" : "") + " and B " +
         ShapeText(b.shape) + (s.trans_b ? "ᵀ" : "") + " do not multiply");
  std::string detail = std::to_string(s.k) + " -> " + std::to_string(s.n);
  if (s.alpha != 1) detail += ", alpha=" + Num(s.alpha);
  if (beta != 1) detail += ", beta=" + Num(beta);
  const Shape shape{s.m, s.n};
  const Value* bias = c.in.size() > 2 ? c.in[2] : nullptr;
  if (!bias || beta == 0) {
    NodeContext product{c.node, c.who, {&a, &b}};
    return Emit(product, s, shape, detail);
  }
  // Y = product + beta · C, C broadcast to [m, n]: two steps under the node's output name.
  NodeContext product{c.node, c.who, {&a, &b}};
  Emit(product, s, shape, detail);
  m_.layers_.pop_back();
  const Value product_value = values_[c.node.output(0)];
  Value scaled_bias = *bias;
  if (beta != 1) {
    if (!bias->is_constant()) Fail(c.who + ": beta != 1 with a runtime C is not supported");
    scaled_bias.constant = AddConstant(beta * m_.constants_[bias->constant]);
  }
  NodeContext add{c.node, c.who, {&product_value, &scaled_bias}};
  BinaryStep(add, BinaryOp::kAdd, detail, /*unidirectional=*/true);
}

void OnnxPlanner::MatMul(const NodeContext& c) {
  const Value& a = In(c, 0);
  const Value& b = In(c, 1);
  if (a.shape.empty() || b.shape.empty() || b.shape.size() > 2)
    Fail(c.who + ": expected A of rank >= 1 and B of rank 1 or 2, got " + ShapeText(a.shape) +
         " and " + ShapeText(b.shape));
  OnnxModel::Step s;
  s.kind = Kind::kMatMul;
  s.k = a.shape.back();
  s.m = NumElements(a.shape) / std::max<int64_t>(s.k, 1);
  s.n = b.shape.size() == 2 ? b.shape[1] : 1;
  if (b.shape[0] != s.k)
    Fail(c.who + ": A " + ShapeText(a.shape) + " and B " + ShapeText(b.shape) + " do not multiply");
  Shape shape(a.shape.begin(), a.shape.end() - 1);
  if (b.shape.size() == 2) shape.push_back(s.n);
  Emit(c, s, shape, std::to_string(s.k) + " -> " + std::to_string(s.n));
}

void OnnxPlanner::Binary(const NodeContext& c, BinaryOp op) {
  const Value& a = In(c, 0);
  const Value& b = In(c, 1);
  std::string detail;
  if (a.is_constant() != b.is_constant())
    detail = "constant " + ShapeText(a.is_constant() ? a.shape : b.shape);
  BinaryStep(c, op, detail, false);
}

void OnnxPlanner::BinaryStep(const NodeContext& c, BinaryOp op, const std::string& detail,
                             bool unidirectional) {
  const Shape& sa = In(c, 0).shape;
  const Shape& sb = In(c, 1).shape;
  const size_t rank = std::max(sa.size(), sb.size());
  Shape out(rank), pa(rank, 1), pb(rank, 1);  // padded on the left
  std::copy(sa.begin(), sa.end(), pa.begin() + (rank - sa.size()));
  std::copy(sb.begin(), sb.end(), pb.begin() + (rank - sb.size()));
  for (size_t d = 0; d < rank; ++d) {
    if (pa[d] != pb[d] && pa[d] != 1 && pb[d] != 1)
      Fail(c.who + ": shapes " + ShapeText(sa) + " and " + ShapeText(sb) + " do not broadcast");
    out[d] = pa[d] == 1 ? pb[d] : pa[d];
  }
  if (unidirectional && out != pa)
    Fail(c.who + ": C " + ShapeText(sb) + " does not broadcast to " + ShapeText(sa));
  OnnxModel::Step s;
  s.kind = Kind::kBinary;
  s.binary = op;
  const int64_t na = NumElements(sa), nb = NumElements(sb), n = Elements(out, c.who);
  if (na == n && nb == n) {
    s.broadcast = Broadcast::kSame;
  } else if (na == 1 && nb == n) {
    s.broadcast = Broadcast::kAScalar;
    s.a_full = false;
  } else if (nb == 1 && na == n) {
    s.broadcast = Broadcast::kBScalar;
    s.b_full = false;
  } else {
    // general case: element index of each operand per output element
    s.broadcast = Broadcast::kIndexed;
    Hold(n);  // the two index arrays, as much memory as n values
    s.index_a.resize(n);
    s.index_b.resize(n);
    std::vector<int64_t> idx(rank, 0);
    for (int64_t i = 0; i < n; ++i) {
      int64_t ia = 0, ib = 0;
      for (size_t d = 0; d < rank; ++d) {
        ia = ia * pa[d] + (pa[d] == 1 ? 0 : idx[d]);
        ib = ib * pb[d] + (pb[d] == 1 ? 0 : idx[d]);
      }
      s.index_a[i] = static_cast<int>(ia);
      s.index_b[i] = static_cast<int>(ib);
      for (size_t d = rank; d-- > 0;) {
        if (++idx[d] < out[d]) break;
        idx[d] = 0;
      }
    }
  }
  Emit(c, s, out, detail);
}

void OnnxPlanner::Unary(const NodeContext& c, UnaryOp op, double alpha, const std::string& detail) {
  OnnxModel::Step s;
  s.kind = Kind::kUnary;
  s.unary = op;
  s.alpha = alpha;
  const Value& x = In(c, 0);
  NodeContext one{c.node, c.who, {&x}};
  Emit(one, s, x.shape, detail);
}

void OnnxPlanner::Clip(const NodeContext& c) {
  OnnxModel::Step s;
  s.kind = Kind::kUnary;
  s.unary = UnaryOp::kClip;
  if (m_.opset_ < 11) {
    s.lo = FloatAttr(c, "min", -std::numeric_limits<float>::max());
    s.hi = FloatAttr(c, "max", std::numeric_limits<float>::max());
  } else {
    auto bound = [&](size_t i, const char* what, double fallback) {
      if (i >= c.in.size() || !c.in[i]) return fallback;
      const Eigen::VectorXd& v = ConstIn(c, i, what);
      if (v.size() != 1) Fail(c.who + ": " + what + " must be a scalar");
      return v[0];
    };
    s.lo = bound(1, "min", -INFINITY);
    s.hi = bound(2, "max", INFINITY);
  }
  const Value& x = In(c, 0);
  NodeContext one{c.node, c.who, {&x}};
  Emit(one, s, x.shape, "[" + Num(s.lo) + ", " + Num(s.hi) + "]");
}

void OnnxPlanner::Constant(const NodeContext& c) {
  Value v;
  if (const auto* a = Attr(c, "value")) {
    v.shape.assign(a->t().dims().begin(), a->t().dims().end());
    v.constant = AddConstant(ReadTensor(a->t(), c.who));
  } else if (const auto* a = Attr(c, "value_float")) {
    v.constant = AddConstant(Eigen::VectorXd::Constant(1, a->f()));
  } else if (const auto* a = Attr(c, "value_int")) {
    v.constant = AddConstant(Eigen::VectorXd::Constant(1, static_cast<double>(a->i())));
  } else if (const auto* a = Attr(c, "value_floats")) {
    v.shape = {a->floats_size()};
    Eigen::VectorXd d(a->floats_size());
    for (int i = 0; i < d.size(); ++i) d[i] = a->floats(i);
    v.constant = AddConstant(d);
  } else if (const auto* a = Attr(c, "value_ints")) {
    v.shape = {a->ints_size()};
    Eigen::VectorXd d(a->ints_size());
    for (int i = 0; i < d.size(); ++i) d[i] = static_cast<double>(a->ints(i));
    v.constant = AddConstant(d);
  } else {
    Fail(c.who + ": expected a value, value_float(s) or value_int(s) attribute");
  }
  Bind(c, v, "", true);
}

void OnnxPlanner::Flatten(const NodeContext& c) {
  const Value& x = In(c, 0);
  const int64_t rank = static_cast<int64_t>(x.shape.size());
  int64_t axis = IntAttr(c, "axis", 1);
  if (axis < -rank || axis > rank) Fail(c.who + ": axis out of range");
  if (axis < 0) axis += rank;
  int64_t outer = 1;
  for (int64_t d = 0; d < axis; ++d) outer *= x.shape[d];
  Alias(c, x, {outer, NumElements(x.shape) / std::max<int64_t>(outer, 1)});
}

void OnnxPlanner::Reshape(const NodeContext& c) {
  const Value& x = In(c, 0);
  const Eigen::VectorXd& target = ConstIn(c, 1, "shape");
  const bool allow_zero = IntAttr(c, "allowzero", 0) != 0;
  Shape shape;
  int infer = -1;
  for (int i = 0; i < target.size(); ++i) {
    int64_t d = Whole(target[i], c.who, "shape value");
    if (d == 0 && !allow_zero) {
      if (i >= static_cast<int>(x.shape.size())) Fail(c.who + ": 0 copies a missing dimension");
      d = x.shape[i];
    }
    if (d == -1) {
      if (infer >= 0) Fail(c.who + ": more than one -1 in the shape");
      infer = i;
    } else if (d < 0) {
      Fail(c.who + ": negative dimension " + std::to_string(d));
    }
    shape.push_back(d);
  }
  Shape given = shape;  // the dimensions given, the one to infer as 1
  if (infer >= 0) given[infer] = 1;
  const int64_t known = Elements(given, c.who);
  if (infer >= 0) shape[infer] = known ? NumElements(x.shape) / known : 0;
  Alias(c, x, shape);
}

void OnnxPlanner::Concat(const NodeContext& c) {
  if (c.in.empty()) Fail(c.who + ": no inputs");
  const Shape& first = In(c, 0).shape;
  const int64_t rank = static_cast<int64_t>(first.size());
  int64_t axis = IntAttr(c, "axis", 0);
  if (axis < -rank || axis >= rank) Fail(c.who + ": axis out of range");
  if (axis < 0) axis += rank;
  OnnxModel::Step s;
  s.kind = Kind::kConcat;
  Shape out = first;
  out[axis] = 0;
  for (size_t i = 0; i < c.in.size(); ++i) {
    const Shape& si = In(c, i).shape;
    bool ok = static_cast<int64_t>(si.size()) == rank;
    for (int64_t d = 0; ok && d < rank; ++d) ok = d == axis || si[d] == first[d];
    if (!ok)
      Fail(c.who + ": input shapes " + ShapeText(first) + " and " + ShapeText(si) +
           " do not concatenate on axis " + std::to_string(axis));
    out[axis] += si[axis];
    int64_t chunk = 1;
    for (int64_t d = axis; d < rank; ++d) chunk *= si[d];
    s.chunk.push_back(chunk);
  }
  for (int64_t d = 0; d < axis; ++d) s.outer *= first[d];
  Emit(c, s, out, "axis=" + std::to_string(axis));
}

void OnnxPlanner::Unsqueeze(const NodeContext& c) {
  const Value& x = In(c, 0);
  const int64_t rank = static_cast<int64_t>(x.shape.size());
  const bool from_input = m_.opset_ >= 13;
  int64_t count = 0;
  if (from_input && c.in.size() > 1 && c.in[1]) count = ConstIn(c, 1, "axes").size();
  if (!from_input && Attr(c, "axes")) count = Attr(c, "axes")->ints_size();
  const std::vector<int64_t> axes = Axes(c, rank + count, from_input);
  std::set<int64_t> at(axes.begin(), axes.end());
  if (at.size() != axes.size() || axes.empty()) Fail(c.who + ": expected distinct axes");
  Shape shape;
  size_t next = 0;
  for (int64_t d = 0; d < rank + static_cast<int64_t>(axes.size()); ++d)
    shape.push_back(at.count(d) ? 1 : x.shape[next++]);
  Alias(c, x, shape);
}

void OnnxPlanner::Squeeze(const NodeContext& c) {
  const Value& x = In(c, 0);
  const int64_t rank = static_cast<int64_t>(x.shape.size());
  std::vector<int64_t> axes = Axes(c, rank, m_.opset_ >= 13);
  std::set<int64_t> at(axes.begin(), axes.end());
  Shape shape;
  for (int64_t d = 0; d < rank; ++d) {
    const bool drop = axes.empty() ? x.shape[d] == 1 : at.count(d) > 0;
    if (drop && x.shape[d] != 1)
      Fail(c.who + ": cannot squeeze axis " + std::to_string(d) + " of " + ShapeText(x.shape));
    if (!drop) shape.push_back(x.shape[d]);
  }
  Alias(c, x, shape);
}

namespace {

// Row-major strides of `shape`.
std::vector<int64_t> Strides(const Shape& shape) {
  std::vector<int64_t> st(shape.size(), 1);
  for (size_t d = shape.size(); d-- > 1;) st[d - 1] = st[d] * shape[d];
  return st;
}

// For each element of an output of `out_shape` (row-major), the input element `source` maps its
// multi-index to.
template <class F>
std::vector<int> Indexes(const Shape& out_shape, F source) {
  std::vector<int> index(static_cast<size_t>(NumElements(out_shape)));
  std::vector<int64_t> at(out_shape.size(), 0);
  for (size_t i = 0; i < index.size(); ++i) {
    index[i] = static_cast<int>(source(at));
    for (size_t d = out_shape.size(); d-- > 0;) {
      if (++at[d] < out_shape[d]) break;
      at[d] = 0;
    }
  }
  return index;
}

}  // namespace

void OnnxPlanner::GatherStep(const NodeContext& c, const Value& x, std::vector<int> index,
                             const Shape& shape, const std::string& detail, int output) {
  Hold(static_cast<int64_t>(index.size()));  // the index array
  OnnxModel::Step s;
  s.kind = Kind::kGather;
  s.index_a = std::move(index);
  NodeContext one{c.node, c.who, {&x}};
  Emit(one, s, shape, detail, output);
}

void OnnxPlanner::Slice(const NodeContext& c) {
  const Value& x = In(c, 0);
  const int64_t rank = static_cast<int64_t>(x.shape.size());
  std::vector<int64_t> starts, ends, axes, steps;
  // exporters write INT64_MAX (or MIN) for "to the end": beyond 2^53 a double holds it only
  // roughly, and any such bound clamps to the dimension anyway
  constexpr double kHuge = 4.0e18;
  auto ints = [&](size_t i, const char* what) {
    std::vector<int64_t> out;
    if (i < c.in.size() && c.in[i])
      for (double v : ConstIn(c, i, what))
        out.push_back(v >= kHuge    ? int64_t{1} << 60
                      : v <= -kHuge ? -(int64_t{1} << 60)
                                    : Whole(v, c.who, what));
    return out;
  };
  if (m_.opset_ < 10) {
    if (const auto* a = Attr(c, "starts")) starts.assign(a->ints().begin(), a->ints().end());
    if (const auto* a = Attr(c, "ends")) ends.assign(a->ints().begin(), a->ints().end());
    if (const auto* a = Attr(c, "axes")) axes.assign(a->ints().begin(), a->ints().end());
  } else {
    starts = ints(1, "starts");
    ends = ints(2, "ends");
    axes = ints(3, "axes");
    steps = ints(4, "steps");
  }
  if (starts.size() != ends.size() || starts.empty())
    Fail(c.who + ": expected as many starts as ends");
  if (axes.empty())
    for (size_t i = 0; i < starts.size(); ++i) axes.push_back(static_cast<int64_t>(i));
  if (steps.empty()) steps.assign(starts.size(), 1);
  if (axes.size() != starts.size() || steps.size() != starts.size())
    Fail(c.who + ": expected one axis and one step per start");
  std::vector<int64_t> first(rank, 0), step(rank, 1);
  Shape shape = x.shape;
  std::set<int64_t> seen;
  for (size_t i = 0; i < starts.size(); ++i) {
    int64_t a = axes[i];
    if (a < -rank || a >= rank) Fail(c.who + ": axis " + std::to_string(a) + " out of range");
    if (a < 0) a += rank;
    if (!seen.insert(a).second) Fail(c.who + ": axis " + std::to_string(a) + " given twice");
    const int64_t dim = x.shape[a], st = steps[i];
    if (st == 0) Fail(c.who + ": a step of 0");
    // the spec's clamping: negative positions count from the end; a positive step clamps to
    // [0, dim], a negative one to [-1, dim - 1]
    auto clamp = [&](int64_t v, bool end) {
      if (v < 0) v += dim;
      return st > 0 ? std::clamp<int64_t>(v, 0, dim)
                    : std::clamp<int64_t>(v, end ? -1 : 0, dim - 1);
    };
    const int64_t b = clamp(starts[i], false), e = clamp(ends[i], true);
    const int64_t n = st > 0 ? std::max<int64_t>(0, (e - b + st - 1) / st)
                             : std::max<int64_t>(0, (b - e - st - 1) / -st);
    first[a] = b;
    step[a] = st;
    shape[a] = n;
  }
  const std::vector<int64_t> in_strides = Strides(x.shape);
  std::vector<int> index = Indexes(shape, [&](const std::vector<int64_t>& at) {
    int64_t k = 0;
    for (int64_t d = 0; d < rank; ++d) k += (first[d] + at[d] * step[d]) * in_strides[d];
    return k;
  });
  GatherStep(c, x, std::move(index), shape, ShapeText(x.shape) + " -> " + ShapeText(shape));
}

void OnnxPlanner::Gather(const NodeContext& c) {
  const Value& x = In(c, 0);
  const Value& iv = In(c, 1);
  const Eigen::VectorXd& indices = ConstIn(c, 1, "indices");
  const int64_t rank = static_cast<int64_t>(x.shape.size());
  int64_t axis = IntAttr(c, "axis", 0);
  if (rank == 0 || axis < -rank || axis >= rank) Fail(c.who + ": axis out of range");
  if (axis < 0) axis += rank;
  const int64_t dim = x.shape[axis];
  std::vector<int64_t> idx;
  for (double v : indices) {
    int64_t k = Whole(v, c.who, "index");
    if (k < -dim || k >= dim)
      Fail(c.who + ": index " + std::to_string(k) + " out of range for axis of " +
           std::to_string(dim));
    idx.push_back(k < 0 ? k + dim : k);
  }
  Shape shape(x.shape.begin(), x.shape.begin() + axis);
  shape.insert(shape.end(), iv.shape.begin(), iv.shape.end());
  shape.insert(shape.end(), x.shape.begin() + axis + 1, x.shape.end());
  const std::vector<int64_t> in_strides = Strides(x.shape);
  const int64_t q = static_cast<int64_t>(iv.shape.size());
  const std::vector<int64_t> idx_strides = Strides(iv.shape);
  std::vector<int> index = Indexes(shape, [&](const std::vector<int64_t>& at) {
    int64_t k = 0, flat = 0;
    for (int64_t d = 0; d < axis; ++d) k += at[d] * in_strides[d];
    for (int64_t d = 0; d < q; ++d) flat += at[axis + d] * idx_strides[d];
    k += idx[flat] * in_strides[axis];
    for (int64_t d = axis + 1; d < rank; ++d) k += at[d + q - 1] * in_strides[d];
    return k;
  });
  GatherStep(c, x, std::move(index), shape, "axis=" + std::to_string(axis));
}

void OnnxPlanner::Split(const NodeContext& c) {
  const Value& x = In(c, 0);
  const int64_t rank = static_cast<int64_t>(x.shape.size());
  int64_t axis = IntAttr(c, "axis", 0);
  if (rank == 0 || axis < -rank || axis >= rank) Fail(c.who + ": axis out of range");
  if (axis < 0) axis += rank;
  const int outputs = c.node.output_size();
  std::vector<int64_t> sizes;
  if (m_.opset_ >= 13 && c.in.size() > 1 && c.in[1]) {
    for (double v : ConstIn(c, 1, "split")) sizes.push_back(Whole(v, c.who, "split"));
  } else if (const auto* a = Attr(c, "split")) {
    sizes.assign(a->ints().begin(), a->ints().end());
  } else {
    if (outputs < 1 || x.shape[axis] % outputs != 0)
      Fail(c.who + ": axis of " + std::to_string(x.shape[axis]) + " does not split into " +
           std::to_string(outputs) + " equal parts");
    sizes.assign(outputs, x.shape[axis] / outputs);
  }
  int64_t total = 0;
  for (int64_t n : sizes) {
    if (n < 0) Fail(c.who + ": a negative split size");
    total += n;
  }
  if (static_cast<int>(sizes.size()) != outputs || total != x.shape[axis])
    Fail(c.who + ": split sizes do not add up to the axis (" + std::to_string(x.shape[axis]) +
         ") or do not match the " + std::to_string(outputs) + " outputs");
  const std::vector<int64_t> in_strides = Strides(x.shape);
  int64_t offset = 0;
  for (int o = 0; o < outputs; ++o) {
    Shape shape = x.shape;
    shape[axis] = sizes[o];
    std::vector<int> index = Indexes(shape, [&](const std::vector<int64_t>& at) {
      int64_t k = 0;
      for (int64_t d = 0; d < rank; ++d) k += (at[d] + (d == axis ? offset : 0)) * in_strides[d];
      return k;
    });
    if (!c.node.output(o).empty())
      GatherStep(c, x, std::move(index), shape, "axis=" + std::to_string(axis), o);
    offset += sizes[o];
  }
}

void OnnxPlanner::Transpose(const NodeContext& c) {
  const Value& x = In(c, 0);
  const int64_t rank = static_cast<int64_t>(x.shape.size());
  std::vector<int64_t> perm;
  if (const auto* a = Attr(c, "perm")) perm.assign(a->ints().begin(), a->ints().end());
  if (perm.empty())
    for (int64_t d = rank; d-- > 0;) perm.push_back(d);
  std::vector<int64_t> sorted = perm;
  std::sort(sorted.begin(), sorted.end());
  for (int64_t d = 0; d < rank; ++d) {
    if (static_cast<int64_t>(sorted.size()) != rank || sorted[d] != d)
      Fail(c.who + ": perm is not a permutation of the " + std::to_string(rank) + " axes");
  }
  Shape shape;
  for (int64_t p : perm) shape.push_back(x.shape[p]);
  const std::vector<int64_t> in_strides = Strides(x.shape);
  std::vector<int> index = Indexes(shape, [&](const std::vector<int64_t>& at) {
    int64_t k = 0;
    for (int64_t d = 0; d < rank; ++d) k += at[d] * in_strides[perm[d]];
    return k;
  });
  GatherStep(c, x, std::move(index), shape, ShapeText(x.shape) + " -> " + ShapeText(shape));
}

void OnnxPlanner::Recurrent(const NodeContext& c, bool lstm) {
  const int64_t gates = lstm ? 4 : 3;
  const int64_t h = IntAttr(c, "hidden_size", 0);
  if (h <= 0) Fail(c.who + ": expected a hidden_size attribute > 0");
  if (const auto* a = Attr(c, "direction"); a && a->s() != "forward")
    Fail(c.who + ": direction " + a->s() + " is not supported (forward only)");
  if (Attr(c, "clip")) Fail(c.who + ": a cell clip is not supported");
  if (IntAttr(c, "layout", 0) != 0) Fail(c.who + ": layout 1 (batch first) is not supported");
  if (lstm && IntAttr(c, "input_forget", 0) != 0) Fail(c.who + ": input_forget is not supported");
  if (const auto* a = Attr(c, "activations")) {
    const std::vector<std::string> defaults =
        lstm ? std::vector<std::string>{"Sigmoid", "Tanh", "Tanh"}
             : std::vector<std::string>{"Sigmoid", "Tanh"};
    if (std::vector<std::string>(a->strings().begin(), a->strings().end()) != defaults)
      Fail(c.who + ": only the default activations are supported");
  }
  const Value& x = In(c, 0);
  const Value& w = In(c, 1);
  const Value& r = In(c, 2);
  auto optional = [&](size_t i) { return i < c.in.size() ? c.in[i] : nullptr; };
  if (x.shape.size() != 3 || x.shape[1] != 1)
    Fail(c.who + ": expected X of shape [seq, 1, input], got " + ShapeText(x.shape));
  const int64_t seq = x.shape[0], k = x.shape[2];
  if (w.shape != Shape{1, gates * h, k} || r.shape != Shape{1, gates * h, h})
    Fail(c.who + ": expected W " + ShapeText({1, gates * h, k}) + " and R " +
         ShapeText({1, gates * h, h}) + ", got " + ShapeText(w.shape) + " and " +
         ShapeText(r.shape));
  if (const Value* lens = optional(4)) {
    const Eigen::VectorXd& l = ConstIn(c, 4, "sequence_lens");
    if (l.size() != 1 || l[0] != static_cast<double>(seq))
      Fail(c.who + ": sequence_lens other than the whole sequence is not supported");
    (void)lens;
  }
  if (lstm && optional(7)) Fail(c.who + ": peepholes (P) are not supported");
  OnnxModel::Step s;
  s.kind = lstm ? Kind::kLstm : Kind::kGru;
  s.hidden = h;
  s.k = k;
  s.m = seq;
  s.linear_before_reset = !lstm && IntAttr(c, "linear_before_reset", 0) != 0;
  std::vector<const Value*> in = {&x, &w, &r};
  if (const Value* b = optional(3)) {
    if (b->shape != Shape{1, 2 * gates * h})
      Fail(c.who + ": expected B " + ShapeText({1, 2 * gates * h}) + ", got " +
           ShapeText(b->shape));
    s.rnn_bias = static_cast<int>(in.size());
    in.push_back(b);
  }
  const Shape state{1, 1, h};
  if (const Value* h0 = optional(5)) {
    if (NumElements(h0->shape) != h) Fail(c.who + ": expected initial_h of " + ShapeText(state));
    s.rnn_h0 = static_cast<int>(in.size());
    in.push_back(h0);
  }
  if (const Value* c0 = lstm ? optional(6) : nullptr) {
    if (NumElements(c0->shape) != h) Fail(c.who + ": expected initial_c of " + ShapeText(state));
    s.rnn_c0 = static_cast<int>(in.size());
    in.push_back(c0);
  }
  NodeContext all{c.node, c.who, in};
  const int64_t packed = seq * h + h + (lstm ? h : 0);
  const Value out = EmitValue(all, s, {packed});
  const std::string detail = std::to_string(k) + " -> " + std::to_string(h) +
                             (s.linear_before_reset ? ", linear_before_reset" : "");
  // Y [seq, 1, 1, h], Y_h and Y_c [1, 1, h]: slices of the packed result
  const std::vector<std::pair<int64_t, Shape>> outputs = {
      {0, {seq, 1, 1, h}}, {seq * h, state}, {seq * h + h, state}};
  for (int o = 0; o < c.node.output_size() && o < (lstm ? 3 : 2); ++o) {
    if (c.node.output(o).empty()) continue;
    const auto& [offset, shape] = outputs[o];
    std::vector<int> index(static_cast<size_t>(NumElements(shape)));
    for (size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int>(offset + i);
    GatherStep(c, out, std::move(index), shape, detail, o);
  }
}

}  // namespace solobench::policy
