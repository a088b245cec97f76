// torch.save (PyTorch >= 1.6) zip checkpoints: data.pkl's state dict plus the data/<key> storage
// records, turned into dense tensors (docs/checkpoint-formats.md sections 2-4).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tools/export/checkpoint/tensor.h"

namespace flipnet::tools {

// Reads a state dict (dict or OrderedDict of tensors / Parameters) from the zip in `bytes`;
// `display_name` starts every message. Refuses, with a message saying what to do instead:
// TorchScript archives, whole-module pickles (torch.save(model)), byteorder 'big', unknown
// .format_version, GLOBALs outside the whitelist, negative strides, views outside their storage,
// storages whose record size is not numel x element size, and non-tensor values. Nested dicts
// are refused rather than flattened (a training checkpoint's {'model': ..., 'optimizer': ...}
// also holds non-tensors; the user picks the state dict).
TensorMap read_torch_zip(const std::vector<uint8_t>& bytes, const std::string& display_name);

}  // namespace flipnet::tools
