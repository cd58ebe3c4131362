// Test helper: builds small ONNX models through the protobuf API and writes them to a temp file.
#pragma once

#include <onnx/onnx_pb.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace solobench::policy::testing {

class OnnxBuilder {
 public:
  explicit OnnxBuilder(int64_t opset = 11) {
    model_.set_ir_version(7);
    model_.set_producer_name("solobench-test");
    auto* op = model_.add_opset_import();
    op->set_domain("");
    op->set_version(opset);
    g_ = model_.mutable_graph();
    g_->set_name("test");
  }

  // Graph input of element type float; -1 writes a symbolic dimension.
  OnnxBuilder& Input(const std::string& name, const std::vector<int64_t>& dims) {
    auto* in = g_->add_input();
    in->set_name(name);
    auto* t = in->mutable_type()->mutable_tensor_type();
    t->set_elem_type(onnx::TensorProto::FLOAT);
    for (int64_t d : dims) {
      auto* dim = t->mutable_shape()->add_dim();
      if (d < 0)
        dim->set_dim_param("batch");
      else
        dim->set_dim_value(d);
    }
    return *this;
  }

  OnnxBuilder& Output(const std::string& name) {
    auto* out = g_->add_output();
    out->set_name(name);
    out->mutable_type()->mutable_tensor_type()->set_elem_type(onnx::TensorProto::FLOAT);
    return *this;
  }

  enum class Storage { kFloatData, kFloatRaw, kDoubleData, kDoubleRaw };

  static void Fill(onnx::TensorProto* t, const std::vector<int64_t>& dims,
                   const std::vector<double>& values, Storage storage) {
    for (int64_t d : dims) t->add_dims(d);
    const bool is_float = storage == Storage::kFloatData || storage == Storage::kFloatRaw;
    t->set_data_type(is_float ? onnx::TensorProto::FLOAT : onnx::TensorProto::DOUBLE);
    std::string raw;
    for (double v : values) {
      if (storage == Storage::kFloatData) t->add_float_data(static_cast<float>(v));
      if (storage == Storage::kDoubleData) t->add_double_data(v);
      if (storage == Storage::kFloatRaw) {
        const float f = static_cast<float>(v);
        raw.append(reinterpret_cast<const char*>(&f), sizeof f);
      }
      if (storage == Storage::kDoubleRaw) raw.append(reinterpret_cast<const char*>(&v), sizeof v);
    }
    if (storage == Storage::kFloatRaw || storage == Storage::kDoubleRaw) t->set_raw_data(raw);
  }

  OnnxBuilder& Init(const std::string& name, const std::vector<int64_t>& dims,
                    const std::vector<double>& values, Storage storage = Storage::kFloatRaw) {
    auto* t = g_->add_initializer();
    t->set_name(name);
    Fill(t, dims, values, storage);
    return *this;
  }

  OnnxBuilder& InitInt64(const std::string& name, const std::vector<int64_t>& values) {
    auto* t = g_->add_initializer();
    t->set_name(name);
    t->add_dims(static_cast<int64_t>(values.size()));
    t->set_data_type(onnx::TensorProto::INT64);
    for (int64_t v : values) t->add_int64_data(v);
    return *this;
  }

  onnx::NodeProto& Node(const std::string& op, const std::vector<std::string>& inputs,
                        const std::string& output, const std::string& name = "") {
    auto* n = g_->add_node();
    n->set_op_type(op);
    n->set_name(name.empty() ? output + "_node" : name);
    for (const auto& i : inputs) n->add_input(i);
    n->add_output(output);
    return *n;
  }

  static void AttrF(onnx::NodeProto& n, const std::string& name, float v) {
    auto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::FLOAT);
    a->set_f(v);
  }
  static void AttrI(onnx::NodeProto& n, const std::string& name, int64_t v) {
    auto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INT);
    a->set_i(v);
  }
  static void AttrInts(onnx::NodeProto& n, const std::string& name, const std::vector<int64_t>& v) {
    auto* a = n.add_attribute();
    a->set_name(name);
    a->set_type(onnx::AttributeProto::INTS);
    for (int64_t x : v) a->add_ints(x);
  }

  onnx::ModelProto& proto() { return model_; }

  // Writes the model to a fresh file under the test temp folder and returns its path.
  std::filesystem::path Write(const std::string& file_name) const {
    const std::filesystem::path dir =
        std::filesystem::path(::testing::TempDir()) / "solobench_policy_tests";
    std::filesystem::create_directories(dir);
    const auto path = dir / file_name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    model_.SerializeToOstream(&out);
    return path;
  }

 private:
  onnx::ModelProto model_;
  onnx::GraphProto* g_ = nullptr;
};

}  // namespace solobench::policy::testing
