// The arguments of torch's own pickled calls, checked without calling anything: the storage
// persistent id ('storage', torch.<Name>Storage, key, location, numel) and
// _rebuild_tensor_v2(storage, offset, size, stride, requires_grad, hooks[, metadata]).
#pragma once

#include <string>

#include "tools/export/checkpoint/pickle_machine.h"

namespace flipnet::tools {

// Each fills `out` and returns "", or returns what is wrong (the unpickler adds the offset).
std::string read_storage_id(const PickleValue& pid, StorageRef* out);
std::string read_tensor_args(const PickleValue& args, TensorRef* out);  // not pickle_offset

}  // namespace flipnet::tools
