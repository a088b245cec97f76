#include "runtime/dense_layer.h"

#include <Eigen/Core>

#include "runtime/activation.h"

namespace flipnet {
namespace {
using MatrixView =
    Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using ConstVector = Eigen::Map<const Eigen::VectorXf>;
using Vector = Eigen::Map<Eigen::VectorXf>;
}  // namespace

void DenseLayer::affine(const float* in, float* pre) const {
  const MatrixView w(weight, outputs, inputs);
  Vector out(pre, outputs);
  // noalias: the product writes straight into `pre`, no temporary, no allocation.
  out.noalias() = w * ConstVector(in, inputs);
  out += ConstVector(bias, outputs);
}

void DenseLayer::forward(const float* in, float* out) const {
  affine(in, out);
  apply_activation(activation, out, outputs);
}

void DenseLayer::transpose_multiply(const float* row, float* result) const {
  const MatrixView w(weight, outputs, inputs);
  Vector(result, inputs).noalias() = w.transpose() * ConstVector(row, outputs);
}

}  // namespace flipnet
