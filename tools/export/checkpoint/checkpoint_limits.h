// Bounds every checkpoint reader applies to the state dict it returns, checked before a tensor is
// densified: how many tensors, how many elements in all, how long a name. A hostile file can
// declare far more than it pays for in bytes (stride-0 views, shared pickle strings), so the
// bounds are on what would be built, not on the file size alone.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

namespace flipnet::tools {

// Tensors in one state dict. A policy has tens; a GOPS container with its critics and targets
// under a hundred; a large language model's state dict about a thousand.
inline constexpr size_t kMaxCheckpointTensors = 65'536;

// Elements of all tensors together (32 Mi: 256 MiB as doubles). A humanoid-sized GOPS SAC
// container (policy, two critics, their targets) holds about a million; the runtime's 16 layers
// of 1024 x 1024 are 16 Mi.
inline constexpr int64_t kMaxCheckpointElements = int64_t{1} << 25;

// Bytes in one tensor name. Real ones are under 100 ("policy.pi.mlp.0.parametrizations.weight.
// original" is 44); detection scans every name, so their length is bounded too.
inline constexpr size_t kMaxTensorNameBytes = 1024;

// Dimensions of one tensor: numpy 2's NPY_MAXDIMS; policy weights have 1 to 4.
inline constexpr size_t kMaxTensorRank = 64;

// Throws ToolError "WHERE: ...; the limit is N" for a count above kMaxCheckpointTensors or a
// name above kMaxTensorNameBytes.
void check_tensor_count(size_t count, const std::string& where);
void check_tensor_name(const std::string& name, const std::string& where);

// Adds up the elements of the tensors about to be densified, refusing (before any is built) a
// total above kMaxCheckpointElements.
class ElementBudget {
 public:
  explicit ElementBudget(std::string where) : where_(std::move(where)) {}
  void add(int64_t elements);  // elements >= 0, each already under kMaxTensorElements

 private:
  std::string where_;
  int64_t total_ = 0;
};

}  // namespace flipnet::tools
