#include "runtime/dense_layer.h"

#include <Eigen/Core>

#include "runtime/activation.h"

namespace flipnet {
namespace {
using MatrixView =
    Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;
using ConstVector = Eigen::Map<const Eigen::VectorXf>;
using Vector = Eigen::Map<Eigen::VectorXf>;  // transpose_multiply (LipsNet's Jacobian)
}  // namespace

void DenseLayer::affine(const float* in, float* pre) const {
  const kernels::KernelSet& k = kernel_set();
  k.matrix_vector(weight, bias, outputs, inputs, in, pre);
}

void DenseLayer::forward(const float* in, float* out) const {
  const kernels::KernelSet& k = kernel_set();
  k.matrix_vector(weight, bias, outputs, inputs, in, out);
  if (activation == blob::Activation::kGelu) {
    k.gelu(out, outputs);  // vectorized; apply_activation's is the scalar reference
  } else {
    apply_activation(activation, out, outputs);
  }
}

void DenseLayer::transpose_multiply(const float* row, float* result) const {
  const MatrixView w(weight, outputs, inputs);
  Vector(result, inputs).noalias() = w.transpose() * ConstVector(row, outputs);
}

}  // namespace flipnet
