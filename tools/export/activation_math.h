// The activations of docs/policy-semantics.md section 6 and their derivatives, in double, as
// PyTorch defines them (ReLU'(0) = 0, LeakyReLU slope 0.01, ELU alpha 1, exact erf GELU,
// Softplus beta 1 with the identity above 20). For the reference policy only.
#pragma once

#include "runtime/blob_format.h"

namespace flipnet::tools {

double activate(blob::Activation activation, double x);
double activation_derivative(blob::Activation activation, double x);

}  // namespace flipnet::tools
