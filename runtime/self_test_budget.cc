#include "runtime/self_test_budget.h"

namespace flipnet {
namespace {

uint64_t weights(const DenseLayer* layers, uint32_t count) {
  uint64_t sum = 0;
  for (uint32_t i = 0; i < count && i < blob::kMaxLayers; ++i)
    sum += uint64_t{layers[i].inputs} * layers[i].outputs;
  return sum;
}

uint64_t log2_ceiling(uint64_t n) {
  uint64_t bits = 0;
  while ((uint64_t{1} << bits) < n) ++bits;
  return bits;
}

}  // namespace

uint64_t step_multiply_adds(const Model& m) {
  const uint64_t d = m.obs_dim, bins = d / 2 + 1;
  uint64_t work = 4 * d;  // input scale, norm, copies
  if (m.filter == blob::FilterKind::kSpectral2d) {
    work += 4 * d * (log2_ceiling(d) + 1);   // the new row's real FFT
    work += 4 * uint64_t{m.obs_len} * bins;  // the spectra against G, complex
  } else if (m.filter == blob::FilterKind::kTemporalFir) {
    work += uint64_t{m.obs_len} * d;
  }
  const uint64_t policy = weights(m.policy_layers, m.policy_layer_count);
  // LipsNet: the forward pass and one vector-Jacobian product per action.
  const bool lipsnet = m.architecture == blob::Architecture::kLipsNet;
  work += lipsnet ? policy * (1 + uint64_t{m.action_dim}) : policy;
  return work + weights(m.k_layers, m.k_layer_count);
}

Status check_self_test_budget(const Model& model, uint32_t rows) {
  if (rows > kMaxSelfTestRows)
    return Status::OverLimit(ErrorCode::kSelfTestTooLong, "self-test rows", rows, kMaxSelfTestRows);
  // One step is below 2^54 for any shapes prepare admits (16 layers of 2^16 x 2^16, 2^16 actions)
  // and rows below 2^14: the product cannot wrap.
  const uint64_t work = uint64_t{rows} * step_multiply_adds(model);
  if (work > kMaxSelfTestMultiplyAdds)
    return Status::OverLimit(ErrorCode::kSelfTestTooLong, "self-test multiply-adds (rows x step)",
                             work, kMaxSelfTestMultiplyAdds);
  return Status::Ok();
}

}  // namespace flipnet
