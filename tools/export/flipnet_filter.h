// FlipNet's filter stage from its keys: filter_kernel (2-D (L, D//2+1, 2) or 1-D (L//2+1, D, 2),
// last axis (re, im)), the window length L, and the optional norm_layer.* before a 2-D filter
// (running_mean present: BatchNorm1d, else LayerNorm). Shapes that fit both transforms, or a 1-D
// kernel whose row count fits two window lengths, need --fft / --obs-len.
#pragma once

#include <string>

#include "tools/export/checkpoint/tensor.h"
#include "tools/export/export_options.h"
#include "tools/export/model_spec.h"

namespace flipnet::tools {

// Fills spec->filter, kernel*, obs_len and norm* for a FlipNet at `prefix` whose MLP takes
// `obs_dim` inputs. Throws ToolError on shapes that do not fit, ambiguity, or flag conflicts.
void read_flipnet_filter(const TensorMap& tensors, const std::string& prefix, uint32_t obs_dim,
                         const ExportOptions& options, ModelSpec* spec);

}  // namespace flipnet::tools
