// Test helpers shared by the ONNX test files: float-exact random values, row-major matrices, and
// loading a model to evaluate it or to get its load error. Those test files put their tests in
// this namespace too, so that the helpers, OnnxBuilder and the aliases below read unqualified.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <exception>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "harness/policy/onnx_model.h"
#include "tests/harness/policy/onnx_builder.h"

namespace solobench::policy::testing {

using Storage = OnnxBuilder::Storage;
using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

// Values in [-1, 1] that survive a round trip through float, so that stored weights are exact.
inline std::vector<double> Rand(int n, unsigned seed, double scale = 1.0) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> v(n);
  for (double& x : v) x = static_cast<float>(scale * u(gen));
  return v;
}

// Row-major rows x cols from a flat list, as ONNX stores it.
inline Mat RowMajor(const std::vector<double>& v, int rows, int cols) {
  Mat m(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) m(r, c) = v[r * cols + c];
  return m;
}

inline Vec ToVec(const std::vector<double>& v) { return Eigen::Map<const Vec>(v.data(), v.size()); }

inline Vec Eval(const std::filesystem::path& file, const Vec& x, int width = -1) {
  const auto model = OnnxModel::Load(file, width);
  auto ws = model->NewWorkspace();
  Vec y;
  model->Evaluate(ws, x, &y);
  return y;
}

inline void ExpectNear(const Vec& got, const Vec& want, double tol = 1e-6) {
  ASSERT_EQ(got.size(), want.size());
  for (int i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << "element " << i;
}

inline std::string ErrorOf(const std::filesystem::path& file, int width = -1) {
  try {
    OnnxModel::Load(file, width);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace solobench::policy::testing
